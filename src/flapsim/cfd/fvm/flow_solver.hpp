#pragma once
/// @file
/// Incompressible ALE finite volumes on one block (spec/cfd.md §3, §4, §7): collocated cell
/// velocity and pressure, SIMPLE outer iterations (Eqs. 4.8-4.12) with the Rhie-Chow face flux
/// (4.13) and the fixes (4.17) and (4.19), implicit Euler (4.3) or BDF2 in time, grid fluxes from
/// face swept volumes (4.5).
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "flapsim/cfd/fvm/flow_model.hpp"
#include "flapsim/cfd/fvm/flow_state.hpp"
#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/cfd/fvm/fv_geometry.hpp"
#include "flapsim/cfd/fvm/fv_matrix.hpp"
#include "flapsim/cfd/fvm/overset_coupling.hpp"

namespace flapsim::cfd::parallel {
class RowDistribution;
}

namespace flapsim::cfd::fvm {

/// Residuals of the last outer iteration of a step (or of a steady solve).
struct IterationReport {
  int outer_iterations = 0;
  /// ||b - A u||_1 / (||A u - A ubar||_1 + ||b - A ubar||_1) per component, before the solve
  /// (OpenFOAM's normalisation; ubar the mean)
  double momentum_residual[3] = {0, 0, 0};
  double continuity_residual = 0.0;  ///< sum_cells |sum_j F*_j| / sum_j |F*_j|, before correction
  double divergence_rms = 0.0;       ///< rms over cells of div u (Gauss, face-interpolated) [1/s]
  int momentum_iterations = 0;       ///< linear iterations, last outer iteration (all components)
  int pressure_iterations = 0;
  int linear_not_converged = 0;      ///< linear solves of the outer iteration that missed their tolerance
  bool converged = false;
  bool finite = true;  ///< false: a residual or a linear solve was not finite (divergence)
};

/// Grid motion of one time step: the volume each face swept from the old to the new node
/// positions (Eq. 4.5) and each boundary face centroid's velocity (walls move with it; interior
/// faces need only their swept volumes).
struct GridMotion {
  std::vector<double> swept_volumes;
  std::vector<Vec3> boundary_face_velocity;  ///< boundary face f - n_internal_faces()
};

/// Moves the mesh to `new_points` (MeshError, mesh unchanged, if a cell would invert) and
/// returns the step's grid motion: swept volumes (Eq. 4.5) and boundary face-centroid velocities
/// over dt.
GridMotion move_mesh(mesh::Mesh& mesh, std::vector<Vec3> new_points, double dt);

/// A face between a hidden cell of an immersed solid and an active cell (overset::BlockSpec::
/// immersed): a no-slip wall of the flow at the face, moving with the solid (a staircase
/// immersed boundary, spec/cfd.md unified framework (c), Fig. 4.19 d).
struct ImmersedFace {
  mesh::Index face = -1;
  mesh::Index cell = -1;    ///< the active (fluid) cell
  mesh::Index hidden = -1;  ///< the hidden (solid) cell
  Vec3 area_vector = Vec3::Zero();  ///< out of the fluid cell, into the solid
  double distance = 0.0;    ///< fluid cell centroid to the face, along the face normal
};

/// The flow solver of one block. Holds a reference to the mesh: a moving block's owner moves the
/// mesh, then calls advance() with the step's GridMotion.
class FlowSolver {
 public:
  /// Checks the model against the mesh (one condition per patch, a positive fluid) and builds
  /// the operators' pattern. Throws ConfigError naming the patch for a missing condition.
  FlowSolver(const mesh::Mesh& mesh, FlowModel model);
  ~FlowSolver();
  FlowSolver(const FlowSolver&) = delete;
  FlowSolver& operator=(const FlowSolver&) = delete;

  const FlowModel& model() const { return model_; }
  const mesh::Mesh& mesh() const { return mesh_; }
  const FvGeometry& geometry() const { return geometry_; }

  /// A state with uniform velocity and pressure (or the given fields) and its face fluxes.
  FlowState initial_state(const Vec3& velocity, double pressure, double time = 0.0) const;
  FlowState initial_state(const std::function<Vec3(const Vec3&)>& velocity,
                          const std::function<double(const Vec3&)>& pressure,
                          double time = 0.0) const;

  /// One time step of size dt to state.time + dt, with the implicit Euler or BDF2 scheme of the
  /// model (a steady model is refused). `motion`: the mesh has moved for this step. Throws
  /// SimulationError if the fields stop being finite or the step diverges (rms of div u times dt
  /// above 10 cell volumes); the state is then the one before the step.
  IterationReport advance(FlowState& state, double dt, const GridMotion* motion = nullptr);

