#pragma once
/// @file
/// Least-squares calibration of the QS coefficient set (Sec. 2.3.3–2.3.4, Tables 2.3–2.4) to
/// force histories, with Eigen's Levenberg–Marquardt (MINPACK's lmder).
///
/// Each channel of each history is scaled by its own rms, so that lift, drag and hinge moment
/// weigh alike whatever their units and sizes: the objective is Σ_channels (rms error / rms data)².
/// Parameter uncertainties are the asymptotic standard errors s² (JᵀJ)⁻¹ with s² the residual
/// variance; they assume independent residuals, which model error in a time series is not, so
/// read them as lower bounds and the correlations as what they are: which parameters trade.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "flapsim/aero/qs_coefficients.hpp"
#include "flapsim/calibrate/qs_history.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::calibrate {

/// A calibration that cannot be done: parameters the data cannot tell apart, too few samples.
class CalibrationError : public Error {
 public:
  using Error::Error;
};

/// Names of the coefficients that can be fitted, as the case keys spell them.
const std::vector<std::string>& qs_parameter_names();
/// Value of the named coefficient (the linear CoP constants of the law in `c`, whatever its form).
double parameter_value(const aero::QsCoefficients& c, const std::string& name);
/// Sets the named coefficient; setting cop_offset or cop_slope makes the CoP law linear.
void set_parameter(aero::QsCoefficients& c, const std::string& name, double value);

struct FitSettings {
  std::vector<std::string> free;  ///< coefficients to fit; the others keep the start values
  double tolerance = 1e-12;       ///< relative change of parameters and objective at which to stop
  int max_evaluations = 4000;     ///< of the residual vector (Jacobian columns included)
};

/// Fit quality of one channel of one history.
struct ChannelFit {
  std::size_t history = 0;
  std::string channel, unit;
  double rms_data = 0.0;       ///< rms of the measured values [unit]
  double rms_error_start = 0;  ///< rms of QS − data with the start coefficients [unit]
  double rms_error = 0.0;      ///< the same after the fit
  double mean_data = 0.0, mean_start = 0.0, mean_fit = 0.0;  ///< sample means [unit]
};

struct FitResult {
  aero::QsCoefficients start, coefficients;
  std::vector<std::string> free;
  Eigen::VectorXd start_values, values, std_errors;
  Eigen::MatrixXd correlation;
  double objective_start = 0.0, objective = 0.0;  ///< Σ (rms error / rms data)² over channels
  std::vector<ChannelFit> channels;
  int iterations = 0, evaluations = 0;
  std::string stop_reason;
  std::size_t samples = 0;  ///< residuals in the fit (all channels)
  /// Coefficients that ended on their bound (CD_max, CD0, C_rd and C_add stay non-negative);
  /// their standard errors describe the unconstrained curvature only.
  std::vector<std::string> at_bound;
};

/// Fits `settings.free` of `start` to `histories`. CD_max, CD0, C_rd and C_add are kept
/// non-negative (x = u² inside the solver), as case files require. Throws CalibrationError when nothing is free,
/// a name is unknown, there are fewer residuals than 2× the free parameters, a channel is all
/// zero, or the data cannot determine some combination of the free parameters (naming them).
FitResult fit_qs(const std::vector<QsHistory>& histories, const aero::QsCoefficients& start,
                 const FitSettings& settings);

}  // namespace flapsim::calibrate
