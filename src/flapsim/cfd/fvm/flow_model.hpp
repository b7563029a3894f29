#pragma once
/// @file
/// Immutable parameters of an incompressible flow computation (spec/cfd.md §1, §3, §4, §7): the
/// fluid, the discretisation, the pressure-velocity coupling and its three smoothness fixes, the
/// linear solvers and the boundary conditions. The evolving fields live in FlowState.
#include <functional>

#include "flapsim/cfd/fvm/boundary_condition.hpp"
#include "flapsim/cfd/linear/linear_solver.hpp"

namespace flapsim::cfd::fvm {

/// Newtonian fluid. Defaults: Fluent's default air, which the Chapter 4 cases imply
/// (Re = 68.5 for the 1 m cavity with a 0.001 m/s lid; spec/cfd.md §8).
struct Fluid {
  double density = 1.225;       ///< [kg/m^3]
  double viscosity = 1.7894e-5;  ///< dynamic [Pa*s]
};

enum class TimeScheme { steady, euler, bdf2 };       ///< Eq. (4.3) implicit Euler; BDF2
enum class ConvectionScheme { upwind, linear_upwind, central };
enum class GradientScheme { gauss, least_squares };  ///< Eq. (4.7) Gauss; weighted least squares

/// Spatial and temporal discretisation.
struct Discretisation {
  TimeScheme time = TimeScheme::euler;
  /// upwind: Eq. (4.4), first order. linear_upwind: upwind value plus the limited (Barth-Jespersen)
  /// upwind-cell gradient, second order and bounded, by deferred correction. central: face
  /// interpolation by deferred correction, second order and unbounded (manufactured solutions).
  ConvectionScheme convection = ConvectionScheme::linear_upwind;
  GradientScheme gradient = GradientScheme::gauss;
  bool non_orthogonal_correction = true;  ///< the explicit bracket of Eq. (4.6)
  /// Bound on the (4.6) bracket relative to the implicit difference u_N - u_P at each face: the
  /// psi of OpenFOAM's `limited psi` (|bracket| <= psi / (1 - psi) |u_N - u_P|). 1: unlimited.
  /// The lagged bracket is the larger part on faces 60-70 degrees non-orthogonal (gmsh's
  /// tetrahedra) and, unlimited, lets SIMPLE grow there.
  double non_orthogonal_limit = 1.0;
  /// Bound on the gain of the lagged (4.17) skewness corrections per cell (FvGeometry::build):
  /// below 1 the lagged-gradient iteration contracts. At 1 no shipped hexahedral, O-grid or
  /// triangle mesh is touched, and gmsh's tetrahedra converge. Infinity: unlimited (the
  /// dissertation's).
  double skewness_limit = 1.0;
};

/// Pressure-velocity coupling: SIMPLE steps 1-5 (Eqs. 4.8-4.12) with Rhie-Chow faces (4.13).
struct PressureVelocityCoupling {
  int max_outer_iterations = 20;         ///< per time step (steady: in all)
  int first_step_outer_iterations = 200;  ///< Sec. 4.3.2: solve the first step to a small residual
  double tolerance = 1e-6;               ///< on the normalised momentum and continuity residuals
  double velocity_relaxation = 0.7;  ///< momentum under-relaxation (not given in print; spec §4 choice)
  double pressure_relaxation = 0.3;  ///< alpha_p of Eq. (4.12)
  /// Eq. (4.17): face values after the corrections from the distance weight along the centroid
  /// line plus the gradient correction to the face centroid; off: the midpoint mean of (4.16).
  bool high_order_face_interpolation = true;
  /// Eq. (4.19): the predicted face velocity keeps the previous step's face velocity instead of
  /// the interpolated transient part, so the pressure coupling does not fade as dt -> 0.
  bool small_time_step_fix = true;
  /// Eq. (4.21) loose coupling of the pressure correction at interpolation cells; off: the strong
  /// coupling of Eq. (4.11).
  bool loose_overset_coupling = true;
  /// Pressure corrections per outer iteration of a time step: 1 is SIMPLE; 2 or more are PISO's
  /// correctors (Issa 1986; icoFoam's nCorrectors), each after adding the neighbours' share of
  /// the last velocity correction. Needs pressure_relaxation = 1 (PISO does not relax).
  int pressure_correctors = 1;
  /// Extra solves of each pressure correction with the part of the faces' p' flux that the
  /// matrix leaves out (k = S - A d / (d . n), explicit; OpenFOAM's nNonOrthogonalCorrectors).
  /// -1: automatic, one on meshes with tetrahedra or pyramids (faces 40-70 degrees
  /// non-orthogonal; SIMPLE diverged there without it unless the pressure was relaxed hard),
  /// none otherwise. The converged solution does not depend on the count.
  int non_orthogonal_correctors = -1;
  linear::LinearSolverSettings momentum_solver{linear::Method::bicgstab,
                                               linear::Preconditioner::ilu0, 1e-3, 1e-30, 200, 30, 1, {}};
  /// The overset-aware agglomeration multigrid (Sec. 4.2.2) inside BiCGStab rather than alone:
  /// the interpolation rows of overset grids make the matrix non-symmetric and not an M-matrix
  /// (spec/cfd.md §6 P0, P2), where a stand-alone cycle needs many more iterations. Every shipped
  /// flow case ran 16-33 % faster with it than with hypre's BoomerAMG inside BiCGStab (one
  /// hierarchy per two solves), the former default, to the same forces (docs/performance.md).
  linear::LinearSolverSettings pressure_solver{linear::Method::bicgstab, linear::Preconditioner::multigrid,
                                               1e-3, 1e-30, 200, 30, 1, {}};
};

/// Momentum source per unit volume [N/m^3] at position x and time t (manufactured solutions).
using BodyForce = std::function<mesh::Vec3(const mesh::Vec3& x, double t)>;

/// Everything that does not change during a run.
struct FlowModel {
  Fluid fluid;
  Discretisation discretisation;
  PressureVelocityCoupling coupling;
  BoundaryConditions boundaries;  ///< one per patch of the mesh
  BodyForce body_force;           ///< empty: none
};

}  // namespace flapsim::cfd::fvm
