#pragma once
/// @file
/// Runs a single-wing model in time and reduces the samples to cycle-averaged results.

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flapsim/integrate/driver.hpp"
#include "flapsim/wing/wing_model.hpp"
#include "flapsim/wing/wing_sample.hpp"

namespace flapsim::wing {

/// Default number of start-up cycles left out of the averages: the passive pitch of the shipped
/// cases settles to a periodic motion within two cycles (R4 of spec/cases.md averages 3–10).
inline constexpr double kDefaultSkipCycles = 2.0;

/// Time span, step control, initial pitch state and averaging window of one run.
struct RunSettings {
  double t_end = 0;                ///< [s]
  integrate::StepSettings steps;
  double theta0 = 0, theta_dot0 = 0;
  double skip_cycles = kDefaultSkipCycles;  ///< cycles left out before the averaging window
};

/// Results keyed like output columns ("mean_lift[N]"), plus the window they were taken over.
struct WingResults {
  std::map<std::string, double> values;
  double window_start = 0, window_end = 0;  ///< first and last sample averaged over [s]
  double cycles = 0;                        ///< flapping cycles in the window
  std::vector<std::string> notes;           ///< what could not be computed, and why
};

/// Accumulates per-sample quantities over the averaging window (trapezoidal rule).
class CycleStatistics {
 public:
  CycleStatistics(double window_start, double window_end, double frequency);
  void add(const WingSample& s);
  WingResults finish() const;

 private:
  double t0_, t1_, freq_;
  bool started_ = false;
  double first_t_ = 0;
  WingSample prev_{};
  double duration_ = 0;
  // Integrands: lift, drag, |drag|, θ, normal force, 4 lift components, inertial lift.
  enum { kLift, kDrag, kAbsDrag, kTheta, kNormal, kLiftComp0, kInertial = kLiftComp0 + 4, kCount };
  static std::array<double, kCount> integrands(const WingSample& s);
  std::array<double, kCount> integrals_{};
  double theta_min_ = 1e300, theta_max_ = -1e300, work_start_ = 0, work_end_ = 0;
  double theta_c_ = 0, theta_s_ = 0, phi_c_ = 0, phi_s_ = 0;  // first harmonics
  bool has_inertial_ = false;
};

/// Averaging window for a run: skip whole cycles, then as many whole cycles as fit.
std::pair<double, double> averaging_window(double frequency, double t_end, double skip_cycles);

/// Called with every output sample, in time order.
using SampleSink = std::function<void(const WingSample&)>;

/// Runs the model: integrates the pitch ODE (passive) or samples both profiles (active),
/// streams samples to `sink` and returns the cycle averages. Throws SimulationError if the run
/// diverges; every sample before the failure has then been delivered.
WingResults simulate(const WingModel& model, const RunSettings& settings, const SampleSink& sink,
                     const integrate::ProgressFn& progress = {});

}  // namespace flapsim::wing
