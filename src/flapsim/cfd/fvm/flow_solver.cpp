#include "flapsim/cfd/fvm/flow_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "flapsim/cfd/fvm/gradient.hpp"
#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/cfd/overset/stencil.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/cfd/parallel/row_distribution.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"

namespace flapsim::cfd::fvm {

namespace {
// Whether the pressure correction gets a non-orthogonal corrector by default: on meshes with
// tetrahedra or pyramids (faces 40-70 degrees non-orthogonal everywhere), where SIMPLE with the
// default relaxation diverged without one even on a structured tetrahedral cube; hexahedral,
// prism-only and 2D meshes keep the single solve (their converged solutions are the same).
bool needs_non_orthogonal_corrector(const mesh::Mesh& m) {
  for (Index c = 0; c < m.n_cells(); ++c)
    if (m.cell_type(c) == mesh::CellType::tetra || m.cell_type(c) == mesh::CellType::pyramid) return true;
  return false;
}

// Coefficients of the time derivative (c0 phi^n + c1 phi^{n-1} + c2 phi^{n-2}) / dt.
struct TimeCoefficients {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;
};

TimeCoefficients time_coefficients(TimeScheme scheme, int levels) {
  if (scheme == TimeScheme::bdf2 && levels >= 2) return {1.5, -2.0, 0.5};
  return {1.0, -1.0, 0.0};
}

// rms(div u) * dt above which an unsteady step counts as diverged: a converged incompressible
// step has it far below 1 (under 1e-2 on the shipped cases); a blow-up passes 10 within a few steps.
constexpr double kDivergedVolumeFraction = 10.0;

// Finite and not absurdly large (a diverging linear solve can return huge finite values).
bool all_finite(const FlowState& s) {
  constexpr double huge = 1e150;
  for (const Vec3& u : s.velocity)
    if (!u.allFinite() || u.cwiseAbs().maxCoeff() > huge) return false;
  for (double p : s.pressure)
    if (!std::isfinite(p) || std::abs(p) > huge) return false;
  return true;
}

}  // namespace

// Operators and work arrays, allocated once per solver.
struct FlowSolver::Work {
  explicit Work(const mesh::Mesh& m) : momentum(m), pressure(m) {}
  FvMatrix momentum;
  FvMatrix pressure;
  std::unique_ptr<linear::LinearSolver> momentum_solver;
  std::unique_ptr<linear::LinearSolver> pressure_solver;
  linear::Vector rhs[3];
  linear::Vector x;
  linear::Vector pc;   // pressure correction p'
  linear::Vector residual;
  linear::Vector row_sum;
  std::vector<Vec3> limited[3];  // linear-upwind's limited gradients
  FlowState backup;              // advance(): the state before the step
  linear::Vector pc_rhs;
  std::vector<double> component[3];           // u_k per cell
  std::vector<double> boundary_component[3];  // u_k per boundary face
  std::vector<Vec3> grad_u[3];
  std::vector<Vec3> grad_p;
  std::vector<Vec3> grad_pc;
  std::vector<Vec3> scratch;
  std::vector<double> volume_over_a;       // V / a_P (relaxed)
  std::vector<double> nonorth_flux;  // explicit non-orthogonal part of the flux correction
  linear::Vector pc_rhs_base;
  std::vector<double> transient_weight;    // rho V / (dt a_P): the transient share of u_pred
  std::vector<double> grid_flux;           // F_g per face
  std::vector<double> relaxation_memory;   // (1 - alpha) (F - ubar . S) per face
  std::vector<double> swept;               // this step's swept volumes
  std::vector<double> pc_boundary;
  std::vector<double> divergence;
  std::vector<Vec3> face_velocity;  // grid velocity per boundary face (empty: static mesh)
  // Eq. (4.21) interpolation faces of the fringe cells: the face, its cell, and the weights of
  // the cell's donors at the face centroid (parallel to the donor range of the cell).
  std::vector<Index> iface_face, iface_cell, iface_offsets{0};
  std::vector<double> iface_weights;
  std::vector<double> iface_flux;   // F*_I, then F_I
  std::vector<double> iface_coef;   // (V/a)_c A / d.n
  std::vector<double> iface_velocity_flux;  // u_I . S of the last iterate (relaxation memory)
  // Values at the immersed faces: velocity components, pressure, pressure correction.
  std::vector<double> ib_component[3], ib_pressure, ib_pc;
  std::vector<Vec3> u_before, u_last;  // PISO: the velocity at the start of the last corrector
  TimeCoefficients tc;
};

GridMotion move_mesh(mesh::Mesh& m, std::vector<Vec3> new_points, double dt) {
  GridMotion motion;
  const Index ni = m.n_internal_faces();
  std::vector<Vec3> old_centroids(m.face_centroids().begin() + ni, m.face_centroids().end());
  motion.swept_volumes = mesh::face_swept_volumes(m, m.points(), new_points);
  m.move_points(std::move(new_points));
  motion.boundary_face_velocity.resize(old_centroids.size());
  for (std::size_t b = 0; b < old_centroids.size(); ++b)
    motion.boundary_face_velocity[b] = (m.face_centroid(ni + static_cast<Index>(b)) - old_centroids[b]) / dt;
  return motion;
}

FlowSolver::FlowSolver(const mesh::Mesh& m, FlowModel model)
    : mesh_(m), model_(std::move(model)),
      geometry_(FvGeometry::build(m, model_.discretisation.skewness_limit)),
      work_(std::make_unique<Work>(m)), auto_non_orthogonal_correctors_(needs_non_orthogonal_corrector(m) ? 1 : 0) {
  if (!(model_.fluid.density > 0.0) || !(model_.fluid.viscosity > 0.0))
    throw ConfigError("flow model: density and viscosity must be positive");
  if (model_.coupling.pressure_correctors < 1 || model_.coupling.pressure_correctors > 20)
    throw ConfigError(fmt::format("flow model: pressure_correctors = {} (1..20)",
                                  model_.coupling.pressure_correctors));
  if (model_.coupling.pressure_correctors > 1 && model_.coupling.pressure_relaxation != 1.0)
    throw ConfigError(fmt::format("flow model: {} pressure correctors (PISO) need pressure relaxation 1, "
                                  "not {}", model_.coupling.pressure_correctors,
                                  model_.coupling.pressure_relaxation));
  const auto& patches = m.patches();
  if (model_.boundaries.size() != patches.size())
    throw ConfigError(fmt::format("mesh '{}': {} boundary conditions for {} patches", m.name(),
                                  model_.boundaries.size(), patches.size()));
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const BcType t = model_.boundaries[i].type;
    if (t == BcType::pressure_outlet && patches[i].size > 0) has_fixed_pressure_ = true;
    if (t == BcType::overset && patches[i].size > 0) has_overset_patch_ = true;
  }
  set_work_lists();
  Work& w = *work_;
  w.momentum_solver = linear::make_linear_solver(model_.coupling.momentum_solver);
  w.pressure_solver = linear::make_linear_solver(model_.coupling.pressure_solver);
  const std::size_t nc = static_cast<std::size_t>(m.n_cells());
  const std::size_t nf = static_cast<std::size_t>(m.n_faces());
  const std::size_t nb = nf - static_cast<std::size_t>(m.n_internal_faces());
  for (int k = 0; k < 3; ++k) {
    w.rhs[k].resize(static_cast<Eigen::Index>(nc));
    w.component[k].resize(nc);
    w.boundary_component[k].resize(nb);
    w.grad_u[k].assign(nc, Vec3::Zero());
  }
  w.x.resize(static_cast<Eigen::Index>(nc));
  w.row_sum.setZero(static_cast<Eigen::Index>(nc));
  w.pc.resize(static_cast<Eigen::Index>(nc));
  w.pc_rhs.resize(static_cast<Eigen::Index>(nc));
  w.grad_p.assign(nc, Vec3::Zero());
  w.grad_pc.assign(nc, Vec3::Zero());
  w.scratch.assign(nc, Vec3::Zero());
  w.volume_over_a.assign(nc, 0.0);
  w.nonorth_flux.assign(static_cast<std::size_t>(m.n_faces()), 0.0);
  w.transient_weight.assign(nc, 0.0);
  w.grid_flux.assign(nf, 0.0);
  w.relaxation_memory.assign(nf, 0.0);
  w.pc_boundary.assign(nb, 0.0);
  w.divergence.assign(nc, 0.0);
}

FlowSolver::~FlowSolver() = default;

FlowSolver::Memory FlowSolver::memory(bool with_geometry) const {
  const Work& w = *work_;
  Memory m{with_geometry ? geometry_ : FvGeometry{}, {w.grad_u[0], w.grad_u[1], w.grad_u[2]}, w.grad_p, w.grad_pc,
           w.relaxation_memory, w.iface_velocity_flux, w.pc, w.x};
  return m;
}

void FlowSolver::set_distribution(std::shared_ptr<const parallel::RowDistribution> rows) {
  Work& w = *work_;
  const bool distributed = rows != nullptr && rows->ranks() > 1;
  if (rows != nullptr && rows->n_cells() != mesh_.n_cells())
    throw ConfigError(fmt::format("flow solver: a distribution of {} cells for a mesh of {}", rows->n_cells(),
                                  mesh_.n_cells()));
  // A parallel run's backends are the distributed ones (make_linear_solver).
  w.momentum_solver = linear::make_linear_solver(model_.coupling.momentum_solver, distributed);
  w.pressure_solver = linear::make_linear_solver(model_.coupling.pressure_solver, distributed);
  for (auto* solver : {w.momentum_solver.get(), w.pressure_solver.get()}) {
    solver->set_distribution(rows);
    if (!coupling_.empty()) solver->set_row_structure(row_structure());
  }
  distribution_ = std::move(rows);
  set_work_lists();
}