  /// Steady SIMPLE iterations until the residuals fall below the tolerance or the iteration
  /// limit; `progress` is called after every outer iteration.
  IterationReport solve_steady(FlowState& state,
                               const std::function<void(const IterationReport&)>& progress = {});

  /// Couples the blocks of a union mesh (mesh::MeshUnion) through an overset assembly: fringe
  /// rows interpolate from their donors, hidden cells leave the computation. Call after every
  /// assembly (the grids moved); cells uncovered since the last one take their values from
  /// their non-hidden neighbours, and the fringe cells from their donors.
  void set_overset(OversetCoupling coupling, FlowState& state);
  const OversetCoupling& overset() const { return coupling_; }

  /// The immersed faces of the current coupling (found by set_overset: faces between a hidden
  /// and an active cell, which only an immersed solid makes).
  const std::vector<ImmersedFace>& immersed_faces() const { return immersed_; }
  /// The solids' velocity at each immersed face (zero after set_overset; a moving solid's owner
  /// sets it every step). Throws ConfigError for a size that does not match immersed_faces().
  void set_immersed_velocity(std::vector<Vec3> velocity);
  /// Force of the fluid on the solid behind the listed immersed faces (indices into
  /// immersed_faces()) and its moment about `point`, as patch_forces() does for a wall patch.
  PatchForces immersed_forces(const FlowState& state, std::span<const std::size_t> faces,
                              const Vec3& point) const;

  /// What the solver carries from one step to the next besides the FlowState: the geometry of
  /// the current grid, the lagged gradients of the non-orthogonal and high-order corrections,
  /// the interpolation faces' relaxation memory and the linear solvers' last solutions (initial
  /// guesses). Saved with the state for coupling sub-iterations and restarts.
  struct Memory {
    FvGeometry geometry;
    std::vector<Vec3> grad_u[3], grad_p, grad_pc;
    std::vector<double> relaxation_memory, iface_velocity_flux;
    Eigen::VectorXd pc, x;
  };
  /// The memory; without the geometry (`with_geometry` false: a restart file's, which rebuilds it
  /// from the placement) its copy is not made.
  Memory memory(bool with_geometry = true) const;
  /// Returns to a saved memory. The mesh (and the overset coupling, set_overset()) must be
  /// back at the saved placement first; ConfigError for a memory of another mesh.
  void restore(const Memory& memory);
  /// The linear solvers build their preconditioners anew at their next solve (after a save or a
  /// restore, so that both continue alike).
  void restart_linear_setup();
  /// The solids' velocity at the immersed faces (set_immersed_velocity()).
  const std::vector<Vec3>& immersed_velocity() const { return immersed_velocity_; }

  /// Pressure gradient of the current state (Gauss or least squares, as the model says).
  std::vector<Vec3> pressure_gradient(const FlowState& state) const;
  /// Velocity gradient (row k: grad u_k) per cell.
  std::vector<Mat3> velocity_gradient(const FlowState& state) const;
  /// Vorticity curl u per cell (of velocity_gradient, without storing the whole tensor).
  std::vector<Vec3> vorticity(const FlowState& state) const;
  /// Bytes held by the solver's operators and work arrays (memory per cell report).
  std::size_t memory_bytes() const;
  std::string linear_solver_names() const;

  /// Runs a parallel run's share of the work (parallel/row_distribution.hpp): this rank assembles
  /// and solves the rows of its own cells (the distributed backends of make_linear_solver), and
  /// the values the other ranks read of them (gradients, V/a_P) are exchanged, so every rank keeps
  /// the whole fields (replicated data, docs/design.md). ConfigError for a linear solver that
  /// runs on one rank only (the multigrid alone, GMRES with it) or a distribution of another
  /// mesh. Null: serial again.
  void set_distribution(std::shared_ptr<const parallel::RowDistribution> rows);
  const parallel::RowDistribution* distribution() const { return distribution_.get(); }
  /// A parallel run's face values (fluxes and their histories, the under-relaxation memory) are
  /// exact on the faces of a rank's own cells only; this gives every rank every face's value
  /// from the rank that owns its owner cell (before a restart file is written). Collective.
  void exchange_faces(FlowState& state);
  /// Wall time spent in the linear solves (momentum and pressure) since construction [s].
  double linear_solve_seconds() const { return linear_seconds_; }

