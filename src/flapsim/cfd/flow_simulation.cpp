#include "flapsim/cfd/flow_simulation.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/cfd/parallel/row_distribution.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"

namespace flapsim::cfd {

using mesh::Index;
using mesh::Vec3;
using Clock = std::chrono::steady_clock;

namespace {


bool prescribed_moving(const OversetBlockInput& b) {
  return !b.motion.is_static() || static_cast<bool>(b.deformation);
}

}  // namespace

Loads express_in(const Loads& l, const mesh::Mat3& R_b0) {
  return Loads{R_b0 * l.pressure, R_b0 * l.viscous, R_b0 * l.moment};
}

// The parts that need stable addresses: the union (the solver holds a reference to it), the
// overset grid and its assembly, and the solver. One copy of each mesh: the union, which the
// solver works on, and, with several blocks, the overset grid's block meshes (its search
// structures number cells block by block); a single block is its union.
struct FlowSimulation::Impl {
  mesh::MeshUnion join;
  std::unique_ptr<overset::OversetGrid> grid;
  std::vector<Vec3> reference;  // a single block's nodes as meshed (the grid keeps its blocks')
  overset::Assembly assembly;
  std::unique_ptr<fvm::FlowSolver> solver;
  std::optional<parallel::PartitionQuality> partition;  // a parallel run's

