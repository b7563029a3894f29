#pragma once
/// @file
/// Runs a vehicle case into a run directory (timeseries.csv, summary.json, case.yaml).

#include <map>
#include <string>
#include <vector>

#include "flapsim/config/mav_case.hpp"

namespace flapsim::io {

/// Column names of a vehicle run, "name[unit]" (ARCHITECTURE.md §4).
/// With a controller, also its amplitude and bias per wing; with the body clamped, the clamp's
/// force (F0) and moment about the CoM (F_b).
std::vector<std::string> flight_columns(bool controlled, bool clamped = false);
/// Values of a sample in the order of flight_columns(controlled, clamped).
void flight_values(const mav::FlightSample& s, bool controlled, bool clamped,
                   std::vector<double>& out);

/// The summary results of a flight, accumulated sample by sample (trapezoidal time integrals):
/// final position and pitch, maximum |pitch|, mean drive power, mean wing vertical force and its
/// ratio to the weight; with the body clamped, the mean clamp force and moment.
class FlightStatistics {
 public:
  explicit FlightStatistics(const mav::MavModel& vehicle) : vehicle_(vehicle) {}
  void add(const mav::FlightSample& s);
  std::map<std::string, double> finish() const;

 private:
  const mav::MavModel& vehicle_;
  bool first_ = true;
  double t0_ = 0, max_pitch_ = 0, work_ = 0, impulse_ = 0, prev_power_ = 0, prev_fx_ = 0;
  Eigen::Matrix<double, 6, 1> clamp_impulse_ = Eigen::Matrix<double, 6, 1>::Zero();
  mav::FlightSample last_;
};

/// Simulates the case, streaming into `dir`; a diverging run leaves its samples and a "failed"
/// summary before the SimulationError propagates.
std::map<std::string, double> run_mav_case(const config::MavCase& mc, const std::string& dir,
                                           const integrate::ProgressFn& progress = {});

}  // namespace flapsim::io