linear::RowStructure FlowSolver::row_structure() const {
  linear::RowStructure rows;
  rows.status = coupling_.status;
  rows.block_start.assign(coupling_.block_offsets.begin(), coupling_.block_offsets.end());
  return rows;
}

void FlowSolver::set_work_lists() {
  const Index ni = mesh_.n_internal_faces();
  own_.clear();
  face_order_.clear();
  face_start_.clear();
  if (distribution_ == nullptr || distribution_->ranks() == 1) {
    faces_.resize(static_cast<std::size_t>(ni));
    std::iota(faces_.begin(), faces_.end(), Index{0});
    cells_.resize(static_cast<std::size_t>(mesh_.n_cells()));
    std::iota(cells_.begin(), cells_.end(), Index{0});
    return;
  }
  const parallel::RowDistribution& d = *distribution_;
  own_.assign(static_cast<std::size_t>(mesh_.n_cells()), 0);
  for (int c : d.owned_cells()) own_[static_cast<std::size_t>(c)] = 1;
  cells_.assign(d.owned_cells().begin(), d.owned_cells().end());
  faces_.clear();
  for (Index f = 0; f < ni; ++f)
    if (own_[static_cast<std::size_t>(mesh_.face_owner(f))] || own_[static_cast<std::size_t>(mesh_.face_neighbour(f))])
      faces_.push_back(f);
  // Every face (boundary faces too) belongs to the rank of its owner cell: the faces rank after rank.
  face_start_.assign(static_cast<std::size_t>(d.ranks()) + 1, 0);
  for (Index f = 0; f < mesh_.n_faces(); ++f) ++face_start_[static_cast<std::size_t>(d.owner(mesh_.face_owner(f))) + 1];
  std::partial_sum(face_start_.begin(), face_start_.end(), face_start_.begin());
  face_order_.resize(static_cast<std::size_t>(mesh_.n_faces()));
  std::vector<int> next(face_start_.begin(), face_start_.end() - 1);
  for (Index f = 0; f < mesh_.n_faces(); ++f)
    face_order_[static_cast<std::size_t>(next[static_cast<std::size_t>(d.owner(mesh_.face_owner(f)))]++)] = f;
}

void FlowSolver::exchange_cells(std::vector<double>& v) const {
  if (!own_.empty()) distribution_->gather_cells(v, 1);
}

void FlowSolver::exchange_cells(std::vector<Vec3>& v) const {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  if (!own_.empty()) distribution_->gather_cells({v.data()->data(), 3 * v.size()}, 3);
}

void FlowSolver::exchange_faces(std::vector<double>& v) const {
  if (own_.empty() || v.size() != face_order_.size()) return;
  // This rank's faces are face_order_[face_start_[rank] ..), and the all-gather puts every rank's
  // where face_start_ says.
  const auto r = static_cast<std::size_t>(distribution_->rank());
  std::vector<double> all(face_order_.size());
  for (int i = face_start_[r]; i < face_start_[r + 1]; ++i)
    all[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(face_order_[static_cast<std::size_t>(i)])];
  parallel::all_gather_in_place(all, face_start_);
  for (std::size_t i = 0; i < all.size(); ++i) v[static_cast<std::size_t>(face_order_[i])] = all[i];
}

void FlowSolver::exchange_faces(FlowState& s) {
  exchange_faces(s.flux);
  exchange_faces(s.face_correction);
  for (auto& old : s.face_correction_old) exchange_faces(old);
  exchange_faces(work_->relaxation_memory);
}

void FlowSolver::total(std::span<double> values) const {
  if (!own_.empty()) parallel::all_sum(values);
}

bool FlowSolver::agree(bool mine) const {
  if (own_.empty()) return mine;
  return parallel::all_sum(mine ? 0.0 : 1.0) == 0.0;
}

void FlowSolver::restart_linear_setup() {
  if (work_->momentum_solver) work_->momentum_solver->restart_setup();
  if (work_->pressure_solver) work_->pressure_solver->restart_setup();
}

void FlowSolver::restore(const Memory& m) {
  if (m.geometry.area.size() != geometry_.area.size() || m.grad_p.size() != work_->grad_p.size())
    throw ConfigError(fmt::format("flow solver: a saved memory of {} cells for a mesh of {}",
                                  m.grad_p.size(), work_->grad_p.size()));
  Work& w = *work_;
  geometry_ = m.geometry;
  for (int k = 0; k < 3; ++k) w.grad_u[k] = m.grad_u[k];
  w.grad_p = m.grad_p;
  w.grad_pc = m.grad_pc;
  w.relaxation_memory = m.relaxation_memory;
  w.iface_velocity_flux = m.iface_velocity_flux;
  w.pc = m.pc;
  w.x = m.x;
  restart_linear_setup();
}

void FlowSolver::require_coupling() const {
  if (has_overset_patch_ && coupling_.empty())
    throw ConfigError(fmt::format("mesh '{}': overset boundaries need an overset coupling "
                                  "(set_overset) before the flow is solved", mesh_.name()));
}

bool FlowSolver::skip_face(Index f) const {
  // Faces of hidden cells carry no flux: the cells are out of the computation.
  if (coupling_.empty()) return false;
  if (coupling_.hidden(mesh_.face_owner(f))) return true;
  const Index n = mesh_.face_neighbour(f);
  return n >= 0 && coupling_.hidden(n);
}

template <class T>
void FlowSolver::interpolate_fringe(std::vector<T>& v) const {
  if (coupling_.empty()) return;
  // Two sweeps: a fringe donor (chained interpolation) is updated in the first.
  for (int sweep = 0; sweep < 2; ++sweep)
    for (Index c = 0; c < mesh_.n_cells(); ++c) {
      if (!coupling_.fringe(c)) continue;
      T x = v[c] * 0.0;
      for (Index k = coupling_.offsets[c]; k < coupling_.offsets[c + 1]; ++k)
        x += coupling_.weights[k] * v[coupling_.donors[k]];
      v[c] = x;
    }
}

void FlowSolver::set_overset(OversetCoupling coupling, FlowState& s) {
  const mesh::Mesh& m = mesh_;
  const Index nc = m.n_cells();
  if (static_cast<Index>(coupling.status.size()) != nc)
    throw ConfigError(fmt::format("overset coupling: {} cell states for {} cells", coupling.status.size(), nc));
  // Cells that were hidden and are not any more get the mean of their known neighbours (flood
  // fill outwards from the known region, for every stored time level).
  std::vector<char> known(static_cast<std::size_t>(nc), 1);
  bool any = false;
  if (!coupling_.empty())
    for (Index c = 0; c < nc; ++c)
      if (coupling_.hidden(c) && !coupling.hidden(c)) {
        known[c] = 0;
        any = true;
      }
  coupling_ = std::move(coupling);
  const linear::RowStructure rows = row_structure();
  if (work_ && work_->momentum_solver) work_->momentum_solver->set_row_structure(rows);
  if (work_ && work_->pressure_solver) work_->pressure_solver->set_row_structure(rows);
  if (any) {
    for (int pass = 0; pass < 64; ++pass) {
      bool missing = false;
      std::vector<Index> filled;
      for (Index c = 0; c < nc; ++c) {
        if (known[c] || coupling_.hidden(c)) continue;
        Vec3 u = Vec3::Zero(), u0 = Vec3::Zero(), u1 = Vec3::Zero();
        double p = 0.0;
        int n = 0;
        for (Index nb : m.cell_neighbours(c))
          if (nb >= 0 && known[nb] && !coupling_.hidden(nb)) {
            u += s.velocity[nb];
            p += s.pressure[nb];
            if (s.levels > 0) u0 += s.velocity_old[0][nb];
            if (s.levels > 1) u1 += s.velocity_old[1][nb];
            ++n;
          }
        if (n == 0) {
          missing = true;
          continue;
        }
        s.velocity[c] = u / n;
        s.pressure[c] = p / n;
        if (s.levels > 0) s.velocity_old[0][c] = u0 / n;
        if (s.levels > 1) s.velocity_old[1][c] = u1 / n;
        filled.push_back(c);
      }
      for (Index c : filled) known[c] = 1;
      if (!missing) break;
    }
  }
  interpolate_fringe(s.velocity);
  interpolate_fringe(s.pressure);
  for (int l = 0; l < s.levels; ++l) interpolate_fringe(s.velocity_old[l]);
  Work& w = *work_;
  w.momentum = FvMatrix(m, &coupling_);
  w.pressure = FvMatrix(m, &coupling_);
  // Immersed faces: an overset hole always has a fringe layer around it, so a hidden cell next
  // to an active one belongs to an immersed solid.
  immersed_.clear();
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    const Index o = m.face_owner(f), n = m.face_neighbour(f);
    const bool ho = coupling_.hidden(o), hn = coupling_.hidden(n);
    if (ho == hn || (ho ? !coupling_.active(n) : !coupling_.active(o))) continue;
    ImmersedFace ib;
    ib.face = f;
    ib.cell = ho ? n : o;
    ib.hidden = ho ? o : n;
    ib.area_vector = ho ? Vec3(-m.face_area_vector(f)) : m.face_area_vector(f);
    const Vec3 r = m.face_centroid(f) - m.cell_centroid(ib.cell);
    // Along the normal; never below a tenth of the centroid distance (a sliver cut).
    ib.distance = std::max(r.dot(ib.area_vector) / ib.area_vector.norm(), 0.1 * r.norm());
    immersed_.push_back(ib);
  }
  immersed_velocity_.assign(immersed_.size(), Vec3::Zero());
  for (int k = 0; k < 3; ++k) w.ib_component[k].assign(immersed_.size(), 0.0);
  w.ib_pressure.assign(immersed_.size(), 0.0);
  w.ib_pc.assign(immersed_.size(), 0.0);
  for (std::size_t i = 0; i < immersed_.size(); ++i) {
    s.velocity[immersed_[i].hidden] = Vec3::Zero();
    s.flux[immersed_[i].face] = 0.0;
  }
  // Interpolation faces (Eq. 4.21): faces of a fringe cell towards a hidden cell or on an
  // overset boundary; their values come from the cell's donors, weighted at the face centroid.
  w.iface_face.clear();
  w.iface_cell.clear();
  w.iface_offsets.assign(1, 0);
  w.iface_weights.clear();
  if (!model_.coupling.loose_overset_coupling) return;
  std::vector<Vec3> donor_x;
  std::vector<double> weights;
  for (Index c = 0; c < nc; ++c) {
    if (!coupling_.fringe(c)) continue;
    const auto faces = m.cell_faces(c);
    const auto nbs = m.cell_neighbours(c);
    for (std::size_t j = 0; j < faces.size(); ++j) {
      const Index f = faces[j];
      bool interp = false;
      if (nbs[j] >= 0) interp = coupling_.hidden(nbs[j]);
      else interp = model_.boundaries[static_cast<std::size_t>(m.face_patch(f))].type == BcType::overset;
      if (!interp) continue;
      donor_x.clear();
      for (Index k = coupling_.offsets[c]; k < coupling_.offsets[c + 1]; ++k)
        donor_x.push_back(m.cell_centroid(coupling_.donors[k]));
      weights.assign(donor_x.size(), 0.0);
      overset::stencil_weights(overset::InterpolationScheme::linear, m.dimension(), m.face_centroid(f),
                               donor_x, weights);
      w.iface_face.push_back(f);
      w.iface_cell.push_back(c);
      w.iface_weights.insert(w.iface_weights.end(), weights.begin(), weights.end());
      w.iface_offsets.push_back(static_cast<Index>(w.iface_weights.size()));
    }
  }
  // A new interface starts without memory: flux and velocity flux equal.
  w.iface_flux.assign(w.iface_face.size(), 0.0);
  w.iface_velocity_flux.assign(w.iface_face.size(), 0.0);
  w.iface_coef.assign(w.iface_face.size(), 0.0);
}

