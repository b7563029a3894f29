#pragma once
/// @file
/// A pitching body (a 2D section or the wing tier's 3D wing) driven by the flow's hinge moment
/// (the weakly coupled FSI of Fig. 2.3 a, in one process): per time step the structure and the
/// flow exchange the pose of the body's block and the fluid's moment about the hinge.
///  - staggered (weak): RK4 with the hinge moment extrapolated from the last samples (Eq. 3.43),
///    then one flow step at the new pose; the dissertation's scheme. Unstable when the fluid's
///    added inertia exceeds the structure's by a margin (the added-mass effect, Sec. 2.3.6).
///  - strong: sub-iterations within the step (the flow restored and re-advanced each time) until
///    the pitch the structure returns equals the pitch the flow was given, with Aitken's dynamic
///    relaxation (Küttler & Wall 2008). The structure then steps with the flow's own time scheme
///    (BDF2, implicit Euler on the first step) at t_{n+1}: with RK4 and the moment interpolated
///    over the step, the converged pair of schemes had a growing odd-even mode once the added
///    inertia reached the section's (docs/theory/fsi.md); with one scheme for both it has none.
#include <string>
#include <vector>

#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/fsi/pitching_body.hpp"
#include "flapsim/integrate/extrapolated_rk4.hpp"

namespace flapsim::fsi {

enum class CouplingScheme { staggered, strong };

struct CouplingSettings {
  CouplingScheme scheme = CouplingScheme::staggered;
  /// Eq. (3.43): polynomial order r and samples N of the load extrapolation (the dissertation
  /// gives neither; the defaults of integrate::LoadHistory).
  int extrapolation_order = 2;
  int extrapolation_samples = 5;
  double tolerance = 1e-6;        ///< strong: |θ_structure - θ_flow| at convergence [rad]
  int max_subiterations = 30;     ///< strong: a step that needs more fails
  double initial_relaxation = 0.5;  ///< strong: Aitken's first relaxation factor
  double divergence_angle = 3.0;  ///< |θ| beyond this [rad]: the coupled run diverged
};

/// What one coupled step produced.
struct CoupledStep {
  double time = 0.0;
  PitchState state;
  double theta_ddot = 0.0;      ///< [rad/s^2]
  double moment_fluid = 0.0;    ///< about the pitch axis [N*m; N*m/m for a section]
  Vec3 moment_0 = Vec3::Zero();  ///< the whole fluid moment about the body's moment point, F0
  Vec3 force_fluid = Vec3::Zero();  ///< F0 [N; N/m for a section]
  int subiterations = 1;        ///< flow steps this step took
  double residual = 0.0;        ///< strong: last |θ_structure - θ_flow| [rad]
  cfd::StepReport flow;         ///< the last flow step's report (timings summed over sub-iterations)
  double coupling_seconds = 0.0;  ///< the step's wall time outside the flow solver
};

/// Couples a PitchingBody to the block `wing_block` of a FlowSimulation built with that block
/// driven and placed at the initial pitch.
class PitchCoupling {
 public:
  /// `wing_parts`: the patches (union names) or immersed block whose loads act on the body.
  /// The body must outlive the coupling.
  PitchCoupling(const PitchingBody& body, CouplingSettings settings, cfd::FlowSimulation& sim,
                  int wing_block, std::vector<std::string> wing_parts, PitchState initial);

  /// Advances structure and flow by dt. Throws SimulationError naming the time and the reason
  /// when the pitch diverges or the sub-iterations do not converge (the flow then holds the last
  /// sub-iterate).
  CoupledStep step(double dt);
  /// The latest step (after construction: the loads at the start).
  const CoupledStep& current() const { return current_; }

  /// The structure's side of a restart file: the pitch at the last two times and the moment
  /// samples of the extrapolation (3.43). The step's loads are measured again on resume.
  struct Restart {
    double time = 0.0;
    PitchState state, previous;
    bool has_previous = false;
    std::vector<double> history_t, history_moment;
  };
  Restart restart_data() const;
  /// Returns to `r`; the flow simulation must have been resumed to the same time first
  /// (ConfigError otherwise).
  void resume(const Restart& r);

 private:
  struct Rk4System;
  /// The structure's implicit step to t_new for the flow's moment there (BDF2, or implicit Euler
  /// with `first`).
  PitchState implicit_step(double t_new, double dt, double moment) const;
  /// The fluid's loads on the body about its hinge at time t (the flow's current placement).
  cfd::Loads hinge_loads(double t) const;
  /// Fills a step's fluid moment, force and pitch acceleration from its loads.
  void measure(CoupledStep& s, const cfd::Loads& loads) const;

  const PitchingBody& body_;
  CouplingSettings settings_;
  cfd::FlowSimulation& sim_;
  int block_;
  std::vector<std::string> parts_;
  integrate::LoadHistory<double> history_;
  CoupledStep current_;
  PitchState previous_;   ///< at t_{n-1} (BDF2)
  bool has_previous_ = false;
};

}  // namespace flapsim::fsi
