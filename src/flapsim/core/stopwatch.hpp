#pragma once
/// @file
/// Wall-clock intervals for the timings that runs report (seconds as double).
#include <chrono>

namespace flapsim {

using SteadyClock = std::chrono::steady_clock;

/// Seconds from `t0` to now.
inline double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace flapsim