void FlowSolver::set_immersed_velocity(std::vector<Vec3> velocity) {
  if (velocity.size() != immersed_.size())
    throw ConfigError(fmt::format("immersed boundary of '{}': {} velocities for {} immersed faces",
                                  mesh_.name(), velocity.size(), immersed_.size()));
  if (mesh_.dimension() == 2)
    for (Vec3& v : velocity) v.z() = 0.0;
  immersed_velocity_ = std::move(velocity);
}

void FlowSolver::update_immersed_values(FlowState& s, std::vector<double>& pressure) const {
  const auto& grad_p = work_->grad_p;
  pressure.resize(immersed_.size());
  for (std::size_t i = 0; i < immersed_.size(); ++i) {
    const ImmersedFace& ib = immersed_[i];
    const Index c = ib.cell;
    pressure[i] = s.pressure[c] + grad_p[c].dot(mesh_.face_centroid(ib.face) - mesh_.cell_centroid(c));
    // The hidden cell shows the wall's values (output, and the limiter's bounds).
    s.pressure[ib.hidden] = pressure[i];
    s.velocity[ib.hidden] = immersed_velocity_[i];
  }
}

PatchForces FlowSolver::immersed_forces(const FlowState& s, std::span<const std::size_t> faces,
                                        const Vec3& point) const {
  // As patch_forces(): p_f S_f plus the wall shear mu (u_P - u_w)_t / d_n A_f.
  PatchForces out;
  const auto grad_p = pressure_gradient(s);
  for (std::size_t i : faces) {
    const ImmersedFace& ib = immersed_.at(i);
    const Vec3& xf = mesh_.face_centroid(ib.face);
    const double area = ib.area_vector.norm();
    const Vec3 n = ib.area_vector / area;
    const double p = s.pressure[ib.cell] + grad_p[ib.cell].dot(xf - mesh_.cell_centroid(ib.cell));
    const Vec3 fp = p * ib.area_vector;
    Vec3 du = s.velocity[ib.cell] - immersed_velocity_[i];
    du -= du.dot(n) * n;
    const Vec3 fv = model_.fluid.viscosity * area / ib.distance * du;
    out.pressure += fp;
    out.viscous += fv;
    out.moment += (xf - point).cross(fp + fv);
  }
  return out;
}

std::string FlowSolver::linear_solver_names() const {
  return fmt::format("momentum {}, pressure {}", work_->momentum_solver->name(),
                     work_->pressure_solver->name());
}

FlowState FlowSolver::initial_state(const Vec3& velocity, double pressure, double time) const {
  return initial_state([&](const Vec3&) { return velocity; }, [&](const Vec3&) { return pressure; },
                       time);
}

FlowState FlowSolver::initial_state(const std::function<Vec3(const Vec3&)>& velocity,
                                    const std::function<double(const Vec3&)>& pressure,
                                    double time) const {
  const mesh::Mesh& m = mesh_;
  FlowState s;
  s.time = time;
  const Index nc = m.n_cells();
  const Index ni = m.n_internal_faces();
  s.velocity.resize(static_cast<std::size_t>(nc));
  s.pressure.resize(static_cast<std::size_t>(nc));
  for (Index c = 0; c < nc; ++c) {
    Vec3 u = velocity(m.cell_centroid(c));
    if (m.dimension() == 2) u.z() = 0.0;
    s.velocity[c] = u;
    s.pressure[c] = pressure(m.cell_centroid(c));
  }
  s.boundary_velocity.assign(static_cast<std::size_t>(m.n_faces() - ni), Vec3::Zero());
  s.boundary_pressure.assign(static_cast<std::size_t>(m.n_faces() - ni), 0.0);
  update_boundary_values(s, time, false);
  s.flux.resize(static_cast<std::size_t>(m.n_faces()));
  for (Index f = 0; f < ni; ++f) {
    const double lam = geometry_.lambda[f];
    s.flux[f] = ((1.0 - lam) * s.velocity[m.face_owner(f)] + lam * s.velocity[m.face_neighbour(f)])
                    .dot(m.face_area_vector(f));
  }
  for (Index f = ni; f < m.n_faces(); ++f)
    s.flux[f] = s.boundary_velocity[f - ni].dot(m.face_area_vector(f));
  s.volume = m.cell_volumes();
  s.face_correction.assign(static_cast<std::size_t>(m.n_faces()), 0.0);
  return s;
}

void FlowSolver::gradient(std::span<const double> phi, std::span<const double> boundary,
                          std::vector<Vec3>& grad, std::vector<Vec3>& previous,
                          std::span<const double> immersed, bool split) const {
  const mesh::Mesh& m = mesh_;
  const FvGeometry& g = geometry_;
  // split: this rank's cells only (its faces), then exchanged.
  const std::span<const Index> faces = split ? std::span<const Index>(faces_) : std::span<const Index>{};
  const std::span<const Index> cells = split ? own_cells() : std::span<const Index>{};
  if (model_.discretisation.gradient == GradientScheme::least_squares) {
    least_squares_gradient(m, g, phi, boundary, grad, faces, cells);
    correct_immersed_gradient(phi, immersed, {}, false, grad);
    if (split) exchange_cells(grad);
    return;
  }
  // The high-order face values of the Gauss gradient use the previous iteration's gradient
  // (Eq. 4.17 "grad^old"); `previous` holds it on entry.
  const bool high_order = model_.coupling.high_order_face_interpolation;
  previous.swap(grad);
  gauss_gradient(m, g, phi, boundary, previous, high_order, grad, faces, cells);
  correct_immersed_gradient(phi, immersed, previous, high_order, grad);
  if (split) exchange_cells(grad);
}

void FlowSolver::correct_immersed_gradient(std::span<const double> phi, std::span<const double> face_values,
                                           std::span<const Vec3> previous, bool high_order,
                                           std::vector<Vec3>& grad) const {
  const mesh::Mesh& m = mesh_;
  const FvGeometry& g = geometry_;
  const bool lsq = model_.discretisation.gradient == GradientScheme::least_squares;
  for (std::size_t i = 0; i < face_values.size(); ++i) {
    const ImmersedFace& ib = immersed_[i];
    if (lsq) {
      // The hidden neighbour's value is replaced by the ghost value whose linear profile from
      // the cell meets the face value at the face (the gradient is linear in the data).
      const Vec3 d = m.cell_centroid(ib.hidden) - m.cell_centroid(ib.cell);
      const double dn = d.dot(ib.area_vector) / ib.area_vector.norm();
      const double ghost = phi[ib.cell] + (face_values[i] - phi[ib.cell]) * dn / ib.distance;
      grad[ib.cell] += g.lsq_inverse[ib.cell] * (d * ((ghost - phi[ib.hidden]) / d.squaredNorm()));
    } else {
      // Gauss: the face value in place of the interpolation with the hidden cell.
      const Index o = m.face_owner(ib.face), n = m.face_neighbour(ib.face);
      const double interpolated = high_order
                                      ? face_value(g, ib.face, phi[o], phi[n], previous[o], previous[n], true)
                                      : 0.5 * (phi[o] + phi[n]);
      grad[ib.cell] += (face_values[i] - interpolated) / m.cell_volume(ib.cell) * ib.area_vector;
    }
  }
}

