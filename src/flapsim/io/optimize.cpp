#include "flapsim/io/optimize.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/mav_run.hpp"
#include "flapsim/io/run_directory.hpp"
#include "flapsim/io/sweep.hpp"
#include "flapsim/io/wing_run.hpp"

namespace flapsim::io {
namespace {

// The search state NLopt's C callbacks reach through their data pointer.
class Search {
 public:
  Search(const OptimizeStudy& st, const std::string& dir)
      : st_(st), dir_(dir), kind_(sweep_kind(st.case_file)), log_(dir + "/optimize.csv") {
    if (!log_) throw IoError(fmt::format("{}/optimize.csv: cannot write", dir));
    log_ << "evaluation[1]";
    for (const auto& v : st.variables) log_ << "," << v.key << "[" << (v.unit.empty() ? "1" : v.unit) << "]";
    log_ << ",objective:" << objective_name();
    for (const auto& c : st.constraints) log_ << ",constraint:" << c.value;
    log_ << ",feasible,status\n";
    log_.flush();
  }

  // The scaled objective (minimised) at the scaled point u.
  double objective(const double* u) {
    const OptimizeEvaluation& e = evaluate(u);
    if (e.status != "ok") return failed_value_;
    const double f = st_.maximize ? -e.objective : e.objective;
    if (!scale_) scale_ = std::abs(f) > 0 ? std::abs(f) : 1.0;  // O(1) for the tolerances
    return f / *scale_;
  }

  // Constraint k as fc(u) <= 0, scaled by its bound.
  double constraint(std::size_t k, const double* u) {
    const OptimizeEvaluation& e = evaluate(u);
    if (e.status != "ok") return 1.0;
    return violation(st_.constraints[k], e.results);
  }

  OptimizeResult& result() { return result_; }
  std::function<void(const OptimizeEvaluation&, int)> progress;
  nlopt_opt opt = nullptr;  ///< to stop the search on a study error

  std::string objective_name() const {
    return st_.per.empty() ? st_.objective : st_.objective + "/" + st_.per;
  }
  std::optional<ConfigError> study_error;

 private:
  static double violation(const OptimizeConstraint& c, const std::map<std::string, double>& r) {
    const double v = r.at(c.value);
    double g = -std::numeric_limits<double>::infinity();
    if (c.max) g = std::max(g, (v - *c.max) / std::max(std::abs(*c.max), 1e-300));
    if (c.min) g = std::max(g, (*c.min - v) / std::max(std::abs(*c.min), 1e-300));
    return g;
  }

  const OptimizeEvaluation& evaluate(const double* u) {
    std::vector<double> x(st_.variables.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& v = st_.variables[i];
      x[i] = v.min + u[i] * (v.max - v.min);
    }
    auto& evals = result_.evaluations;
    if (!evals.empty() && evals.back().x == x) return evals.back();  // constraints after f
    OptimizeEvaluation e;
    e.x = x;
    const int index = static_cast<int>(evals.size()) + 1;
    std::map<std::string, std::string> o = st_.fixed;
    for (std::size_t i = 0; i < x.size(); ++i) o[st_.variables[i].key] = fmt::format("{:.17g}", x[i]);
    const std::string run = fmt::format("{}/evaluations/eval-{:04d}", dir_, index);
    try {
      e.results = kind_ == SweepKind::kWing ? run_wing_case(config::load_wing_case(st_.case_file, o), run).values
                                            : run_mav_case(config::load_mav_case(st_.case_file, o), run);
      try {
        check_names(e.results);
      } catch (const ConfigError& err) {  // the study's names, not this point: stop
        study_error = err;
        nlopt_force_stop(opt);
        throw;
      }
      e.objective = e.results.at(st_.objective) / (st_.per.empty() ? 1.0 : e.results.at(st_.per));
      if (!std::isfinite(e.objective)) throw SimulationError("the objective is not finite");
      for (const auto& c : st_.constraints)
        e.feasible = e.feasible && violation(c, e.results) <= st_.constraint_tolerance;
    } catch (const ConfigError& err) {
      if (index == 1) {  // the start point: a study error, not a bad point
        study_error = err;
        nlopt_force_stop(opt);
      }
      e.status = "failed";
      e.message = err.what();
    } catch (const std::exception& err) {
      e.status = "failed";
      e.message = err.what();
    }
    if (e.status != "ok") e.feasible = false;
    evals.push_back(e);
    const OptimizeEvaluation& last = evals.back();
    if (last.status == "ok" && last.feasible) {
      const bool better = result_.best < 0 ||
                          (st_.maximize ? last.objective > evals[result_.best].objective
                                        : last.objective < evals[result_.best].objective);
      if (better) result_.best = static_cast<int>(evals.size()) - 1;
    }
    write_row(last, index);
    if (progress) progress(last, index);
    return last;
  }