  const mesh::Mesh& block(std::size_t b) const { return grid ? grid->mesh(static_cast<int>(b)) : join.mesh; }
  std::span<const Vec3> reference_points(std::size_t b) const {
    return grid ? std::span<const Vec3>(grid->reference_points(static_cast<int>(b))) : std::span<const Vec3>(reference);
  }
  // Block b's nodes within the union's.
  std::span<const Vec3> points_of(std::span<const Vec3> all, std::size_t b) const {
    return all.subspan(static_cast<std::size_t>(join.point_offsets[b]),
                       static_cast<std::size_t>(join.point_offsets[b + 1] - join.point_offsets[b]));
  }
};

FlowSimulation::FlowSimulation(FlowCase c, const std::vector<std::string>& driven,
                               std::span<const BlockPose> initial)
    : case_(std::move(c)), impl_(std::make_unique<Impl>()) {
  const std::size_t n = case_.blocks.size();
  if (n == 0) throw ConfigError(fmt::format("{}: no blocks", case_.file));
  driven_.assign(n, false);
  for (const auto& name : driven) {
    const int b = find_block(name);
    const auto& in = case_.blocks[static_cast<std::size_t>(b)];
    if (in.deformation)
      throw ConfigError(fmt::format("{}: block '{}' deforms and cannot also be driven by the dynamics", case_.file, name));
    if (!in.motion.is_static())
      throw ConfigError(fmt::format("{}: block '{}' has a prescribed motion and cannot also be driven by the dynamics "
                                    "(remove its 'motion')", case_.file, name));
    if (b == 0 && n > 1)
      throw ConfigError(fmt::format("{}: block '{}' is the background of an overset case; drive a child block",
                                    case_.file, name));
    driven_[static_cast<std::size_t>(b)] = true;
  }
  for (std::size_t b = 0; b < n; ++b) moving_ = moving_ || driven_[b] || prescribed_moving(case_.blocks[b]);
  if (steady() && moving_) throw ConfigError(fmt::format("{}: a steady case cannot have moving blocks", case_.file));

  poses_.assign(n, mesh::RigidPose{});
  for (const auto& bp : initial) {
    if (bp.block < 0 || bp.block >= n_blocks() || !driven_[static_cast<std::size_t>(bp.block)])
      throw ConfigError(fmt::format("{}: an initial pose for block {}, which is not driven", case_.file, bp.block));
    poses_[static_cast<std::size_t>(bp.block)] = bp.pose;
  }
  Impl& im = *impl_;
  std::vector<mesh::Mesh> meshes;
  std::vector<std::vector<mesh::Patch>> block_patches;
  for (auto& b : case_.blocks) {
    block_patches.push_back(b.mesh.patches());
    meshes.push_back(std::exchange(b.mesh, mesh::Mesh{}));  // the case keeps no copy
  }
  if (n > 1) {
    std::vector<overset::BlockSpec> specs;
    for (const auto& b : case_.blocks) specs.push_back(b.spec);
    im.grid = std::make_unique<overset::OversetGrid>(std::move(meshes), std::move(specs));
    place_blocks(case_.start_time, {}, nullptr);
    std::vector<const mesh::Mesh*> ptrs;
    for (std::size_t b = 0; b < n; ++b) ptrs.push_back(&im.grid->mesh(static_cast<int>(b)));
    im.join = mesh::mesh_union(ptrs);
  } else {
    if (moving_) im.reference = meshes[0].points();
    mesh::RigidPose pose;
    if (placement(0, case_.start_time, {}, pose)) {
      meshes[0].move_points(mesh::moved_points(im.reference, pose, case_.blocks[0].deformation, case_.start_time));
      poses_[0] = pose;
    }
    const mesh::Mesh* ptr = &meshes[0];
    im.join = mesh::mesh_union(std::span<const mesh::Mesh* const>(&ptr, 1));
  }
  const mesh::Mesh& m = im.join.mesh;
  fvm::FlowModel model = case_.model;
  // Conditions of the union's patches ("block/patch"), looked up by name.
  model.boundaries.assign(m.patches().size(), fvm::BoundaryCondition{});
  for (std::size_t b = 0; b < n; ++b) {
    const auto& patches = block_patches[b];
    for (std::size_t i = 0; i < patches.size(); ++i) {
      const Index u = m.find_patch(mesh::union_patch_name(case_.blocks[b].name, patches[i].name));
      if (u < 0) {
        if (patches[i].size == 0) continue;
        throw MeshError(fmt::format("{}: patch '{}' of block '{}' is missing from the joined mesh",
                                    case_.file, patches[i].name, case_.blocks[b].name));
      }
      model.boundaries[static_cast<std::size_t>(u)] = case_.block_boundaries[b][i];
    }
  }
  case_.model = model;
  im.solver = std::make_unique<fvm::FlowSolver>(m, std::move(model));
  state_ = im.solver->initial_state(case_.initial_velocity, case_.initial_pressure, case_.start_time);
  for (std::size_t b = 0; b < n; ++b)
    if (case_.blocks[b].spec.immersed) immersed_blocks_.push_back(static_cast<int>(b));
  assemble(poses_, 0.0);
  if (const int ranks = parallel::world_size(); ranks > 1) distribute(ranks);
}

// The cells of the union among the ranks, weighted by their work at the start time's assembly
// (the partition stays fixed as the blocks move: the same one on every rank, in a run and its
// restart), and the solver's linear solves distributed by it.
void FlowSimulation::distribute(int ranks) {
  Impl& im = *impl_;
  const fvm::OversetCoupling* coupling = im.solver->overset().empty() ? nullptr : &im.solver->overset();
  const std::vector<int> work = parallel::cell_work(mesh(), coupling);
  const parallel::CellPartition partition = parallel::partition_cells(mesh(), coupling, work, ranks);
  im.partition = parallel::partition_quality(mesh(), coupling, work, partition);
  im.solver->set_distribution(
      std::make_shared<const parallel::RowDistribution>(partition.part, ranks, parallel::world_rank()));
}

const parallel::PartitionQuality* FlowSimulation::partition() const {
  return impl_->partition ? &*impl_->partition : nullptr;
}

FlowSimulation::~FlowSimulation() = default;

const mesh::Mesh& FlowSimulation::mesh() const { return impl_->join.mesh; }
const mesh::MeshUnion& FlowSimulation::blocks_union() const { return impl_->join; }
const mesh::Mesh& FlowSimulation::block_mesh(int b) const { return impl_->block(static_cast<std::size_t>(b)); }
const fvm::FlowSolver& FlowSimulation::solver() const { return *impl_->solver; }
bool FlowSimulation::steady() const { return case_.model.discretisation.time == fvm::TimeScheme::steady; }

int FlowSimulation::find_block(const std::string& name) const {
  std::string names;
  for (std::size_t b = 0; b < case_.blocks.size(); ++b) {
    if (case_.blocks[b].name == name) return static_cast<int>(b);
    names += (b ? ", " : "") + case_.blocks[b].name;
  }
  throw ConfigError(fmt::format("{}: no block '{}' (blocks: {})", case_.file, name, names));
}

long FlowSimulation::chained_donors() const { return impl_->grid ? impl_->assembly.chained_donors : 0; }

std::size_t FlowSimulation::mesh_memory_bytes() const {
  std::size_t bytes = impl_->join.mesh.memory_bytes() + impl_->reference.capacity() * sizeof(Vec3);
  if (impl_->grid) bytes += impl_->grid->memory_bytes() + impl_->assembly.memory_bytes();
  return bytes;
}

// Where block b is at time t: a driven block at its given pose (or its last one), the others at
// their prescribed placement. False for a block that never moves.
bool FlowSimulation::placement(std::size_t b, double t, std::span<const BlockPose> given, mesh::RigidPose& pose) const {
  const auto& in = case_.blocks[b];
  if (!driven_[b]) {
    if (!prescribed_moving(in)) return false;
    pose = in.motion.pose(t);
    return true;
  }
  pose = poses_[b];
  bool seen = false;
  for (const auto& bp : given)
    if (bp.block == static_cast<int>(b)) pose = bp.pose, seen = true;
  if (!seen && t > case_.start_time)
    throw ConfigError(fmt::format("{}: no pose at t = {} s for block '{}', which the dynamics drive", case_.file, t,
                                  in.name));
  return true;
}

// Places every block at time t: driven blocks at their given pose, the others at their
// prescribed placement (and deformation). The overset grid's blocks move; the union's new
// nodes go to `union_points` (when given).
void FlowSimulation::place_blocks(double t, std::span<const BlockPose> given, std::vector<Vec3>* union_points) {
  Impl& im = *impl_;
  for (const auto& bp : given)
    if (bp.block < 0 || bp.block >= n_blocks() || !driven_[static_cast<std::size_t>(bp.block)])
      throw ConfigError(fmt::format("{}: a pose for block {}, which the dynamics do not drive", case_.file, bp.block));
  for (std::size_t b = 0; b < case_.blocks.size(); ++b) {
    mesh::RigidPose pose;
    if (!placement(b, t, given, pose)) continue;
    const auto& in = case_.blocks[b];
    std::vector<Vec3> pts = mesh::moved_points(im.reference_points(b), pose, in.deformation, t);
    if (union_points)
      std::copy(pts.begin(), pts.end(), union_points->begin() + im.join.point_offsets[b]);
    if (im.grid) {
      if (in.deformation) im.grid->deform(static_cast<int>(b), std::move(pts));
      else im.grid->set_pose(static_cast<int>(b), pose);
    }
    poses_[b] = pose;
  }
}

// Immersed solids: which solid each immersed face belongs to (the one whose bounding box holds
// the hidden cell's centroid; the nearest solid cell where boxes overlap), and its velocity there
// from the rigid placements at the step's two times.
void FlowSimulation::update_immersed(const std::vector<mesh::RigidPose>& old_poses, double dt) {
  Impl& im = *impl_;
  const mesh::Mesh& m = im.join.mesh;
  const auto& faces = im.solver->immersed_faces();
  immersed_owner_.assign(faces.size(), -1);
  if (immersed_blocks_.empty()) return;
  std::vector<std::pair<Vec3, Vec3>> boxes;
  for (int b : immersed_blocks_) {
    Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
    for (const Vec3& x : im.block(static_cast<std::size_t>(b)).points()) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    const Vec3 pad = Vec3::Constant(1e-9 * (hi - lo).norm());
    boxes.emplace_back(lo - pad, hi + pad);
  }
  std::vector<Vec3> velocity(faces.size(), Vec3::Zero());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Vec3& x = m.cell_centroid(faces[i].hidden);
    int owner = -1, inside = 0;
    for (std::size_t k = 0; k < boxes.size(); ++k)
      if ((x.array() >= boxes[k].first.array()).all() && (x.array() <= boxes[k].second.array()).all()) {
        owner = immersed_blocks_[k];
        ++inside;
      }
    if (inside != 1) {
      double best = INFINITY;
      for (int b : immersed_blocks_) {
        const Index off = im.join.cell_offsets[static_cast<std::size_t>(b)];
        for (Index cell = 0; cell < im.block(static_cast<std::size_t>(b)).n_cells(); ++cell) {
          const double d = (m.cell_centroid(off + cell) - x).squaredNorm();
          if (d < best) best = d, owner = b;
        }
      }
    }
    immersed_owner_[i] = owner;
    const auto o = static_cast<std::size_t>(owner);
    if (dt > 0.0 && (driven_[o] || !case_.blocks[o].motion.is_static())) {
      const Vec3& xf = m.face_centroid(faces[i].face);
      velocity[i] = (xf - old_poses[o].apply(poses_[o].inverse(xf))) / dt;
    }
  }
  im.solver->set_immersed_velocity(std::move(velocity));
}