void FlowSolver::update_boundary_values(FlowState& s, double t, bool pressure_only) const {
  const mesh::Mesh& m = mesh_;
  const Index ni = m.n_internal_faces();
  const auto& grad_p = work_->grad_p;
  const auto& gv = work_->face_velocity;
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const mesh::Patch& patch = m.patches()[pi];
    const BoundaryCondition& bc = model_.boundaries[pi];
    for (Index f = patch.start; f < patch.start + patch.size; ++f) {
      const Index b = f - ni;
      const Index p = m.face_owner(f);
      const Vec3& xf = m.face_centroid(f);
      if (bc.type == BcType::pressure_outlet) {
        s.boundary_pressure[b] = bc.pressure;
      } else {
        // Linear extrapolation from the cell with the last gradient, p_P + grad p_P . (x_f - x_P)
        // (docs/theory/fvm.md; the normal part too, not only the tangential offset).
        s.boundary_pressure[b] =
            s.pressure[p] + grad_p[p].dot(xf - m.cell_centroid(p));
      }
      if (pressure_only) continue;
      Vec3 ub = Vec3::Zero();
      const Vec3 ug = gv.empty() ? Vec3::Zero() : gv[b];
      switch (bc.type) {
        case BcType::velocity_inlet:
          if (bc.velocity) ub = bc.velocity(xf, t);
          break;
        case BcType::wall:
          ub = ug;
          if (bc.velocity) ub += bc.velocity(xf, t);
          break;
        case BcType::overset:
          ub = s.velocity[p];  // the fringe cell's own value: its row is an interpolation
          break;
        case BcType::symmetry:
        case BcType::slip: {
          const Vec3& n = geometry_.normal[f];
          ub = s.velocity[p] - (s.velocity[p] - ug).dot(n) * n;
          break;
        }
        case BcType::pressure_outlet:
          ub = s.velocity[p];
          break;
      }
      if (m.dimension() == 2) ub.z() = 0.0;
      s.boundary_velocity[b] = ub;
    }
  }
}

void FlowSolver::neighbour_correction(FlowState& s) {
  // PISO's second and later correctors: u_P += -sum_nb a_nb u'_nb / a_P, u' the last correction.
  const mesh::Mesh& m = mesh_;
  Work& w = *work_;
  const linear::CsrMatrix& a = w.momentum.matrix();
  for (int k = 0; k < m.dimension(); ++k) {
    for (Index c = 0; c < m.n_cells(); ++c) w.x[c] = s.velocity[c][k] - w.u_before[c][k];
    w.residual = a * w.x;
    for (Index c = 0; c < m.n_cells(); ++c) {
      if (!coupling_.empty() && !coupling_.active(c)) continue;
      const double a_p = w.momentum.diagonal(c);
      s.velocity[c][k] -= (w.residual[c] - a_p * w.x[c]) / a_p;
    }
  }
  exchange_cells(s.velocity);  // exact in this rank's cells (its rows) only
  interpolate_fringe(s.velocity);
}

void FlowSolver::pressure_correction_gradient(const linear::Vector& pc_values) {
  const mesh::Mesh& m = mesh_;
  const FvGeometry& g = geometry_;
  Work& w = *work_;
  const Index ni = m.n_internal_faces();
  const Index nc = m.n_cells();
  // p' on the boundary: 0 at pressure outlets, zero normal gradient elsewhere.
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const mesh::Patch& patch = m.patches()[pi];
    const bool outlet = model_.boundaries[pi].type == BcType::pressure_outlet;
    for (Index f = patch.start; f < patch.start + patch.size; ++f)
      w.pc_boundary[f - ni] = outlet ? 0.0 : pc_values[m.face_owner(f)];
  }
  std::span<const double> pc(pc_values.data(), static_cast<std::size_t>(nc));
  if (model_.discretisation.gradient == GradientScheme::least_squares)
    least_squares_gradient(m, g, pc, w.pc_boundary, w.grad_pc, faces_, own_cells());
  else
    gauss_gradient(m, g, pc, w.pc_boundary, w.scratch, false, w.grad_pc, faces_, own_cells());
  // Zero normal gradient at the immersed faces (as at walls): p'_w = p'_P.
  for (std::size_t i = 0; i < immersed_.size(); ++i) w.ib_pc[i] = pc[immersed_[i].cell];
  correct_immersed_gradient(pc, w.ib_pc, {}, false, w.grad_pc);
  exchange_cells(w.grad_pc);
}

void FlowSolver::add_non_orthogonal_flux(Index pin, bool loose) {
  // The part k = S - A d / (d . n) of each face that the p' matrix leaves out, explicit with the
  // last correction's gradient: the corrected flux is F* - k (p'_N - p'_P) - e, so e enters
  // continuity as a source (not in the pinned cell or the overset rows).
  const mesh::Mesh& m = mesh_;
  const FvGeometry& g = geometry_;
  Work& w = *work_;
  const Index ni = m.n_internal_faces();
  for (const Index f : faces_) {
    if (skip_face(f)) continue;
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    const double lam = g.lambda[f];
    const Vec3 d = m.cell_centroid(n) - m.cell_centroid(p);
    const Vec3 kf = m.face_area_vector(f) - (g.area[f] / g.d_dot_n[f]) * d;
    const double coef = (1.0 - lam) * w.volume_over_a[p] + lam * w.volume_over_a[n];
    w.nonorth_flux[f] = coef * kf.dot((1.0 - lam) * w.grad_pc[p] + lam * w.grad_pc[n]);
  }
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    if (model_.boundaries[pi].type != BcType::pressure_outlet) continue;
    const mesh::Patch& patch = m.patches()[pi];
    for (Index f = patch.start; f < patch.start + patch.size; ++f) {
      const Index p = m.face_owner(f);
      const Vec3 d = m.face_centroid(f) - m.cell_centroid(p);
      const Vec3 kf = m.face_area_vector(f) - (g.area[f] / g.d_dot_n[f]) * d;
      w.nonorth_flux[f] = w.volume_over_a[p] * kf.dot(w.grad_pc[p]);
    }
  }
  auto takes = [&](Index c) {
    return c != pin && (coupling_.empty() || coupling_.active(c) || (loose && coupling_.fringe(c)));
  };
  for (Index f = 0; f < m.n_faces(); ++f) {
    const double e = w.nonorth_flux[f];
    if (e == 0.0) continue;
    const Index p = m.face_owner(f);
    if (takes(p)) w.pc_rhs[p] += e;
    if (f < ni && takes(m.face_neighbour(f))) w.pc_rhs[m.face_neighbour(f)] -= e;
  }
}