  // Every named summary value exists (checked on the first run that succeeds).
  void check_names(const std::map<std::string, double>& r) {
    if (names_checked_) return;
    std::vector<std::string> want = {st_.objective};
    if (!st_.per.empty()) want.push_back(st_.per);
    for (const auto& c : st_.constraints) want.push_back(c.value);
    for (const auto& w : want)
      if (!r.count(w)) {
        std::vector<std::string> have;
        for (const auto& [k, v] : r) have.push_back(k);
        throw ConfigError(fmt::format("{}: '{}' is not a summary value of this case (there are: {})",
                                      st_.file, w, fmt::join(have, ", ")));
      }
    names_checked_ = true;
  }

  void write_row(const OptimizeEvaluation& e, int index) {
    log_ << index;
    for (double x : e.x) log_ << fmt::format(",{:.10g}", x);
    log_ << "," << (e.status == "ok" ? fmt::format("{:.10g}", e.objective) : "nan");
    for (const auto& c : st_.constraints) {
      const auto it = e.results.find(c.value);
      log_ << "," << (it == e.results.end() ? "nan" : fmt::format("{:.10g}", it->second));
    }
    log_ << "," << (e.feasible ? 1 : 0) << "," << e.status << "\n";
    log_.flush();
  }

  const OptimizeStudy& st_;
  std::string dir_;
  SweepKind kind_;
  std::ofstream log_;
  OptimizeResult result_;
  std::optional<double> scale_;
  double failed_value_ = 1e6;  // scaled units: worse than any point near the start
  bool names_checked_ = false;
};

double objective_cb(unsigned, const double* u, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only: NLopt never asks for a gradient
  return static_cast<Search*>(data)->objective(u);
}

struct ConstraintData {
  Search* search;
  std::size_t index;
};

double constraint_cb(unsigned, const double* u, double* grad, void* data) {
  (void)grad;
  auto* c = static_cast<ConstraintData*>(data);
  return c->search->constraint(c->index, u);
}

nlohmann::json summary_of(const OptimizeStudy& st, const OptimizeResult& r, const std::string& status,
                          const std::string& message, double wall) {
  nlohmann::json j;
  j["version"] = version();
  j["kind"] = "optimize";
  j["status"] = status;
  if (!message.empty()) j["message"] = message;
  j["study"] = st.file;
  j["case_file"] = st.case_file;
  j["name"] = st.name;
  j["resolved"] = st.resolved.values;
  j["algorithm"] = st.algorithm_name;
  j["objective"] = {{st.maximize ? "maximize" : "minimize", st.objective}};
  if (!st.per.empty()) j["objective"]["per"] = st.per;
  for (const auto& v : st.variables)
    j["variables"].push_back({{"key", v.key}, {"unit", v.unit}, {"min", v.min}, {"max", v.max}, {"start", v.start}});
  j["evaluations"] = r.evaluations.size();
  j["stop_reason"] = r.stop_reason;
  j["wall_time[s]"] = wall;
  if (r.best >= 0) {
    const OptimizeEvaluation& b = r.evaluations[static_cast<std::size_t>(r.best)];
    nlohmann::json best;
    best["evaluation"] = r.best + 1;
    best["run"] = fmt::format("evaluations/eval-{:04d}", r.best + 1);
    std::string set;
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      best["variables"][st.variables[i].key] = b.x[i];
      set += fmt::format("{}--set {}={:.10g}", set.empty() ? "" : " ", st.variables[i].key, b.x[i]);
    }
    best["objective"] = b.objective;
    best["results"] = b.results;
    best["set"] = set;  // the case's command-line form, SI values
    j["best"] = best;
  }
  return j;
}

}  // namespace