void FlowSimulation::assemble(const std::vector<mesh::RigidPose>& old_poses, double dt) {
  Impl& im = *impl_;
  if (!im.grid) return;
  im.grid->assemble(case_.assembly, im.assembly);
  im.solver->set_overset(fvm::make_overset_coupling(im.assembly, im.join.cell_offsets), state_);
  update_immersed(old_poses, dt);
}

StepReport FlowSimulation::advance(double t_new, std::span<const BlockPose> poses) {
  return advance(t_new, t_new - state_.time, poses);
}

StepReport FlowSimulation::advance(double t_new, double dt, std::span<const BlockPose> poses) {
  if (!(dt > 0.0) || !(t_new > state_.time))
    throw ConfigError(fmt::format("{}: advance to t = {} s from t = {} s: time must increase", case_.file, t_new,
                                  state_.time));
  if (std::abs(t_new - state_.time - dt) > 1e-9 * dt)
    throw ConfigError(fmt::format("{}: advance to t = {} s from t = {} s with a step of {} s", case_.file, t_new,
                                  state_.time, dt));
  StepReport r;
  Impl& im = *impl_;
  fvm::GridMotion motion;
  if (moving_) {
    const auto t0 = Clock::now();
    const std::vector<mesh::RigidPose> old_poses = poses_;
    const std::vector<Vec3> old_union_points = im.join.mesh.points();
    // A refused motion (an inverted cell) or a failed assembly (orphans: a block left its parent)
    // puts the blocks back where they were, so that the simulation is unchanged.
    auto put_back = [&] {
      if (im.grid)
        for (std::size_t b = 0; b < case_.blocks.size(); ++b) {
          if (!driven_[b] && !prescribed_moving(case_.blocks[b])) continue;
          const auto pts = im.points_of(old_union_points, b);
          if (case_.blocks[b].deformation) im.grid->deform(static_cast<int>(b), {pts.begin(), pts.end()});
          else im.grid->set_pose(static_cast<int>(b), old_poses[b]);
        }
      if (im.join.mesh.points() != old_union_points) im.join.mesh.move_points(old_union_points);
      poses_ = old_poses;
      if (im.grid) {
        try {
          im.grid->assemble(case_.assembly, im.assembly);  // the assembly of the placement kept
        } catch (const MeshError&) {
        }
      }
    };
    try {
      std::vector<Vec3> all = old_union_points;
      place_blocks(t_new, poses, &all);
      motion = fvm::move_mesh(im.join.mesh, std::move(all), dt);
      assemble(old_poses, dt);
    } catch (const MeshError& e) {
      put_back();
      throw MeshError(fmt::format("{}: moving the blocks to t = {:.6g} s: {}", case_.file, t_new, e.what()));
    } catch (...) {
      put_back();
      throw;
    }
    r.motion_assembly_seconds = seconds_since(t0);
  } else if (!poses.empty()) {
    throw ConfigError(fmt::format("{}: poses given for a simulation without driven blocks", case_.file));
  }
  const auto t1 = Clock::now();
  r.flow = im.solver->advance(state_, dt, moving_ ? &motion : nullptr);
  r.flow_seconds = seconds_since(t1);
  return r;
}

