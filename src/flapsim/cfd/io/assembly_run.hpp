#pragma once
/// @file
/// The run directory of `flapsim mesh assemble`: per block a .vtu of the cell status (and donor
/// block, orphan flag) at every assembly time with a .pvd series for ParaView, assembly.csv
/// (cells per status, orphans and timings per time) and summary.json. Written as the run goes:
/// a failed assembly leaves everything before it, and a summary saying what failed.

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "flapsim/cfd/overset_case.hpp"

namespace flapsim::cfd::io {

/// Assembles the case at each of its times into `dir`; returns the summary's results. Rethrows
/// the error of a failed assembly after writing the summary.
nlohmann::json run_overset_case(OversetCase& c, const std::string& dir,
                                const std::function<void(double)>& progress = {});

}  // namespace flapsim::cfd::io
