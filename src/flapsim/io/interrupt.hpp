#pragma once
/// @file
/// SIGINT and SIGTERM as a request to stop a long run at its next safe point (the end of a time
/// step), where it writes a last restart file and its summary, instead of dying mid-write.
/// While an InterruptGuard lives the signals only set a flag that the run loops poll; a second
/// signal of the same kind then ends the process as usual.

#include <string>

namespace flapsim::io {

/// Installs the handlers for its lifetime (the previous ones come back on destruction).
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

/// The signal that asked the run to stop (SIGINT, SIGTERM), or 0.
int interrupt_signal();

/// Forgets a request (tests).
void clear_interrupt();

/// "SIGINT", "SIGTERM" (or "signal N").
std::string signal_name(int sig);

/// The message of a run stopped by `sig` after `step` at time `t` [s], its restart file in
/// `checkpoint`, to be continued with `--restart dir`.
std::string stopped_message(int sig, long step, double t, const std::string& checkpoint, const std::string& dir);

}  // namespace flapsim::io