fvm::IterationReport FlowSimulation::solve_steady(const std::function<void(const fvm::IterationReport&)>& progress) {
  return impl_->solver->solve_steady(state_, progress);
}

Loads FlowSimulation::loads(const std::string& part, const Vec3& point_0) const {
  const Impl& im = *impl_;
  for (int b : immersed_blocks_)
    if (case_.blocks[static_cast<std::size_t>(b)].name == part ||
        part.rfind(case_.blocks[static_cast<std::size_t>(b)].name + "/", 0) == 0) {
      // An immersed solid: the force through the faces of the hole it cuts.
      std::vector<std::size_t> faces;
      for (std::size_t i = 0; i < immersed_owner_.size(); ++i)
        if (immersed_owner_[i] == b) faces.push_back(i);
      return im.solver->immersed_forces(state_, faces, point_0);
    }
  const Index patch = im.join.mesh.find_patch(part);
  if (patch < 0) throw ConfigError(fmt::format("{}: loads on '{}': no such patch or immersed block", case_.file, part));
  return fvm::patch_forces(im.join.mesh, im.solver->geometry(), case_.model.fluid, state_, patch, point_0);
}

Loads FlowSimulation::loads(std::span<const std::string> body, const Vec3& point_0) const {
  Loads sum;
  for (const auto& part : body) {
    const Loads l = loads(part, point_0);
    sum.pressure += l.pressure;
    sum.viscous += l.viscous;
    sum.moment += l.moment;
  }
  return sum;
}