void FlowSolver::pressure_correction(FlowState& s, bool transient, bool first, IterationReport& report) {
  const mesh::Mesh& m = mesh_;
  const FvGeometry& g = geometry_;
  Work& w = *work_;
  const auto& pvc = model_.coupling;
  const bool high_order = pvc.high_order_face_interpolation;
  const Index nc = m.n_cells();
  const Index ni = m.n_internal_faces();
  const Index nf = m.n_faces();
  const int dim = m.dimension();
  const double t = s.time;
  const double alpha = pvc.velocity_relaxation;
  // Rhie-Chow face fluxes (4.13) of the predicted velocity, with the fix (4.19).
  const bool fix = transient && pvc.small_time_step_fix;
  // Eq. (4.19) history of face f: sum over the stored levels of -c_l (F - ubar . S)^{n-l}.
  const auto history = [&, h0 = -w.tc.c1, h1 = -w.tc.c2](Index f) {
    double h = h0 * s.face_correction_old[0][f];
    if (h1 != 0.0) h += h1 * s.face_correction_old[1][f];
    return h;
  };
  for (const Index f : faces_) {
    if (skip_face(f)) {
      s.flux[f] = 0.0;
      continue;
    }
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    const double lam = g.lambda[f];
    Vec3 uf;
    for (int k = 0; k < 3; ++k)
      uf[k] = k < dim ? face_value(g, f, s.velocity[p][k], s.velocity[n][k], w.grad_u[k][p],
                                   w.grad_u[k][n], high_order)
                      : 0.0;
    const double coef = (1.0 - lam) * w.volume_over_a[p] + lam * w.volume_over_a[n];
    const Vec3 d = m.cell_centroid(n) - m.cell_centroid(p);
    const Vec3 gp = (1.0 - lam) * w.grad_p[p] + lam * w.grad_p[n];
    double flux = uf.dot(m.face_area_vector(f)) -
                  coef * g.area[f] * ((s.pressure[n] - s.pressure[p]) - gp.dot(d)) / g.d_dot_n[f] +
                  w.relaxation_memory[f];
    if (fix) {
      const double beta = (1.0 - lam) * w.transient_weight[p] + lam * w.transient_weight[n];
      flux += beta * history(f);
    }
    s.flux[f] = flux;
  }
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const mesh::Patch& patch = m.patches()[pi];
    const BoundaryCondition& bc = model_.boundaries[pi];
    for (Index f = patch.start; f < patch.start + patch.size; ++f) {
      const Index b = f - ni;
      const Index p = m.face_owner(f);
      const Vec3& sf = m.face_area_vector(f);
      switch (bc.type) {
        case BcType::pressure_outlet: {
          const Vec3 d = m.face_centroid(f) - m.cell_centroid(p);
          double flux = s.velocity[p].dot(sf) -
                        w.volume_over_a[p] * g.area[f] *
                            ((s.boundary_pressure[b] - s.pressure[p]) - w.grad_p[p].dot(d)) /
                            g.d_dot_n[f] +
                        w.relaxation_memory[f];
          if (fix) {
            flux += w.transient_weight[p] * history(f);
          }
          s.flux[f] = flux;
          break;
        }
        case BcType::velocity_inlet:
          s.flux[f] = s.boundary_velocity[b].dot(sf);
          break;
        case BcType::wall:
          // The wall moves with the grid (its swept volume) plus its own sliding velocity.
          s.flux[f] = w.grid_flux[f] + (bc.velocity ? bc.velocity(m.face_centroid(f), t).dot(sf) : 0.0);
          break;
        case BcType::symmetry:
        case BcType::slip:
        case BcType::overset:
          s.flux[f] = w.grid_flux[f];
          break;
      }
    }
  }

  // Immersed faces carry the solid's volume flux (owner orientation), left out of the correction.
  for (std::size_t i = 0; i < immersed_.size(); ++i)
    s.flux[immersed_[i].face] = immersed_velocity_[i].dot(m.face_area_vector(immersed_[i].face));

  // Step 3, Eq. (4.10): pressure correction from the continuity imbalance of the face fluxes.
  std::fill(w.divergence.begin(), w.divergence.end(), 0.0);
  for (const Index f : faces_) {
    w.divergence[m.face_owner(f)] += s.flux[f];
    w.divergence[m.face_neighbour(f)] -= s.flux[f];
  }
  const bool loose = !coupling_.empty() && pvc.loose_overset_coupling;
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    // Loose coupling: an overset boundary face's flux is its interpolation-face flux below.
    if (loose && model_.boundaries[pi].type == BcType::overset) continue;
    const mesh::Patch& patch = m.patches()[pi];
    for (Index f = patch.start; f < patch.start + patch.size; ++f) w.divergence[m.face_owner(f)] += s.flux[f];
  }
  if (loose) {
    // Eq. (4.21): the flux through an interpolation face, Rhie-Chow with the velocity and the
    // pressure interpolated from the other block to the face centroid.
    for (std::size_t i = 0; i < w.iface_face.size(); ++i) {
      const Index f = w.iface_face[i];
      const Index c = w.iface_cell[i];
      Vec3 u = Vec3::Zero();
      double pf = 0.0;
      for (Index k = coupling_.offsets[c], j = w.iface_offsets[i]; k < coupling_.offsets[c + 1]; ++k, ++j) {
        u += w.iface_weights[j] * s.velocity[coupling_.donors[k]];
        pf += w.iface_weights[j] * s.pressure[coupling_.donors[k]];
      }
      // Out of c: the face's area vector points out of its owner.
      const Vec3 sf = m.face_owner(f) == c ? m.face_area_vector(f) : Vec3(-m.face_area_vector(f));
      const Vec3 d = m.face_centroid(f) - m.cell_centroid(c);
      const double dn = d.dot(sf) / sf.norm();
      w.iface_coef[i] = w.volume_over_a[c] * sf.norm() / dn;
      // The memories of the Rhie-Chow faces, for the same reasons: under-relaxation (Majumdar)
      // and Eq. (4.19). face_correction holds F_I - u_I . S out of c (finish_step).
      const double sign = m.face_owner(f) == c ? 1.0 : -1.0;
      double flux = u.dot(sf) - w.iface_coef[i] * ((pf - s.pressure[c]) - w.grad_p[c].dot(d)) +
                    (1.0 - alpha) * (w.iface_flux[i] - w.iface_velocity_flux[i]);
      if (fix) {
        flux += w.transient_weight[c] * sign * history(f);
      }
      w.iface_velocity_flux[i] = u.dot(sf);
      w.iface_flux[i] = flux;
      w.divergence[c] += w.iface_flux[i];
    }
  }
  // The cell pinned in a closed domain takes the global imbalance that overset interpolation
  // (not conservative) leaves; it is not a residual of the iteration, so it is left out.
  Index pin = -1;
  if (!has_fixed_pressure_) {
    pin = 0;
    while (!coupling_.empty() && !coupling_.active(pin)) ++pin;
  }
  double imbalance = 0.0, flux_sum = 0.0;
  for (Index c = 0; c < nc; ++c)
    if (owns(c) && c != pin && (coupling_.empty() || coupling_.active(c) || (loose && coupling_.fringe(c))))
      imbalance += std::abs(w.divergence[c]);
  for (Index f = 0; f < nf; ++f)  // each face once over the ranks: by the rank of its owner
    if (owns(m.face_owner(f))) flux_sum += std::abs(s.flux[f]);
  {
    double sums[2] = {imbalance, flux_sum};
    total(sums);
    imbalance = sums[0];
    flux_sum = sums[1];
  }
  // Relative to the flux through all faces (the flow's own scale).
  // The residual of the iteration is the first corrector's (the predicted velocity's).
  if (first) report.continuity_residual = flux_sum > 0.0 ? imbalance / flux_sum : 0.0;

  FvMatrix& ap = w.pressure;
  ap.zero();
  for (const Index f : faces_) {
    if (skip_face(f)) continue;
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    const double lam = g.lambda[f];
    const double k = ((1.0 - lam) * w.volume_over_a[p] + lam * w.volume_over_a[n]) * g.area[f] /
                     g.d_dot_n[f];
    ap.diagonal(p) += k;
    ap.diagonal(n) += k;
    ap.owner_neighbour(f) -= k;
    ap.neighbour_owner(f) -= k;
  }
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    if (model_.boundaries[pi].type != BcType::pressure_outlet) continue;
    const mesh::Patch& patch = m.patches()[pi];
    for (Index f = patch.start; f < patch.start + patch.size; ++f) {
      const Index p = m.face_owner(f);
      ap.diagonal(p) += w.volume_over_a[p] * g.area[f] / g.d_dot_n[f];
    }
  }
  for (const Index c : cells_) w.pc_rhs[c] = -w.divergence[c];
  if (!coupling_.empty())
    for (const Index c : cells_) {
      if (coupling_.active(c)) continue;
      if (coupling_.fringe(c) && loose) continue;
      if (coupling_.fringe(c)) {
        // Eq. (4.11), strong coupling: the corrected pressure satisfies the interpolation.
        ap.set_interpolation_row(c, coupling_);
        double r = s.pressure[c];
        for (Index k = coupling_.offsets[c]; k < coupling_.offsets[c + 1]; ++k)
          r -= coupling_.weights[k] * s.pressure[coupling_.donors[k]];
        w.pc_rhs[c] = -r;
      } else {
        ap.set_identity_row(c);
        w.pc_rhs[c] = 0.0;
      }
    }
  if (loose) {
    // Eq. (4.21): an interpolation face couples its fringe cell to the other block's donors.
    for (std::size_t i = 0; i < w.iface_face.size(); ++i) {
      const Index c = w.iface_cell[i];
      ap.diagonal(c) += w.iface_coef[i];
      for (Index k = coupling_.offsets[c], j = w.iface_offsets[i]; k < coupling_.offsets[c + 1]; ++k, ++j)
        ap.donor(k) -= w.iface_coef[i] * w.iface_weights[j];
    }
  }
  if (pin >= 0) {
    // Closed domain: the pressure level is free and the system singular but consistent, so
    // pinning one active cell's correction to zero leaves every other equation satisfied.
    ap.set_identity_row(pin);
    w.pc_rhs[pin] = 0.0;
  }
  w.pc.setZero();
  const int nonorth = pvc.non_orthogonal_correctors >= 0 ? pvc.non_orthogonal_correctors
                     : auto_non_orthogonal_correctors_;
  // Without correctors nonorth_flux stays zero from construction (the count is fixed per solver).
  if (nonorth > 0) {
    std::fill(w.nonorth_flux.begin(), w.nonorth_flux.end(), 0.0);
    w.pc_rhs_base = w.pc_rhs;
  }
  for (int corrector = 0; corrector <= nonorth; ++corrector) {
    if (corrector > 0) {
      // Non-orthogonal correctors: the part k = S - A d / (d . n) of each face that the matrix
      // leaves out, explicit with the last correction's gradient (OpenFOAM's
      // nNonOrthogonalCorrectors). Without it, a p' that the faces of a tetrahedral mesh see at
      // up to 60-70 degrees undercorrects some fluxes and overcorrects others, and SIMPLE
      // diverges unless the pressure is relaxed hard.
      pressure_correction_gradient(w.pc);
      w.pc_rhs = w.pc_rhs_base;
      add_non_orthogonal_flux(pin, loose);
    }
    const auto t0 = SteadyClock::now();
    const linear::SolveStats pst = w.pressure_solver->solve(ap.matrix(), w.pc_rhs, w.pc);
    linear_seconds_ += seconds_since(t0);
    report.pressure_iterations += pst.iterations;
    if (!pst.converged) ++report.linear_not_converged;
    if (!std::isfinite(pst.final_residual)) report.finite = false;
  }

  // Step 5, Eq. (4.12): corrections of face fluxes, pressure and cell velocities.
  for (const Index f : faces_) {
    if (skip_face(f)) continue;
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    const double lam = g.lambda[f];
    const double k = ((1.0 - lam) * w.volume_over_a[p] + lam * w.volume_over_a[n]) * g.area[f] /
                     g.d_dot_n[f];
    s.flux[f] -= k * (w.pc[n] - w.pc[p]) + w.nonorth_flux[f];
  }
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const mesh::Patch& patch = m.patches()[pi];
    const bool outlet = model_.boundaries[pi].type == BcType::pressure_outlet;
    for (Index f = patch.start; f < patch.start + patch.size; ++f) {
      const Index p = m.face_owner(f);
      if (outlet) s.flux[f] += w.volume_over_a[p] * g.area[f] / g.d_dot_n[f] * w.pc[p] - w.nonorth_flux[f];
    }
  }
  const double alpha_p = pvc.pressure_relaxation;
  for (Index c = 0; c < nc; ++c) s.pressure[c] += alpha_p * w.pc[c];
  pressure_correction_gradient(w.pc);
  for (Index c = 0; c < nc; ++c) {
    if (!coupling_.empty() && !coupling_.active(c)) continue;
    Vec3 du = w.volume_over_a[c] * w.grad_pc[c];
    if (dim == 2) du.z() = 0.0;
    s.velocity[c] -= du;
  }
  interpolate_fringe(s.velocity);
  if (loose) {
    for (std::size_t i = 0; i < w.iface_face.size(); ++i) {
      const Index c = w.iface_cell[i];
      double pcf = 0.0;
      for (Index k = coupling_.offsets[c], j = w.iface_offsets[i]; k < coupling_.offsets[c + 1]; ++k, ++j)
        pcf += w.iface_weights[j] * w.pc[coupling_.donors[k]];
      w.iface_flux[i] -= w.iface_coef[i] * (pcf - w.pc[c]);
    }
  } else {
    interpolate_fringe(s.pressure);
  }

}

