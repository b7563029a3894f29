#include "flapsim/cfd/linear/linear_solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "flapsim/cfd/linear/distributed_krylov.hpp"
#include "flapsim/cfd/linear/hypre_amg.hpp"
#include "flapsim/cfd/linear/krylov.hpp"
#include "flapsim/cfd/linear/multigrid.hpp"
#include "flapsim/cfd/parallel/row_distribution.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::linear {

namespace {

void check_multigrid_settings(const MultigridSettings& m) {
  auto bad = [](std::string_view what, int value, std::string_view rule) {
    throw ConfigError(fmt::format("multigrid: {} {} ({})", what, value, rule));
  };
  if (m.group_size < 2) bad("group_size", m.group_size, "at least 2 cells per agglomerate");
  if (m.pre_sweeps < 0) bad("pre_sweeps", m.pre_sweeps, "at least 0");
  if (m.post_sweeps < 0) bad("post_sweeps", m.post_sweeps, "at least 0");
  if (m.pre_sweeps + m.post_sweeps == 0) bad("pre_sweeps + post_sweeps", 0, "at least one sweep");
  if (m.coarsest_rows < 1) bad("coarsest_rows", m.coarsest_rows, "at least 1");
  if (m.max_levels < 1) bad("max_levels", m.max_levels, "at least 1");
  if (!(m.correction_factor > 0.0 && m.correction_factor <= 2.0))
    throw ConfigError(fmt::format("multigrid: correction_factor {} (above 0, at most 2)", m.correction_factor));
}

}  // namespace

void LinearSolver::set_distribution(std::shared_ptr<const parallel::RowDistribution> rows) {
  if (rows != nullptr && rows->ranks() > 1)
    throw ConfigError(fmt::format("linear solver {} runs on one rank, not on {}", name(), rows->ranks()));
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings, bool distributed) {
  if (!(settings.relative_tolerance >= 0.0) || !(settings.absolute_tolerance >= 0.0) ||
      !std::isfinite(settings.relative_tolerance) || !std::isfinite(settings.absolute_tolerance))
    throw ConfigError(
        fmt::format("linear solver: tolerances must be finite and >= 0 (relative "
                    "{}, absolute {})",
                    settings.relative_tolerance, settings.absolute_tolerance));
  if (settings.max_iterations < 0)
    throw ConfigError(
        fmt::format("linear solver: max_iterations {} is negative", settings.max_iterations));
  if (settings.setup_reuse < 1)
    throw ConfigError(fmt::format("linear solver: setup_reuse {} (at least 1)", settings.setup_reuse));
  if (settings.setup_reuse > 1 && settings.preconditioner != Preconditioner::amg)
    throw ConfigError(fmt::format("linear solver: setup_reuse {} needs bicgstab or gmres with the amg "
                                  "preconditioner (method {}, preconditioner {})", settings.setup_reuse,
                                  to_string(settings.method), to_string(settings.preconditioner)));
  const bool multigrid =
      settings.method == Method::multigrid || settings.preconditioner == Preconditioner::multigrid;
  if (multigrid) check_multigrid_settings(settings.multigrid);
  if (distributed && settings.method == Method::multigrid)
    throw ConfigError("linear solver: the agglomeration multigrid alone (method multigrid) runs on one rank; with "
                      "several ranks use method bicgstab with preconditioner multigrid (block-Jacobi, coarsened "
                      "within each rank) or amg (hypre's BoomerAMG)");
  if (distributed && settings.method == Method::gmres && settings.preconditioner == Preconditioner::multigrid)
    throw ConfigError("linear solver: gmres with the multigrid preconditioner runs on one rank; with several ranks "
                      "use bicgstab with it");
  // Several ranks: BiCGStab with a block-Jacobi preconditioner of the serial kinds, or hypre.
  if (distributed && settings.method == Method::bicgstab && settings.preconditioner != Preconditioner::amg)
    return std::make_unique<DistributedKrylovSolver>(settings);
  if (settings.method == Method::multigrid) {
    if (settings.preconditioner != Preconditioner::none &&
        settings.preconditioner != Preconditioner::multigrid)
      throw ConfigError(fmt::format("linear solver: method multigrid takes no preconditioner "
                                    "(given {})", to_string(settings.preconditioner)));
    return std::make_unique<MultigridSolver>(settings);
  }
  if (settings.method == Method::amg && settings.preconditioner == Preconditioner::multigrid)
    throw ConfigError("linear solver: method amg (BoomerAMG) cannot take the multigrid preconditioner");
  if (distributed || settings.method == Method::amg || settings.preconditioner == Preconditioner::amg)
    return std::make_unique<HypreSolver>(settings);
  return std::make_unique<KrylovSolver>(settings);
}

Method parse_method(std::string_view text, std::string_view where) {
  if (text == "bicgstab") return Method::bicgstab;
  if (text == "gmres") return Method::gmres;
  if (text == "amg") return Method::amg;
  if (text == "multigrid") return Method::multigrid;
  throw ConfigError(fmt::format("{}: unknown linear solver '{}' (bicgstab, gmres, amg or multigrid)",
                                where, text));
}

Preconditioner parse_preconditioner(std::string_view text, std::string_view where) {
  if (text == "none") return Preconditioner::none;
  if (text == "jacobi") return Preconditioner::jacobi;
  if (text == "ilu0") return Preconditioner::ilu0;
  if (text == "amg") return Preconditioner::amg;
  if (text == "multigrid") return Preconditioner::multigrid;
  throw ConfigError(fmt::format(
      "{}: unknown preconditioner '{}' (none, jacobi, ilu0, amg or multigrid)", where, text));
}

Cycle parse_cycle(std::string_view text, std::string_view where) {
  if (text == "V") return Cycle::v;
  if (text == "W") return Cycle::w;
  throw ConfigError(fmt::format("{}: unknown multigrid cycle '{}' (V or W)", where, text));
}

Smoother parse_smoother(std::string_view text, std::string_view where) {
  if (text == "gauss-seidel") return Smoother::gauss_seidel;
  if (text == "ilu0") return Smoother::ilu0;
  throw ConfigError(fmt::format("{}: unknown smoother '{}' (gauss-seidel or ilu0)", where, text));
}

std::string_view to_string(Method method) {
  switch (method) {
    case Method::bicgstab:
      return "bicgstab";
    case Method::gmres:
      return "gmres";
    case Method::amg:
      return "amg";
    case Method::multigrid:
      return "multigrid";
  }
  return "?";
}

std::string_view to_string(Preconditioner preconditioner) {
  switch (preconditioner) {
    case Preconditioner::none:
      return "none";
    case Preconditioner::jacobi:
      return "jacobi";
    case Preconditioner::ilu0:
      return "ilu0";
    case Preconditioner::amg:
      return "amg";
    case Preconditioner::multigrid:
      return "multigrid";
  }
  return "?";
}

std::string_view to_string(Cycle cycle) {
  return cycle == Cycle::w ? "W" : "V";
}

std::string_view to_string(Smoother smoother) {
  return smoother == Smoother::ilu0 ? "ilu0" : "gauss-seidel";
}

}  // namespace flapsim::cfd::linear