std::vector<double> FlowSimulation::pressure_at(std::span<const Vec3> points) const {
  const mesh::Mesh& m = impl_->join.mesh;
  const auto grad_p = impl_->solver->pressure_gradient(state_);
  const auto& cp = impl_->solver->overset();
  std::vector<double> p;
  for (const Vec3& x : points) {
    Index best = -1;
    double d_best = INFINITY;
    for (Index cell = 0; cell < m.n_cells(); ++cell) {
      if (!cp.empty() && cp.hidden(cell)) continue;
      const double d = (m.cell_centroid(cell) - x).squaredNorm();
      if (d < d_best) d_best = d, best = cell;
    }
    p.push_back(state_.pressure[best] + grad_p[best].dot(x - m.cell_centroid(best)));
  }
  return p;
}

// The blocks, the overset grid and the union back at a saved placement, to the last bit.
void FlowSimulation::put_blocks(const std::vector<std::vector<Vec3>>& points, const std::vector<mesh::RigidPose>& poses,
                                const std::vector<overset::OversetGrid::RigidPlacement>& placements) {
  Impl& im = *impl_;
  std::vector<Vec3> all;
  for (std::size_t b = 0; b < points.size(); ++b) {
    if (im.grid) {
      if (case_.blocks[b].deformation) im.grid->deform(static_cast<int>(b), points[b]);
      else im.grid->restore_rigid_placement(static_cast<int>(b), placements[b]);
    }
    all.insert(all.end(), points[b].begin(), points[b].end());
  }
  if (all != im.join.mesh.points()) im.join.mesh.move_points(std::move(all));
  poses_ = poses;
}