 private:
  struct Work;
  IterationReport outer_iteration(FlowState& state, double dt, bool transient);
  void update_boundary_values(FlowState& state, double t, bool pressure_only) const;
  /// Steps 2-5 of SIMPLE: Rhie-Chow fluxes of the current velocity, the pressure correction and
  /// the corrections (`first`: the continuity residual of the report is this one's).
  void pressure_correction(FlowState& state, bool transient, bool first, IterationReport& report);
  /// PISO: adds the neighbours' share of the last velocity correction (Issa 1986).
  void neighbour_correction(FlowState& state);
  void finish_step(FlowState& state);
  /// Cell gradient (Gauss or least squares); `immersed` (empty, or one value per immersed face)
  /// replaces the hidden cell's value at the immersed faces by the face value.
  void gradient(std::span<const double> phi, std::span<const double> boundary,
                std::vector<Vec3>& grad, std::vector<Vec3>& previous,
                std::span<const double> immersed = {}, bool split = false) const;
  /// Pressure at the immersed faces (zero normal gradient, extrapolated like a wall's), also
  /// given to the hidden cells behind them.
  void update_immersed_values(FlowState& state, std::vector<double>& pressure) const;
  /// Replaces, in a cell gradient just computed, each immersed face's contribution of the hidden
  /// cell by `face_values` (one per immersed face, or none); `previous` and `high_order` as the
  /// Gauss gradient used them.
  void correct_immersed_gradient(std::span<const double> phi, std::span<const double> face_values,
                                 std::span<const Vec3> previous, bool high_order,
                                 std::vector<Vec3>& grad) const;

  /// Fringe values from their donors (cell values or gradients).
  template <class T>
  void interpolate_fringe(std::vector<T>& values) const;
  bool skip_face(Index f) const;
  /// The (4.6) bracket within non_orthogonal_limit of the implicit difference.
  double limit_non_orthogonal(double bracket, double difference) const;
  /// Gradient of the pressure correction into work_->grad_pc (its boundary values set first).
  void pressure_correction_gradient(const linear::Vector& pc);
  /// One non-orthogonal corrector's explicit face fluxes (work_->nonorth_flux) and their sources
  /// in the pressure correction's right-hand side.
  void add_non_orthogonal_flux(Index pin, bool loose);

  /// Calls use(k, grad u_k) for each velocity component in turn.
  void for_velocity_gradient(const FlowState& s, const std::function<void(int, std::span<const Vec3>)>& use) const;

  const mesh::Mesh& mesh_;
  FlowModel model_;
  OversetCoupling coupling_;
  FvGeometry geometry_;
  bool has_fixed_pressure_ = false;
  bool has_overset_patch_ = false;
  std::vector<ImmersedFace> immersed_;
  std::vector<Vec3> immersed_velocity_;
  void require_coupling() const;
  std::unique_ptr<Work> work_;
  std::shared_ptr<const parallel::RowDistribution> distribution_;
  // The interior faces this rank computes (all of them serially; in a parallel run those of its
  // own cells), and which cells it owns (empty serially).
  std::vector<Index> faces_;
  std::vector<Index> cells_;  // the cells this rank computes (all serially)
  std::vector<char> own_;
  /// This rank's cells for the gradient functions: empty (all) serially.
  std::span<const Index> own_cells() const { return own_.empty() ? std::span<const Index>{} : std::span<const Index>(cells_); }
  std::vector<Index> face_order_;  // parallel: the faces rank after rank (by their owner cell)
  std::vector<int> face_start_;    // and where each rank's begin (size ranks + 1)
  /// faces_, cells_, own_ and the face order for the current distribution (all serially).
  void set_work_lists();
  /// The overset coupling's row status and blocks for the linear solvers.
  linear::RowStructure row_structure() const;
  bool owns(Index c) const { return own_.empty() || own_[static_cast<std::size_t>(c)]; }
  /// Every rank's values of its own cells, to all ranks (a no-op serially).
  void exchange_cells(std::vector<double>& v) const;
  void exchange_cells(std::vector<Vec3>& v) const;
  void exchange_faces(std::vector<double>& v) const;
  /// Sums over the ranks in place; whether every rank says true.
  void total(std::span<double> values) const;
  bool agree(bool mine) const;
  double linear_seconds_ = 0.0;
  int auto_non_orthogonal_correctors_ = 0;  ///< used when the model leaves them automatic
};

}  // namespace flapsim::cfd::fvm