OptimizeResult run_optimization(const OptimizeStudy& st, const std::string& dir,
                                const std::function<void(const OptimizeEvaluation&, int)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  prepare_run_directory(dir, st.file);
  Search search(st, dir);
  search.progress = progress;
  write_summary(dir, summary_of(st, search.result(), "running", "", 0.0));
  const unsigned n = static_cast<unsigned>(st.variables.size());
  const nlopt_algorithm alg = st.algorithm == OptimizeAlgorithm::kCobyla       ? NLOPT_LN_COBYLA
                              : st.algorithm == OptimizeAlgorithm::kNelderMead ? NLOPT_LN_NELDERMEAD
                                                                               : NLOPT_LN_BOBYQA;
  nlopt_opt opt = nlopt_create(alg, n);
  if (opt == nullptr) throw Error("NLopt: cannot create the optimiser");
  search.opt = opt;
  std::vector<ConstraintData> cdata;
  cdata.reserve(st.constraints.size());
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i) {
    const auto& v = st.variables[i];
    u[i] = (v.start - v.min) / (v.max - v.min);
  }
  nlopt_set_lower_bounds1(opt, 0.0);
  nlopt_set_upper_bounds1(opt, 1.0);
  nlopt_set_min_objective(opt, objective_cb, &search);
  for (std::size_t k = 0; k < st.constraints.size(); ++k) {
    cdata.push_back({&search, k});
    nlopt_add_inequality_constraint(opt, constraint_cb, &cdata.back(), st.constraint_tolerance);
  }
  nlopt_set_maxeval(opt, st.max_evaluations);
  nlopt_set_xtol_abs1(opt, st.x_tolerance);
  nlopt_set_ftol_rel(opt, st.f_tolerance);
  nlopt_set_initial_step1(opt, st.initial_step);
  double f = 0;
  const nlopt_result res = nlopt_optimize(opt, u.data(), &f);
  const std::string nlopt_message = nlopt_get_errmsg(opt) != nullptr ? nlopt_get_errmsg(opt) : "";
  nlopt_destroy(opt);
  OptimizeResult& r = search.result();
  r.stop_reason = nlopt_result_to_string(res);
  if (search.study_error) {
    write_summary(dir, summary_of(st, r, "failed", search.study_error->what(), wall()));
    throw *search.study_error;
  }
  // Round-off limited (-4) still leaves a usable best point; the other negative codes do not.
  if (res < 0 && res != NLOPT_ROUNDOFF_LIMITED) {
    const std::string msg = fmt::format("NLopt stopped with {}{}", r.stop_reason,
                                        nlopt_message.empty() ? "" : ": " + nlopt_message);
    write_summary(dir, summary_of(st, r, "failed", msg, wall()));
    throw SimulationError(msg);
  }
  const std::string status = r.best >= 0 ? "ok" : "failed";
  const std::string msg = r.best >= 0 ? "" : "no evaluated point met every constraint";
  write_summary(dir, summary_of(st, r, status, msg, wall()));
  if (r.best < 0) throw SimulationError(fmt::format("{}: {} (see {}/optimize.csv)", st.file, msg, dir));
  return r;
}

}  // namespace flapsim::io