FlowSimulation::Restart FlowSimulation::capture(bool with_geometry) {
  Impl& im = *impl_;
  im.solver->restart_linear_setup();
  im.solver->exchange_faces(state_);  // a parallel run's face values, whole on every rank
  Restart r;
  r.state = state_;
  r.memory = im.solver->memory(with_geometry);  // without: rebuilt from the placement on resume
  for (std::size_t b = 0; b < case_.blocks.size(); ++b) {
    const auto pts = im.points_of(im.join.mesh.points(), b);
    r.block_points.emplace_back(pts.begin(), pts.end());
  }
  r.poses = poses_;
  r.immersed_velocity = im.solver->immersed_velocity();
  if (im.grid)
    for (int b = 0; b < n_blocks(); ++b) r.grid_placements.push_back(im.grid->rigid_placement(b));
  return r;
}

FlowSimulation::Snapshot FlowSimulation::save() {
  return Snapshot{capture(true), impl_->assembly, impl_->solver->overset()};
}

void FlowSimulation::restore(const Snapshot& snap) {
  Impl& im = *impl_;
  const Restart& s = snap.saved;
  if (s.block_points.size() != case_.blocks.size() || s.state.velocity.size() != state_.velocity.size())
    throw ConfigError(fmt::format("{}: a snapshot of another simulation", case_.file));
  put_blocks(s.block_points, s.poses, s.grid_placements);
  im.assembly = snap.assembly;
  if (!snap.coupling.empty()) {
    fvm::FlowState scratch = s.state;  // set_overset fills uncovered cells; the saved fields win
    im.solver->set_overset(snap.coupling, scratch);
  }
  im.solver->restore(s.memory);
  if (!snap.coupling.empty()) {
    update_immersed(s.poses, 0.0);  // the owners; the velocities are the saved ones
    im.solver->set_immersed_velocity(s.immersed_velocity);
  }
  state_ = s.state;
}

FlowSimulation::Restart FlowSimulation::restart_data() { return capture(false); }

void FlowSimulation::resume(const Restart& r) {
  Impl& im = *impl_;
  const auto fail = [&](const std::string& what) {
    throw ConfigError(fmt::format("{}: the restart data do not fit this case: {}", case_.file, what));
  };
  const std::size_t n = case_.blocks.size();
  if (r.block_points.size() != n) fail(fmt::format("{} blocks saved, {} in the case", r.block_points.size(), n));
  for (std::size_t b = 0; b < n; ++b)
    if (r.block_points[b].size() != im.block(b).points().size())
      fail(fmt::format("block '{}' has {} points, {} saved", case_.blocks[b].name, im.block(b).points().size(),
                       r.block_points[b].size()));
  if (r.poses.size() != n) fail("a pose per block");
  if (r.grid_placements.size() != (im.grid ? n : 0u))
    fail(fmt::format("{} overset placements saved for {} overset blocks", r.grid_placements.size(),
                     im.grid ? n : 0u));
  const mesh::Mesh& m = im.join.mesh;
  const auto n_cells = static_cast<std::size_t>(m.n_cells()), n_faces = static_cast<std::size_t>(m.n_faces());
  if (r.state.velocity.size() != n_cells || r.state.pressure.size() != n_cells || r.state.flux.size() != n_faces)
    fail(fmt::format("{} cells and {} faces saved, {} and {} in the case", r.state.velocity.size(),
                     r.state.flux.size(), n_cells, n_faces));
  put_blocks(r.block_points, r.poses, r.grid_placements);
  state_ = r.state;
  if (im.grid) {
    // The assembly is a function of the placement: assembled afresh it is the one the run had.
    im.assembly = overset::Assembly{};
    im.grid->assemble(case_.assembly, im.assembly);
    fvm::FlowState scratch = r.state;  // set_overset fills uncovered cells; the saved fields win
    im.solver->set_overset(fvm::make_overset_coupling(im.assembly, im.join.cell_offsets), scratch);
  }
  fvm::FlowSolver::Memory memory = r.memory;
  memory.geometry = fvm::FvGeometry::build(im.join.mesh, case_.model.discretisation.skewness_limit);
  im.solver->restore(memory);
  if (!immersed_blocks_.empty()) {
    update_immersed(r.poses, 0.0);  // the owners; the velocities are the saved ones
    im.solver->set_immersed_velocity(r.immersed_velocity);
  }
}

}  // namespace flapsim::cfd