double FlowSolver::limit_non_orthogonal(double bracket, double difference) const {
  const double psi = model_.discretisation.non_orthogonal_limit;
  if (psi >= 1.0) return bracket;
  const double bound = psi / (1.0 - psi) * std::abs(difference);
  return std::clamp(bracket, -bound, bound);
}

IterationReport FlowSolver::outer_iteration(FlowState& s, double dt, bool transient) {
  const mesh::Mesh& m = mesh_;
  const FvGeometry& g = geometry_;
  Work& w = *work_;
  const double rho = model_.fluid.density;
  const double mu = model_.fluid.viscosity;
  const auto& disc = model_.discretisation;
  const auto& pvc = model_.coupling;
  const bool high_order = pvc.high_order_face_interpolation;
  const Index nc = m.n_cells();
  const Index ni = m.n_internal_faces();
  const Index nf = m.n_faces();
  const int dim = m.dimension();
  const double t = s.time;
  IterationReport report;

  // Boundary values and gradients of the current iterate.
  update_boundary_values(s, t, false);
  update_immersed_values(s, w.ib_pressure);
  for (int k = 0; k < dim; ++k) {
    for (Index c = 0; c < nc; ++c) w.component[k][c] = s.velocity[c][k];
    for (Index f = ni; f < nf; ++f) w.boundary_component[k][f - ni] = s.boundary_velocity[f - ni][k];
    for (std::size_t i = 0; i < immersed_.size(); ++i) w.ib_component[k][i] = immersed_velocity_[i][k];
    gradient(w.component[k], w.boundary_component[k], w.grad_u[k], w.scratch, w.ib_component[k], true);
    interpolate_fringe(w.grad_u[k]);
  }
  gradient(s.pressure, s.boundary_pressure, w.grad_p, w.scratch, w.ib_pressure, true);
  interpolate_fringe(w.grad_p);
  update_boundary_values(s, t, true);  // the pressure extrapolation with the new gradient

  // Step 1, Eq. (4.8): momentum coefficients, shared by the velocity components.
  FvMatrix& am = w.momentum;
  am.zero();
  for (int k = 0; k < 3; ++k) w.rhs[k].setZero();
  if (transient) {
    const TimeCoefficients tc = w.tc;
    for (const Index c : cells_) {
      am.diagonal(c) += rho * tc.c0 * m.cell_volume(c) / dt;
      for (int k = 0; k < dim; ++k) {
        double old = tc.c1 * s.volume_old[0][c] * s.velocity_old[0][c][k];
        if (tc.c2 != 0.0) old += tc.c2 * s.volume_old[1][c] * s.velocity_old[1][c][k];
        w.rhs[k][c] -= rho * old / dt;
      }
    }
  }
  // Limited gradients for the linear-upwind scheme (a copy: the unlimited ones serve diffusion).
  std::vector<Vec3>* limited = w.limited;  // kept in Work: no allocation per outer iteration
  if (disc.convection == ConvectionScheme::linear_upwind)
    for (int k = 0; k < dim; ++k) {
      limited[k] = w.grad_u[k];
      limit_gradient(m, w.component[k], w.boundary_component[k], limited[k], faces_, own_cells());
      exchange_cells(limited[k]);
    }
  for (const Index f : faces_) {
    if (skip_face(f)) continue;
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    const double mdot = rho * (s.flux[f] - w.grid_flux[f]);  // Eq. (4.4)
    const double a = g.area[f];
    const double d = mu * a / g.d_dot_n[f];  // Eq. (4.6), implicit part
    am.diagonal(p) += d + std::max(mdot, 0.0);
    am.diagonal(n) += d + std::max(-mdot, 0.0);
    am.owner_neighbour(f) -= d + std::max(-mdot, 0.0);
    am.neighbour_owner(f) -= d + std::max(mdot, 0.0);
    const Vec3& xe = m.face_centroid(f);
    for (int k = 0; k < dim; ++k) {
      const auto& phi = w.component[k];
      if (disc.convection != ConvectionScheme::upwind) {
        // Deferred correction: implicit upwind, explicit (high-order - upwind) face value.
        const Index up = mdot >= 0.0 ? p : n;
        double phi_ho;
        if (disc.convection == ConvectionScheme::linear_upwind)
          phi_ho = phi[up] + limited[k][up].dot(xe - m.cell_centroid(up));
        else
          phi_ho = face_value(g, f, phi[p], phi[n], w.grad_u[k][p], w.grad_u[k][n], true);
        const double corr = mdot * (phi_ho - phi[up]);
        w.rhs[k][p] -= corr;
        w.rhs[k][n] += corr;
      }
      if (disc.non_orthogonal_correction) {
        // Eq. (4.6), explicit bracket with the previous iteration's gradients.
        const double bracket = limit_non_orthogonal(
            w.grad_u[k][n].dot(g.t_neighbour[f]) - w.grad_u[k][p].dot(g.t_owner[f]), phi[n] - phi[p]);
        const double corr = mu * a * bracket / g.d_dot_n[f];
        w.rhs[k][p] += corr;
        w.rhs[k][n] -= corr;
      }
    }
  }
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const mesh::Patch& patch = m.patches()[pi];
    const BcType type = model_.boundaries[pi].type;
    for (Index f = patch.start; f < patch.start + patch.size; ++f) {
      const Index b = f - ni;
      const Index p = m.face_owner(f);
      const double mdot = rho * (s.flux[f] - w.grid_flux[f]);
      const Vec3& ub = s.boundary_velocity[b];
      if (type == BcType::pressure_outlet) {
        // Zero-gradient velocity: outflow implicit, backflow explicit with the cell's velocity.
        if (mdot >= 0.0) am.diagonal(p) += mdot;
        else
          for (int k = 0; k < dim; ++k) w.rhs[k][p] -= mdot * s.velocity[p][k];
        continue;
      }
      // Velocity given on the face (inlet, wall; symmetry and slip through their normal-free
      // face value): diffusion to the face centroid plus the face's convective flux.
      const double d = mu * g.area[f] / g.d_dot_n[f];
      am.diagonal(p) += d;
      for (int k = 0; k < dim; ++k) {
        double r = d * ub[k] - mdot * ub[k];
        if (disc.non_orthogonal_correction && type != BcType::symmetry && type != BcType::slip)
          r -= mu * g.area[f] *
               limit_non_orthogonal(w.grad_u[k][p].dot(g.t_owner[f]), ub[k] - s.velocity[p][k]) /
               g.d_dot_n[f];
        w.rhs[k][p] += r;
      }
    }
  }
  // Immersed faces: no-slip walls at the solid's velocity, as the wall patches above (the
  // mass flux is the solid's, relative to the grid).
  for (std::size_t i = 0; i < immersed_.size(); ++i) {
    const ImmersedFace& ib = immersed_[i];
    const Index p = ib.cell;
    const double sign = m.face_owner(ib.face) == p ? 1.0 : -1.0;
    const Vec3& uw = immersed_velocity_[i];
    const double mdot = rho * (uw.dot(ib.area_vector) - sign * w.grid_flux[ib.face]);
    const double d = mu * ib.area_vector.norm() / ib.distance;
    am.diagonal(p) += d;
    for (int k = 0; k < dim; ++k) w.rhs[k][p] += (d - mdot) * uw[k];
  }
  for (const Index c : cells_) {
    const double v = m.cell_volume(c);
    for (int k = 0; k < dim; ++k) w.rhs[k][c] -= v * w.grad_p[c][k];
    if (model_.body_force) {
      const Vec3 fb = model_.body_force(m.cell_centroid(c), t);
      for (int k = 0; k < dim; ++k) w.rhs[k][c] += v * fb[k];
    }
  }
  // Under-relaxation (Patankar): a_P / alpha, plus (1 - alpha) / alpha a_P u_P on the right.
  const double alpha = pvc.velocity_relaxation;
  for (const Index c : cells_) {
    const double a0 = am.diagonal(c);
    am.diagonal(c) = a0 / alpha;
    for (int k = 0; k < dim; ++k) w.rhs[k][c] += (1.0 - alpha) / alpha * a0 * s.velocity[c][k];
  }

  // V / a_P from the finite-volume rows (fringe cells keep theirs for the Rhie-Chow faces they
  // share with active cells), then the overset rows: Eq. (4.9) for fringe cells, identities
  // (the value kept) for hidden ones.
  for (const Index c : cells_) {
    const double a_p = am.diagonal(c);
    w.volume_over_a[c] = m.cell_volume(c) / a_p;
    w.transient_weight[c] = transient ? rho * m.cell_volume(c) / (dt * a_p) : 0.0;
  }
  // A rank's rows are complete for its own cells only; the faces it shares read the others'.
  exchange_cells(w.volume_over_a);
  exchange_cells(w.transient_weight);
  if (!coupling_.empty())
    for (const Index c : cells_) {
      if (coupling_.active(c)) continue;
      if (coupling_.fringe(c)) {
        am.set_interpolation_row(c, coupling_);
        for (int k = 0; k < dim; ++k) w.rhs[k][c] = 0.0;
      } else {
        am.set_identity_row(c);
        for (int k = 0; k < dim; ++k) w.rhs[k][c] = s.velocity[c][k];
      }
    }

  // OpenFOAM's normalisation of the residual: ||b - A x||_1 / (||A x - A xbar||_1 + ||b - A xbar||_1),
  // xbar the mean of x, so that the measure does not depend on the field's level or the mesh size.
  // Over this rank's rows (all of them serially): the others are partial in a parallel run.
  const int* a_start = am.matrix().outerIndexPtr();
  const int* a_col = am.matrix().innerIndexPtr();
  const double* a_val = am.matrix().valuePtr();
  for (const Index c : cells_) {
    double sum = 0.0;
    for (int k = a_start[c]; k < a_start[c + 1]; ++k) sum += a_val[k];
    w.row_sum[c] = sum;
  }

  // Rhie-Chow memory of the under-relaxation (Majumdar 1988): (1 - alpha) (F - ubar . S) of the
  // current iterate, so that the converged face flux does not depend on alpha.
  for (const Index f : faces_) {
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    Vec3 uf = Vec3::Zero();
    for (int k = 0; k < dim; ++k)
      uf[k] = face_value(g, f, s.velocity[p][k], s.velocity[n][k], w.grad_u[k][p], w.grad_u[k][n], high_order);
    w.relaxation_memory[f] = (1.0 - alpha) * (s.flux[f] - uf.dot(m.face_area_vector(f)));
  }
  for (Index f = ni; f < nf; ++f)
    w.relaxation_memory[f] =
        (1.0 - alpha) * (s.flux[f] - s.velocity[m.face_owner(f)].dot(m.face_area_vector(f)));

  // Step 1 solve: predicted velocity.
  const linear::CsrMatrix& a_mat = am.matrix();
  for (int k = 0; k < dim; ++k) {
    for (Index c = 0; c < nc; ++c) w.x[c] = s.velocity[c][k];
    const double mean = w.x.mean();
    // ||A x - A xbar||_1, ||b - A xbar||_1, ||b - A x||_1, ||b - A x||_2^2 and ||b||_2^2 over this
    // rank's rows, then summed over the ranks.
    double sums[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    for (const Index c : cells_) {
      double ax = 0.0;
      for (int j = a_start[c]; j < a_start[c + 1]; ++j) ax += a_val[j] * w.x[a_col[j]];
      const double b = w.rhs[k][c], r = b - ax, mean_row = mean * w.row_sum[c];
      sums[0] += std::abs(ax - mean_row);
      sums[1] += std::abs(b - mean_row);
      sums[2] += std::abs(r);
      sums[3] += r * r;
      sums[4] += b * b;
    }
    total(sums);
    const double norm = sums[0] + sums[1];
    report.momentum_residual[k] = norm > 0.0 ? sums[2] / norm : 0.0;
    // A system already solved to round-off is left alone: a relative tolerance cannot be met there.
    if (std::sqrt(sums[3]) <= 1e-13 * std::sqrt(sums[4])) continue;
    const auto t0 = SteadyClock::now();
    const linear::SolveStats st = w.momentum_solver->solve(a_mat, w.rhs[k], w.x);
    linear_seconds_ += seconds_since(t0);
    report.momentum_iterations += st.iterations;
    if (!st.converged) ++report.linear_not_converged;
    if (!std::isfinite(st.final_residual) || !std::isfinite(report.momentum_residual[k]))
      report.finite = false;
    for (Index c = 0; c < nc; ++c) s.velocity[c][k] = w.x[c];
  }
  // Steps 2-5, once (SIMPLE) or, with PISO correctors (Issa 1986), again after adding the
  // neighbours' share of the last velocity correction that SIMPLE leaves out.
  const int correctors = transient ? pvc.pressure_correctors : 1;
  for (int corr = 0; corr < correctors; ++corr) {
    if (corr > 0) {
      // u_before: the velocity at the start of the last corrector, so that its whole change
      // (neighbour share and pressure part) enters this one's neighbour share.
      w.u_last = s.velocity;
      neighbour_correction(s);
      w.u_before.swap(w.u_last);
      // The velocity now holds the whole corrected pressure's gradient (pressure relaxation 1).
      for (Index c = 0; c < nc; ++c) w.grad_p[c] += w.grad_pc[c];
      update_boundary_values(s, t, true);
    } else if (correctors > 1) {
      w.u_before = s.velocity;
    }
    pressure_correction(s, transient, corr == 0, report);
  }

  // Divergence of the cell velocity (Sec. 4.3.2's continuity residual), face-interpolated.
  update_boundary_values(s, t, false);
  double div2 = 0.0, vol = 0.0;
  std::fill(w.divergence.begin(), w.divergence.end(), 0.0);
  for (const Index f : faces_) {
    const double lam = g.lambda[f];
    const double q = ((1.0 - lam) * s.velocity[m.face_owner(f)] + lam * s.velocity[m.face_neighbour(f)])
                         .dot(m.face_area_vector(f));
    w.divergence[m.face_owner(f)] += q;
    w.divergence[m.face_neighbour(f)] -= q;
  }
  for (std::size_t i = 0; i < immersed_.size(); ++i) {
    // The wall's velocity at the face, not the interpolation with the hidden cell.
    const Index f = immersed_[i].face;
    const double lam = g.lambda[f];
    const double q = ((1.0 - lam) * s.velocity[m.face_owner(f)] + lam * s.velocity[m.face_neighbour(f)])
                         .dot(m.face_area_vector(f));
    const double sign = m.face_owner(f) == immersed_[i].cell ? 1.0 : -1.0;
    w.divergence[immersed_[i].cell] += sign * (immersed_velocity_[i].dot(m.face_area_vector(f)) - q);
  }
  for (Index f = ni; f < nf; ++f)
    w.divergence[m.face_owner(f)] += s.boundary_velocity[f - ni].dot(m.face_area_vector(f));
  for (const Index c : cells_) {
    if (!coupling_.empty() && !coupling_.active(c)) continue;
    const double dv = w.divergence[c] / m.cell_volume(c);
    div2 += dv * dv * m.cell_volume(c);
    vol += m.cell_volume(c);
  }
  {
    double sums[2] = {div2, vol};
    total(sums);
    div2 = sums[0];
    vol = sums[1];
  }
  report.divergence_rms = std::sqrt(div2 / vol);
  report.converged = report.continuity_residual < pvc.tolerance &&
                     report.momentum_residual[0] < pvc.tolerance &&
                     report.momentum_residual[1] < pvc.tolerance &&
                     report.momentum_residual[2] < pvc.tolerance;
  return report;
}

