#include "flapsim/calibrate/qs_fit.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/NonLinearOptimization>

#include "flapsim/core/constants.hpp"

namespace flapsim::calibrate {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The Jacobian's type for the SVD: at most 16 columns (qs_parameter_names() has 12). Not
// Eigen::MatrixXd on purpose: gmsh (libgmsh.so) instantiates JacobiSVD<MatrixXd> itself, and an
// executable's instantiation of the same template interposes gmsh's at run time; under
// AddressSanitizer Eigen's allocation differs between the two, and gmsh then frees memory our
// copy allocated (found: bad-free in GFace::computeMeanPlane). A distinct type keeps them apart.
using SvdMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, Eigen::Dynamic, 16>;

// The CoP law of `c` as the constants of the linear form x_cp/c = a + b |α|/π (Eqs. 2.20, 2.21).
std::pair<double, double> linear_cop(const aero::QsCoefficients& c) {
  switch (c.cop) {
    case aero::CopModel::kQuarterChord: return {0.25, 0.0};
    case aero::CopModel::kClassic: return {0.05, 0.82};
    case aero::CopModel::kRevised: return {0.25, 0.4};
    case aero::CopModel::kLinear: return {c.cop_offset, c.cop_slope};
  }
  return {0.25, 0.0};
}

double* member(aero::QsCoefficients& c, const std::string& name) {
  if (name == "CL1") return &c.CL1;
  if (name == "CL2") return &c.CL2;
  if (name == "CL3") return &c.CL3;
  if (name == "CD_max") return &c.CD_max;
  if (name == "CD0") return &c.CD0;
  if (name == "C_rot") return &c.C_rot;
  if (name == "C_rd") return &c.C_rd;
  if (name == "C_add") return &c.C_add;
  if (name == "C_nc") return &c.C_nc;
  if (name == "x_rot") return &c.x_rot;
  return nullptr;
}

// The coefficients that must stay non-negative (as case files require: drag, damping, added mass).
bool non_negative(const std::string& name) {
  return name == "CD_max" || name == "CD0" || name == "C_rd" || name == "C_add";
}

// Residuals of all channels, each scaled by 1 / (rms of its data · sqrt(its samples)), as a
// function of the coefficients x.
struct Residuals {
  const std::vector<QsHistory>& histories;
  const aero::QsCoefficients& start;
  const std::vector<std::string>& free;
  std::vector<double> scale;  // per (history, channel)
  int m = 0;

  aero::QsCoefficients coefficients(const VectorXd& x) const {
    aero::QsCoefficients c = start;
    for (std::size_t j = 0; j < free.size(); ++j) set_parameter(c, free[j], x[static_cast<Eigen::Index>(j)]);
    return c;
  }

  void operator()(const VectorXd& x, VectorXd& r) const {
    const aero::QsCoefficients c = coefficients(x);
    Eigen::Index k = 0;
    std::size_t s = 0;
    for (const QsHistory& h : histories) {
      const auto pred = predict(h, c);
      for (std::size_t ch = 0; ch < h.channels.size(); ++ch, ++s)
        for (std::size_t i = 0; i < h.size(); ++i) r[k++] = (pred[ch][i] - h.channels[ch].measured[i]) * scale[s];
    }
  }

  // Central differences (forward at a zero lower bound): every coefficient enters the QS loads at
  // most quadratically (the CoP and x_rot arms times force coefficients), so they are exact up to
  // round-off.
  MatrixXd jacobian(const VectorXd& x) const {
    MatrixXd J(m, x.size());
    VectorXd rp(m), rm(m);
    for (Eigen::Index j = 0; j < x.size(); ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
      const bool one_sided = non_negative(free[static_cast<std::size_t>(j)]) && x[j] < h;
      VectorXd xp = x, xm = x;
      xp[j] += h;
      if (!one_sided) xm[j] -= h;
      (*this)(xp, rp);
      (*this)(xm, rm);
      J.col(j) = (rp - rm) / (one_sided ? h : 2.0 * h);
    }
    return J;
  }
};

// The functor Eigen's Levenberg–Marquardt minimises: the residuals of x(u), where the
// non-negative coefficients are x = u² (a bound the solver cannot cross) and the others x = u.
struct BoundedResiduals {
  const Residuals& res;
  std::vector<bool> squared;

