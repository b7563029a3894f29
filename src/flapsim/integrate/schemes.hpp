#pragma once
/// @file
/// Time integrators for first-order systems y' = f(t, y, L(t, y)) whose "load" L (aerodynamic
/// forces) may be frozen over a step, as when it comes from a flow solver.
///
/// A system type provides
///   using State = std::array<double, N>;  using Load = ...;
///   Load  load(double t, const State& y) const;
///   State derivative(double t, const State& y, const Load& load) const;
/// and optionally `void after_step(double t, State& y)` (a post-step projection such as the
/// geometric pitch limiter of Eq. 2.22) with `bool projects_after_step() const` saying whether it
/// changes anything (the adaptive scheme refuses systems that do).
///
/// RK4 and Dormand–Prince come from Boost.Odeint; the dissertation's incomplete modified Euler
/// scheme (Eq. 2.11) has no library implementation and is written here.

#include <array>
#include <concepts>
// The steppers used, not <boost/numeric/odeint.hpp>: that header pulls in every stepper, uBLAS
// and the multiprecision adaptors, about 250 000 lines in every file that includes this one.
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/generation/make_dense_output.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <string>

namespace flapsim::integrate {

enum class Scheme {
  kModifiedEuler,  ///< Eq. (2.11): Heun with the load frozen at t_n (2nd order when L is smooth)
  kRk4,            ///< classic fourth-order Runge–Kutta, load re-evaluated at every stage
  kDormandPrince,  ///< adaptive Dormand–Prince 5(4) with dense output at the output times
  kExtrapolatedRk4,  ///< Eq. (3.43): RK4 with loads extrapolated from past steps (CFD coupling)
};

std::string to_string(Scheme s);

/// Systems may fuse load() and derivative() into one `State rhs(t, y)` to share work between
/// them; it must equal derivative(t, y, load(t, y)).
template <class System>
constexpr bool has_fused_rhs = requires(const System& s, double t, const typename System::State& y) {
  { s.rhs(t, y) } -> std::same_as<typename System::State>;
};

/// Adapts a split system to odeint's f(y, dydt, t) signature (load evaluated at each stage).
template <class System>
struct FullRhs {
  const System* sys;
  void operator()(const typename System::State& y, typename System::State& dydt, double t) const {
    if constexpr (has_fused_rhs<System>) dydt = sys->rhs(t, y);
    else dydt = sys->derivative(t, y, sys->load(t, y));
  }
};

/// One step of the incomplete modified Euler scheme, Eq. (2.11): predictor and corrector use the
/// load of t_n; only the structural part is re-evaluated at t_{n+1}.
template <class System>
void modified_euler_step(const System& sys, double t, typename System::State& y, double h,
                         const typename System::Load& load) {
  using State = typename System::State;
  const State k1 = sys.derivative(t, y, load);
  State ys;
  for (std::size_t i = 0; i < y.size(); ++i) ys[i] = y[i] + h * k1[i];
  const State k2 = sys.derivative(t + h, ys, load);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += 0.5 * h * (k1[i] + k2[i]);
}

/// The same with the load of t_n evaluated here.
template <class System>
void modified_euler_step(const System& sys, double t, typename System::State& y, double h) {
  modified_euler_step(sys, t, y, h, sys.load(t, y));
}

/// One classic RK4 step (Boost.Odeint).
template <class System>
void rk4_step(const System& sys, double t, typename System::State& y, double h) {
  boost::numeric::odeint::runge_kutta4<typename System::State> stepper;
  stepper.do_step(FullRhs<System>{&sys}, y, t, h);
}

/// One fixed-size Dormand–Prince 5(4) step (Boost.Odeint), used to measure its order.
template <class System>
void dopri5_step(const System& sys, double t, typename System::State& y, double h) {
  boost::numeric::odeint::runge_kutta_dopri5<typename System::State> stepper;
  stepper.do_step(FullRhs<System>{&sys}, y, t, h);
}

}  // namespace flapsim::integrate