void FlowSolver::finish_step(FlowState& s) {
  // F - ubar . S with the converged fields: the next step's Eq. (4.19) history.
  const mesh::Mesh& m = mesh_;
  Work& w = *work_;
  const Index ni = m.n_internal_faces();
  const int dim = m.dimension();
  const bool high_order = model_.coupling.high_order_face_interpolation;
  update_boundary_values(s, s.time, false);
  update_immersed_values(s, w.ib_pressure);
  for (int k = 0; k < dim; ++k) {
    for (Index c = 0; c < m.n_cells(); ++c) w.component[k][c] = s.velocity[c][k];
    for (Index f = ni; f < m.n_faces(); ++f) w.boundary_component[k][f - ni] = s.boundary_velocity[f - ni][k];
    for (std::size_t i = 0; i < immersed_.size(); ++i) w.ib_component[k][i] = immersed_velocity_[i][k];
    gradient(w.component[k], w.boundary_component[k], w.grad_u[k], w.scratch, w.ib_component[k], true);
  }
  s.face_correction.assign(static_cast<std::size_t>(m.n_faces()), 0.0);
  for (const Index f : faces_) {
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    Vec3 uf = Vec3::Zero();
    for (int k = 0; k < dim; ++k)
      uf[k] = face_value(geometry_, f, s.velocity[p][k], s.velocity[n][k], w.grad_u[k][p],
                         w.grad_u[k][n], high_order);
    s.face_correction[f] = skip_face(f) ? 0.0 : s.flux[f] - uf.dot(m.face_area_vector(f));
  }
  for (Index f = ni; f < m.n_faces(); ++f)
    s.face_correction[f] = s.flux[f] - s.boundary_velocity[f - ni].dot(m.face_area_vector(f));
  // Interpolation faces (loose coupling): their own F_I - u_I . S, oriented with the face.
  for (std::size_t i = 0; i < w.iface_face.size(); ++i) {
    const Index f = w.iface_face[i];
    const double sign = m.face_owner(f) == w.iface_cell[i] ? 1.0 : -1.0;
    s.face_correction[f] = sign * (w.iface_flux[i] - w.iface_velocity_flux[i]);
  }
  s.volume = m.cell_volumes();
}

