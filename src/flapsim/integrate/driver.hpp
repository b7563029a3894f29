#pragma once
/// @file
/// Runs a split system (see schemes.hpp) from t0 to t_end and hands the state to an observer at
/// evenly spaced output times. Fixed-step schemes output every k-th step; the adaptive scheme
/// interpolates its dense output at the output times.

#include <fmt/format.h>

#include <cmath>
#include <concepts>
#include <functional>

#include "flapsim/core/error.hpp"
#include "flapsim/integrate/extrapolated_rk4.hpp"
#include "flapsim/integrate/schemes.hpp"

namespace flapsim::integrate {

/// Step control.
struct StepSettings {
  Scheme scheme = Scheme::kRk4;
  double dt = 1e-5;        ///< fixed step, or the initial step of the adaptive scheme [s]
  double rtol = 1e-8;      ///< adaptive only
  double atol = 1e-10;     ///< adaptive only
  double output_dt = 0;    ///< spacing of output samples [s]; 0 means every step
  int extrapolation_order = 2;    ///< r of Eq. (3.43)
  int extrapolation_samples = 5;  ///< N of Eq. (3.43)
};

/// Called every 1024 steps with the current time, e.g. to report progress.
using ProgressFn = std::function<void(double t)>;

namespace detail {

template <class State>
void check_finite(const State& y, double t) {
  for (double v : y)
    if (!std::isfinite(v))
      throw SimulationError(fmt::format("the solution became non-finite at t = {:.6g} s", t));
}

template <class System>
constexpr bool has_after_step = requires(System& s, double t, typename System::State& y) {
  s.after_step(t, y);
};

/// A system whose post-step change may be only a change of coordinates (a chart switch), after
/// which the adaptive scheme can start again from the step's end.
template <class System>
constexpr bool has_restartable_after_step = requires(const System& s) {
  { s.after_step_only_changes_coordinates() } -> std::convertible_to<bool>;
};

/// A system whose loads are expressed in coordinates that after_step() may change (a chart
/// switch) counts the changes; load samples from before one must not be extrapolated after it.
template <class System>
constexpr bool has_load_epoch = requires(const System& s) {
  { s.load_epoch() } -> std::convertible_to<long>;
};

}  // namespace detail

/// Integrates `sys` from (t0, y0) to t_end. `observe(t, y)` gets t0 and every output time.
/// Throws SimulationError on a non-finite state or a collapsing adaptive step; the observer has
/// then already seen every output time before the failure.
template <class System, class Observer>
typename System::State run(System& sys, typename System::State y, double t0, double t_end,
                           const StepSettings& s, Observer&& observe, const ProgressFn& progress = {}) {
  using State = typename System::State;
  if (!(t_end > t0)) throw SimulationError(fmt::format("empty time span [{:g}, {:g}] s", t0, t_end));
  const double out_dt = s.output_dt > 0 ? s.output_dt : s.dt;
  // Output at t0 + k out_dt, k = 1..n_full, and once more at t_end if it is not on that grid.
  const double span = t_end - t0;
  const long n_full = static_cast<long>(std::floor(span / out_dt * (1 + 1e-12) + 1e-9));
  const bool tail = span - static_cast<double>(n_full) * out_dt > 1e-9 * out_dt;
  const auto t_at = [&](long k) {
    return k > n_full ? t_end : t0 + static_cast<double>(k) * out_dt;
  };
  const long n_out = n_full + (tail ? 1 : 0);
  observe(t0, y);
  if (s.scheme != Scheme::kDormandPrince) {
    const long per_out = std::max(1L, std::lround(out_dt / s.dt));
    long step = 0;
    LoadHistory<typename System::Load> history{s.extrapolation_order, s.extrapolation_samples, {}, {}};
    long epoch = 0;
    if constexpr (detail::has_load_epoch<System>) epoch = sys.load_epoch();
    for (long k = 1; k <= n_out; ++k) {
      const double ta = t_at(k - 1), tb = t_at(k);
      // Whole output intervals take per_out equal steps; the tail interval as many as keep h <= dt.
      const long m = k <= n_full ? per_out
                                 : std::max(1L, static_cast<long>(std::ceil((tb - ta) / s.dt - 1e-9)));
      const double h = (tb - ta) / static_cast<double>(m);
      for (long j = 0; j < m; ++j, ++step) {
        const double t = ta + static_cast<double>(j) * h;
        if (s.scheme == Scheme::kModifiedEuler) modified_euler_step(sys, t, y, h);
        else if (s.scheme == Scheme::kExtrapolatedRk4) extrapolated_rk4_step(sys, t, y, h, history);
        else rk4_step(sys, t, y, h);
        if constexpr (detail::has_after_step<System>) sys.after_step(t + h, y);
        if constexpr (detail::has_load_epoch<System>) {
          // The samples are in the old coordinates: the extrapolation (3.43) starts again, its
          // order rising with the samples taken in the new ones.
          if (sys.load_epoch() != epoch) history.clear(), epoch = sys.load_epoch();
        }
        detail::check_finite(y, t + h);
        if (progress && (step & 1023) == 1023) progress(t + h);
      }
      observe(tb, y);
    }
    return y;
  }
  // A post-step projection would invalidate the dense output between steps; a change of
  // coordinates at a step's end does not: the outputs inside the step are taken first, in the
  // old coordinates, and the scheme starts again from the converted state.
  bool restart_after_step = false;
  if constexpr (detail::has_after_step<System>) {
    bool only_coordinates = false;
    if constexpr (detail::has_restartable_after_step<System>)
      only_coordinates = sys.after_step_only_changes_coordinates();
    if (sys.projects_after_step() && !only_coordinates)
      throw SimulationError("the adaptive scheme cannot apply a post-step projection (limiter, "
                            "lagged added mass); use a fixed-step scheme");
    restart_after_step = sys.projects_after_step();
  }
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(s.atol, s.rtol, odeint::runge_kutta_dopri5<State>());
  FullRhs<System> rhs{&sys};
  stepper.initialize(y, t0, s.dt);
  long k = 1, steps = 0;
  State yo = y;
  while (k <= n_out) {
    const auto [ta, tb] = stepper.do_step(rhs);
    detail::check_finite(stepper.current_state(), tb);
    if (!(tb - ta > 1e-14 * std::max(1.0, std::abs(tb))))
      throw SimulationError(fmt::format("adaptive step size collapsed at t = {:.6g} s", tb));
    while (k <= n_out && t_at(k) <= tb) {
      stepper.calc_state(t_at(k), yo);
      observe(t_at(k), yo);
      ++k;
    }
    if constexpr (detail::has_after_step<System>) {
      if (restart_after_step) {
        State yc = stepper.current_state();
        sys.after_step(tb, yc);
        if (yc != stepper.current_state()) stepper.initialize(yc, tb, stepper.current_time_step());
      }
    }
    if (progress && (++steps & 1023) == 0) progress(tb);
  }
  return yo;
}

}  // namespace flapsim::integrate