  int values() const { return res.m; }
  int inputs() const { return static_cast<int>(squared.size()); }
  VectorXd x_of(const VectorXd& u) const {
    VectorXd x = u;
    for (Eigen::Index j = 0; j < u.size(); ++j)
      if (squared[static_cast<std::size_t>(j)]) x[j] = u[j] * u[j];
    return x;
  }
  int operator()(const VectorXd& u, VectorXd& r) const {
    res(x_of(u), r);
    return 0;
  }
  int df(const VectorXd& u, MatrixXd& J) const {  // chain rule through x(u)
    J = res.jacobian(x_of(u));
    for (Eigen::Index j = 0; j < u.size(); ++j)
      if (squared[static_cast<std::size_t>(j)]) J.col(j) *= 2.0 * u[j];
    return 0;
  }
};

std::string stop_reason(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall: return "objective converged (relative reduction below tolerance)";
    case RelativeErrorTooSmall: return "parameters converged (relative change below tolerance)";
    case RelativeErrorAndReductionTooSmall: return "objective and parameters converged";
    case CosinusTooSmall: return "residual orthogonal to the Jacobian (gradient zero)";
    case TooManyFunctionEvaluation: return "stopped: evaluation limit reached";
    case FtolTooSmall: return "objective at machine precision";
    case XtolTooSmall: return "parameters at machine precision";
    case GtolTooSmall: return "gradient at machine precision";
    default: return fmt::format("stopped (status {})", static_cast<int>(s));
  }
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

const std::vector<std::string>& qs_parameter_names() {
  static_assert(SvdMatrix::MaxColsAtCompileTime >= 12, "SvdMatrix must hold every fittable coefficient");
  static const std::vector<std::string> names = {"CL1",   "CL2",  "CL3",   "CD_max", "CD0",        "C_rot",
                                                 "C_rd",  "C_add", "C_nc", "x_rot",  "cop_offset", "cop_slope"};
  return names;
}

double parameter_value(const aero::QsCoefficients& c, const std::string& name) {
  if (name == "cop_offset") return linear_cop(c).first;
  if (name == "cop_slope") return linear_cop(c).second;
  aero::QsCoefficients copy = c;
  if (double* p = member(copy, name)) return *p;
  throw CalibrationError(fmt::format("unknown QS coefficient '{}' (known: {})", name, fmt::join(qs_parameter_names(), ", ")));
}

void set_parameter(aero::QsCoefficients& c, const std::string& name, double value) {
  if (name == "cop_offset" || name == "cop_slope") {
    const auto [a, b] = linear_cop(c);
    c.cop = aero::CopModel::kLinear;
    c.cop_offset = name == "cop_offset" ? value : a;
    c.cop_slope = name == "cop_slope" ? value : b;
    return;
  }
  double* p = member(c, name);
  if (p == nullptr)
    throw CalibrationError(fmt::format("unknown QS coefficient '{}' (known: {})", name, fmt::join(qs_parameter_names(), ", ")));
  *p = value;
}

namespace {

// Residual scaling per channel, with the checks that the fit can be posed at all.
Residuals make_residuals(const std::vector<QsHistory>& histories, const aero::QsCoefficients& start,
                         const FitSettings& settings) {
  if (settings.free.empty()) throw CalibrationError("calibration: no coefficient to fit ('fit' is empty)");
  for (std::size_t j = 0; j < settings.free.size(); ++j) {
    parameter_value(start, settings.free[j]);  // throws for an unknown name
    for (std::size_t k = 0; k < j; ++k)
      if (settings.free[k] == settings.free[j])
        throw CalibrationError(fmt::format("calibration: '{}' is listed twice in 'fit'", settings.free[j]));
  }
  Residuals res{histories, start, settings.free, {}, 0};
  for (const QsHistory& h : histories)
    for (const QsChannel& ch : h.channels) {
      const double r = rms(ch.measured);
      if (!(r > 0.0))
        throw CalibrationError(fmt::format("{}: channel '{}' is zero throughout: it cannot be fitted", h.label, ch.name));
      res.scale.push_back(1.0 / (r * std::sqrt(static_cast<double>(h.size()))));
      res.m += static_cast<int>(h.size());
    }
  const int n = static_cast<int>(settings.free.size());
  if (res.m < 2 * n)
    throw CalibrationError(fmt::format("calibration: {} samples in all for {} coefficients: need at least {}", res.m, n, 2 * n));
  return res;
}

// Identifiability and uncertainty from the Jacobian at the solution x, its columns scaled to
// unit norm so that the singular values compare directions, not units.
void uncertainty(const Residuals& res, const VectorXd& x, FitResult& out) {
  const auto n = x.size();
  const MatrixXd J = res.jacobian(x);
  const VectorXd col = J.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(col[j] > 0.0))
      throw CalibrationError(fmt::format("calibration: the histories do not depend on '{}' (nothing in the data "
                                         "changes with it): remove it from 'fit'", res.free[static_cast<std::size_t>(j)]));
  const SvdMatrix Js = J * col.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<SvdMatrix> svd(Js, Eigen::ComputeThinV);
  const VectorXd sv = svd.singularValues();
  if (sv[n - 1] < 1e-9 * sv[0]) {
    const VectorXd v = svd.matrixV().col(n - 1);
    std::vector<std::string> names;
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::abs(v[j]) > 0.2) names.push_back(res.free[static_cast<std::size_t>(j)]);
    throw CalibrationError(fmt::format("calibration: these histories cannot tell {} apart (condition {:.3g}): fit "
                                       "fewer of them or add histories that excite them differently",
                                       fmt::join(names, ", "), sv[0] / sv[n - 1]));
  }
  // s² (JᵀJ)⁻¹ with s² the residual variance per degree of freedom.
  const double s2 = res.m > n ? out.objective / static_cast<double>(res.m - n) : 0.0;
  const MatrixXd cov_s = svd.matrixV() * sv.cwiseAbs2().cwiseInverse().asDiagonal() * svd.matrixV().transpose() * s2;
  const MatrixXd cov = col.cwiseInverse().asDiagonal() * cov_s * col.cwiseInverse().asDiagonal();
  out.std_errors = cov.diagonal().cwiseSqrt();
  out.correlation = cov;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = out.std_errors[i] * out.std_errors[j];
      out.correlation(i, j) = d > 0.0 ? cov(i, j) / d : (i == j ? 1.0 : 0.0);
    }
}

