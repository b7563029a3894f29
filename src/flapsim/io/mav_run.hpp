#pragma once
/// @file
/// Runs a vehicle case into a run directory (timeseries.csv, summary.json, case.yaml).

#include <map>
#include <string>
#include <vector>

#include "flapsim/config/mav_case.hpp"

namespace flapsim::io {

/// Column names of a vehicle run, "name[unit]" (ARCHITECTURE.md §4).
/// With a controller, also its amplitude and bias per wing.
std::vector<std::string> flight_columns(bool controlled);
/// Values of a sample in the order of flight_columns(controlled).
void flight_values(const mav::FlightSample& s, bool controlled, std::vector<double>& out);

/// Simulates the case, streaming into `dir`; a diverging run leaves its samples and a "failed"
/// summary before the SimulationError propagates.
std::map<std::string, double> run_mav_case(const config::MavCase& mc, const std::string& dir,
                                           const integrate::ProgressFn& progress = {});

}  // namespace flapsim::io
