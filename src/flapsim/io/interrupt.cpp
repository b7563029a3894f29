#include "flapsim/io/interrupt.hpp"

#include <fmt/format.h>

#include <csignal>

namespace flapsim::io {

namespace {

volatile std::sig_atomic_t requested = 0;
struct sigaction previous_int, previous_term;

extern "C" void on_signal(int sig) {
  requested = sig;
  // The next one of the kind is the default action: a run that does not reach its safe point
  // can still be stopped.
  std::signal(sig, SIG_DFL);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &previous_int);
  sigaction(SIGTERM, &sa, &previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

int interrupt_signal() { return requested; }

void clear_interrupt() { requested = 0; }

std::string signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : fmt::format("signal {}", sig);
}

std::string stopped_message(int sig, long step, double t, const std::string& checkpoint, const std::string& dir) {
  return fmt::format("stopped by {} after step {} (t = {:.6g} s); restart file {}: continue with --restart {}",
                     signal_name(sig), step, t, checkpoint, dir);
}

}  // namespace flapsim::io