std::vector<ChannelFit> channel_fits(const std::vector<QsHistory>& histories, const aero::QsCoefficients& start,
                                     const aero::QsCoefficients& fitted) {
  std::vector<ChannelFit> out;
  for (std::size_t hi = 0; hi < histories.size(); ++hi) {
    const QsHistory& h = histories[hi];
    const auto p0 = predict(h, start), p1 = predict(h, fitted);
    for (std::size_t ch = 0; ch < h.channels.size(); ++ch) {
      const auto& d = h.channels[ch].measured;
      ChannelFit f;
      f.history = hi;
      f.channel = h.channels[ch].name;
      f.unit = h.channels[ch].unit;
      f.rms_data = rms(d);
      std::vector<double> e0(d.size()), e1(d.size());
      for (std::size_t i = 0; i < d.size(); ++i) {
        e0[i] = p0[ch][i] - d[i];
        e1[i] = p1[ch][i] - d[i];
      }
      f.rms_error_start = rms(e0);
      f.rms_error = rms(e1);
      f.mean_data = mean(d);
      f.mean_start = mean(p0[ch]);
      f.mean_fit = mean(p1[ch]);
      out.push_back(f);
    }
  }
  return out;
}

}  // namespace

FitResult fit_qs(const std::vector<QsHistory>& histories, const aero::QsCoefficients& start,
                 const FitSettings& settings) {
  const Residuals res = make_residuals(histories, start, settings);
  const int n = static_cast<int>(settings.free.size());
  FitResult out;
  out.start = start;
  out.free = settings.free;
  VectorXd x(n);
  for (int j = 0; j < n; ++j) x[j] = parameter_value(start, settings.free[static_cast<std::size_t>(j)]);
  out.start_values = x;
  VectorXd r(res.m);
  res(x, r);
  out.objective_start = r.squaredNorm();

  BoundedResiduals bounded{res, {}};
  VectorXd u = x;
  for (int j = 0; j < n; ++j) {
    const bool sq = non_negative(settings.free[static_cast<std::size_t>(j)]);
    bounded.squared.push_back(sq);
    // A start on the bound (u = 0) would have a zero derivative there: start just inside.
    if (sq) u[j] = std::sqrt(std::max(x[j], 1e-4));
  }
  Eigen::LevenbergMarquardt<BoundedResiduals> lm(bounded);
  lm.parameters.ftol = settings.tolerance;
  lm.parameters.xtol = settings.tolerance;
  lm.parameters.maxfev = settings.max_evaluations;
  const auto status = lm.minimize(u);
  x = bounded.x_of(u);
  out.values = x;
  out.coefficients = res.coefficients(x);
  out.iterations = static_cast<int>(lm.iter);
  out.evaluations = static_cast<int>(lm.nfev + 2 * n * lm.njev);
  out.stop_reason = stop_reason(status);
  out.samples = static_cast<std::size_t>(res.m);
  res(x, r);
  out.objective = r.squaredNorm();
  for (int j = 0; j < n; ++j)
    if (bounded.squared[static_cast<std::size_t>(j)] && x[j] < 1e-9)
      out.at_bound.push_back(settings.free[static_cast<std::size_t>(j)]);
  uncertainty(res, x, out);
  out.channels = channel_fits(histories, start, out.coefficients);
  return out;
}

}  // namespace flapsim::calibrate