IterationReport FlowSolver::advance(FlowState& s, double dt, const GridMotion* motion) {
  if (model_.discretisation.time == TimeScheme::steady)
    throw ConfigError("flow model: advance() needs a time scheme (euler or bdf2), not steady");
  if (!(dt > 0.0)) throw ConfigError(fmt::format("time step {} s: must be positive", dt));
  require_coupling();
  const mesh::Mesh& m = mesh_;
  Work& w = *work_;
  // The state to return to if the step fails, kept in Work (its storage is reused every step).
  FlowState& backup = w.backup;
  backup = s;

  // Previous levels.
  s.velocity_old[1].swap(s.velocity_old[0]);
  s.volume_old[1].swap(s.volume_old[0]);
  s.face_correction_old[1].swap(s.face_correction_old[0]);
  s.velocity_old[0] = s.velocity;
  s.volume_old[0] = s.volume;
  s.face_correction_old[0] = s.face_correction;
  s.levels = std::min(s.levels + 1, 2);
  w.tc = time_coefficients(model_.discretisation.time, s.levels);
  s.time += dt;
  ++s.step;

  // Grid fluxes F_g (Eq. 4.5), consistent with the time scheme so that the discrete GCL holds.
  if (motion) {
    if (motion->swept_volumes.size() != static_cast<std::size_t>(m.n_faces()))
      throw ConfigError(fmt::format("grid motion: {} swept volumes for {} faces",
                                    motion->swept_volumes.size(), m.n_faces()));
    FvGeometry::rebuild(m, model_.discretisation.skewness_limit, geometry_);
    if (motion->boundary_face_velocity.size() != static_cast<std::size_t>(m.n_faces() - m.n_internal_faces()))
      throw ConfigError(fmt::format("grid motion: {} face velocities for {} boundary faces",
                                    motion->boundary_face_velocity.size(), m.n_faces() - m.n_internal_faces()));
    w.face_velocity = motion->boundary_face_velocity;
    const bool second = w.tc.c2 != 0.0 && s.swept_old.size() == motion->swept_volumes.size();
    for (Index f = 0; f < m.n_faces(); ++f) {
      double sw = w.tc.c0 * motion->swept_volumes[f];
      if (second) sw -= w.tc.c2 * s.swept_old[f];
      w.grid_flux[f] = sw / dt;
    }
    s.swept_old = motion->swept_volumes;
    // The fluxes of the last step belong to the old face areas: carry the velocity over to the
    // new faces and keep the Rhie-Chow part (F - ubar . S), the first iterate of this step.
    const Index ni = m.n_internal_faces();
    const bool high_order = model_.coupling.high_order_face_interpolation;
    for (Index f = 0; f < m.n_faces(); ++f) {
      const Index p = m.face_owner(f);
      Vec3 uf = s.velocity[p];
      if (f < ni) {
        const Index n = m.face_neighbour(f);
        for (int k = 0; k < m.dimension(); ++k)
          uf[k] = face_value(geometry_, f, s.velocity[p][k], s.velocity[n][k], w.grad_u[k][p],
                             w.grad_u[k][n], high_order);
      } else {
        uf = s.boundary_velocity[f - ni];
      }
      s.flux[f] = uf.dot(m.face_area_vector(f)) + s.face_correction[f];
    }
  } else {
    std::fill(w.grid_flux.begin(), w.grid_flux.end(), 0.0);
    w.face_velocity.clear();
    s.swept_old.clear();
  }

  const auto& pvc = model_.coupling;
  const int iterations = s.step == 1 ? std::max(pvc.first_step_outer_iterations, pvc.max_outer_iterations)
                                     : pvc.max_outer_iterations;
  IterationReport report;
  for (int it = 0; it < iterations; ++it) {
    report = outer_iteration(s, dt, true);
    report.outer_iterations = it + 1;
    if (!agree(report.finite && all_finite(s))) {
      s = backup;
      throw SimulationError(fmt::format(
          "flow solver: the fields became non-finite in step {} (t = {:.6g} s), outer iteration {}; "
          "a smaller time step or stronger under-relaxation may help",
          backup.step + 1, backup.time + dt, it + 1));
    }
    if (report.converged) break;
  }
  // A blow-up with finite values (fringe feedback on an overlap thinner than the cells, seen with
  // fields of 1e120) must stop the run as well: a net in- or outflow per step of many times the
  // cells' own volume is no incompressible flow, however few iterations the step took.
  if (report.divergence_rms * dt > kDivergedVolumeFraction) {
    s = backup;
    throw SimulationError(fmt::format(
        "flow solver: the run diverged in step {} (t = {:.6g} s): the rms of div u is {:.3g} 1/s, "
        "{:.3g} cell volumes per time step (limit {:g}); a smaller time step, stronger "
        "under-relaxation or a wider overset overlap may help",
        backup.step + 1, backup.time + dt, report.divergence_rms, report.divergence_rms * dt,
        kDivergedVolumeFraction));
  }
  finish_step(s);
  return report;
}

IterationReport FlowSolver::solve_steady(FlowState& s,
                                         const std::function<void(const IterationReport&)>& progress) {
  require_coupling();
  Work& w = *work_;
  std::fill(w.grid_flux.begin(), w.grid_flux.end(), 0.0);
  w.face_velocity.clear();
  IterationReport report;
  FlowState last = s;
  for (int it = 0; it < model_.coupling.max_outer_iterations; ++it) {
    report = outer_iteration(s, 0.0, false);
    report.outer_iterations = it + 1;
    if (!agree(report.finite && all_finite(s))) {
      s = last;
      throw SimulationError(fmt::format(
          "flow solver: the fields became non-finite at steady iteration {}; stronger "
          "under-relaxation may help", it + 1));
    }
    if (progress) progress(report);
    if (report.converged) break;
    if ((it & 15) == 0) last = s;
  }
  finish_step(s);
  return report;
}

std::vector<Vec3> FlowSolver::pressure_gradient(const FlowState& s) const {
  // The hidden cells behind immersed faces hold the wall pressure (update_immersed_values).
  std::vector<double> ib(immersed_.size());
  for (std::size_t i = 0; i < ib.size(); ++i) ib[i] = s.pressure[immersed_[i].hidden];
  std::vector<Vec3> grad(s.pressure.size(), Vec3::Zero()), prev;
  gradient(s.pressure, s.boundary_pressure, grad, prev, ib);
  return grad;
}

void FlowSolver::for_velocity_gradient(const FlowState& s, const std::function<void(int, std::span<const Vec3>)>& use) const {
  const Index nc = mesh_.n_cells();
  std::vector<double> phi(static_cast<std::size_t>(nc)), bnd(s.boundary_velocity.size()), ib(immersed_.size());
  std::vector<Vec3> grad, prev;
  for (int k = 0; k < mesh_.dimension(); ++k) {
    for (Index c = 0; c < nc; ++c) phi[c] = s.velocity[c][k];
    for (std::size_t b = 0; b < bnd.size(); ++b) bnd[b] = s.boundary_velocity[b][k];
    for (std::size_t i = 0; i < ib.size(); ++i) ib[i] = immersed_velocity_[i][k];
    grad.assign(static_cast<std::size_t>(nc), Vec3::Zero());
    gradient(phi, bnd, grad, prev, ib);
    use(k, grad);
  }
}

std::vector<Mat3> FlowSolver::velocity_gradient(const FlowState& s) const {
  std::vector<Mat3> out(static_cast<std::size_t>(mesh_.n_cells()), Mat3::Zero());
  for_velocity_gradient(s, [&](int k, std::span<const Vec3> grad) {
    for (std::size_t c = 0; c < out.size(); ++c) out[c].row(k) = grad[c].transpose();
  });
  return out;
}

std::vector<Vec3> FlowSolver::vorticity(const FlowState& s) const {
  std::vector<Vec3> w(static_cast<std::size_t>(mesh_.n_cells()), Vec3::Zero());
  // curl u from grad u_k, component by component: u_k adds d_j u_k to w_i and takes d_i u_k from
  // w_j, (k, i, j) cyclic (the same sums as from the whole tensor).
  for_velocity_gradient(s, [&](int k, std::span<const Vec3> g) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (std::size_t c = 0; c < w.size(); ++c) {
      w[c][i] += g[c][j];
      w[c][j] -= g[c][i];
    }
  });
  return w;
}

std::size_t FlowSolver::memory_bytes() const {
  const Work& w = *work_;
  auto vec_bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  auto csr = [](const linear::CsrMatrix& a) {
    return static_cast<std::size_t>(a.nonZeros()) * (sizeof(double) + sizeof(int)) +
           static_cast<std::size_t>(a.outerSize() + 1) * sizeof(int);
  };
  std::size_t b = csr(w.momentum.matrix()) + csr(w.pressure.matrix());
  b += static_cast<std::size_t>(w.x.size() * 6) * sizeof(double);  // rhs[3], x, pc, pc_rhs
  for (int k = 0; k < 3; ++k)
    b += vec_bytes(w.component[k]) + vec_bytes(w.boundary_component[k]) + vec_bytes(w.grad_u[k]);
  b += vec_bytes(w.grad_p) + vec_bytes(w.grad_pc) + vec_bytes(w.scratch) + vec_bytes(w.volume_over_a) +
       vec_bytes(w.transient_weight) + vec_bytes(w.grid_flux) + vec_bytes(w.pc_boundary) +
       vec_bytes(w.divergence);
  const FvGeometry& g = geometry_;
  b += vec_bytes(g.normal) + vec_bytes(g.area) + vec_bytes(g.d_dot_n) + vec_bytes(g.lambda) +
       vec_bytes(g.r_e_prime_e) + vec_bytes(g.t_owner) + vec_bytes(g.t_neighbour) +
       vec_bytes(g.lsq_inverse);
  return b;
}

}  // namespace flapsim::cfd::fvm
