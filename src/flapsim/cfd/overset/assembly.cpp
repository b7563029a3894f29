#include "flapsim/cfd/overset/assembly.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"

namespace flapsim::cfd::overset {

namespace {

using Clock = std::chrono::steady_clock;

template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

StatusCounts count_status(const std::vector<CellStatus>& status) {
  StatusCounts n;
  for (CellStatus s : status) {
    if (s == CellStatus::hidden) ++n.hidden;
    else if (s == CellStatus::active) ++n.active;
    else ++n.fringe;
  }
  return n;
}

std::size_t Assembly::memory_bytes() const {
  std::size_t b = bytes(stencils.receiver_block) + bytes(stencils.receiver_cell) +
                  bytes(stencils.donor_block) + bytes(stencils.offsets) +
                  bytes(stencils.donor_cells) + bytes(stencils.weights);
  for (const auto& s : status) b += bytes(s);
  for (const auto& d : donor_block) b += bytes(d);
  return b;
}

OversetGrid::OversetGrid(std::vector<Mesh> meshes, std::vector<BlockSpec> specs)
    : meshes_(std::move(meshes)), specs_(std::move(specs)) {
  if (meshes_.empty()) throw ConfigError("overset grid: no blocks");
  if (specs_.size() != meshes_.size())
    throw ConfigError(fmt::format("overset grid: {} block specs for {} meshes", specs_.size(),
                                  meshes_.size()));
  for (int b = 0; b < n_blocks(); ++b) {
    const auto& s = specs_[static_cast<std::size_t>(b)];
    if (b == 0 && s.parent != -1)
      throw ConfigError(fmt::format("block '{}' (the first) is the background: it has no parent",
                                    meshes_[0].name()));
    if (b > 0 && (s.parent < 0 || s.parent >= b))
      throw ConfigError(fmt::format("block '{}': parent {} must be an earlier block (0..{})",
                                    meshes_[static_cast<std::size_t>(b)].name(), s.parent, b - 1));
    if (s.fringe_layers < 1 || s.fringe_layers > 4)
      throw ConfigError(fmt::format("block '{}': fringe_layers = {} (1..4)",
                                    meshes_[static_cast<std::size_t>(b)].name(), s.fringe_layers));
    if (b > 127) throw ConfigError("overset grid: at most 128 blocks");
    if (b > 0 && specs_[static_cast<std::size_t>(s.parent)].immersed)
      throw ConfigError(fmt::format("block '{}': its parent '{}' is an immersed solid, which "
                                    "carries no flow to lie in",
                                    meshes_[static_cast<std::size_t>(b)].name(),
                                    meshes_[static_cast<std::size_t>(s.parent)].name()));
    if (meshes_[static_cast<std::size_t>(b)].n_cells() == 0)
      throw MeshError(fmt::format("overset grid: block {} ('{}') has no cells", b,
                                  meshes_[static_cast<std::size_t>(b)].name()));
    if (meshes_[static_cast<std::size_t>(b)].dimension() != meshes_[0].dimension())
      throw MeshError(fmt::format("block '{}' is {}D in a {}D case", meshes_[static_cast<std::size_t>(b)].name(),
                                  meshes_[static_cast<std::size_t>(b)].dimension(), meshes_[0].dimension()));
  }
  for (const auto& m : meshes_) {
    reference_.push_back(m.points());
    previous_host_.emplace_back(static_cast<std::size_t>(m.n_cells()), -1);
  }
  // The locators point into meshes_, which never reallocates after this.
  for (const auto& m : meshes_) locators_.emplace_back(m);
  for (const auto& m : meshes_) hint_.emplace_back(static_cast<std::size_t>(m.n_cells()), -1);
  for (const auto& m : meshes_) queued_.emplace_back(static_cast<std::size_t>(m.n_cells()), 0);
  previous_point_hosts_.resize(meshes_.size());
  poses_.resize(meshes_.size());
  deformed_.assign(meshes_.size(), 0);
}

void OversetGrid::set_pose(int b, const mesh::RigidPose& pose) {
  auto& m = meshes_[static_cast<std::size_t>(b)];
  auto& current = poses_[static_cast<std::size_t>(b)];
  if (deformed_[static_cast<std::size_t>(b)]) {
    // The geometry is the deformed one: rebuild it from the placed reference nodes.
    m.move_points(mesh::moved_points(reference_[static_cast<std::size_t>(b)], pose));
    deformed_[static_cast<std::size_t>(b)] = 0;
    current = pose;
    locators_[static_cast<std::size_t>(b)].moved(pose, true);
    return;
  }
  // Nodes from the reference configuration (no drift); the geometry by the step's rigid map
  // x_new = R_d x_cur + t_d, R_d = R_new R_cur^T.
  const mesh::Mat3 r_d = pose.rotation * current.rotation.transpose();
  const Vec3 t_d = pose.pivot + pose.translation + pose.rotation * (current.pivot - pose.pivot) -
                   r_d * (current.pivot + current.translation);
  m.move_points_rigidly(mesh::moved_points(reference_[static_cast<std::size_t>(b)], pose), r_d, t_d);
  current = pose;
  locators_[static_cast<std::size_t>(b)].moved(pose, false);
}

OversetGrid::RigidPlacement OversetGrid::rigid_placement(int b) const {
  const auto i = static_cast<std::size_t>(b);
  if (deformed_[i]) return {};
  const Mesh& m = meshes_[i];
  return {poses_[i], m.face_centroids(), m.face_area_vectors(), m.cell_centroids()};
}

void OversetGrid::restore_rigid_placement(int b, const RigidPlacement& placed) {
  const auto i = static_cast<std::size_t>(b);
  if (placed.cell_centroids.empty()) return;
  meshes_[i].restore_rigid_placement(mesh::moved_points(reference_[i], placed.pose), placed.face_centroids,
                                     placed.face_area_vectors, placed.cell_centroids);
  poses_[i] = placed.pose;
  deformed_[i] = 0;
  locators_[i].moved(placed.pose, false);
}

void OversetGrid::deform(int b, std::vector<Vec3> points) {
  meshes_[static_cast<std::size_t>(b)].move_points(std::move(points));  // throws before any change
  poses_[static_cast<std::size_t>(b)] = mesh::RigidPose{};
  deformed_[static_cast<std::size_t>(b)] = 1;
  locators_[static_cast<std::size_t>(b)].moved(mesh::RigidPose{}, true);
}

void OversetGrid::forget_history() {
  for (auto& h : previous_point_hosts_) h.clear();
  for (auto& h : previous_host_) std::fill(h.begin(), h.end(), -1);
}

std::size_t OversetGrid::memory_bytes() const {
  std::size_t b = 0;
  for (const auto& m : meshes_) b += m.memory_bytes();
  for (const auto& r : reference_) b += bytes(r);
  for (const auto& h : previous_point_hosts_) b += bytes(h);
  for (const auto& h : previous_host_) b += bytes(h);
  for (const auto& h : hint_) b += bytes(h);
  for (const auto& q : queued_) b += bytes(q);
  for (const auto& l : locators_) b += l.memory_bytes();
  return b;
}

Assembly OversetGrid::assemble(const AssemblyOptions& options) {
  Assembly a;
  assemble(options, a);
  return a;
}

void OversetGrid::assemble(const AssemblyOptions& options, Assembly& a) {
  const auto t_start = Clock::now();
  const int nb = n_blocks();
  // Reuse a's storage (per-cell arrays of millions of cells: fresh allocations would be
  // page-faulted in again at every time step).
  a.stencils.receiver_block.clear();
  a.stencils.receiver_cell.clear();
  a.stencils.donor_block.clear();
  a.stencils.offsets.assign(1, 0);
  a.stencils.donor_cells.clear();
  a.stencils.weights.clear();
  a.orphans.clear();
  a.counts.clear();
  a.chained_donors = a.linear_fallbacks = a.cut_points = 0;
  a.search = {};
  a.timings = {};
  a.status.resize(static_cast<std::size_t>(nb));
  a.donor_block.resize(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    a.status[static_cast<std::size_t>(b)].assign(static_cast<std::size_t>(mesh(b).n_cells()), CellStatus::active);
    a.donor_block[static_cast<std::size_t>(b)].assign(static_cast<std::size_t>(mesh(b).n_cells()), -1);
  }

  // 1. Every child cuts its parent.
  std::vector<CutResult> cuts(static_cast<std::size_t>(nb));
  auto t0 = Clock::now();
  for (int b = 1; b < nb; ++b) {
    const int p = spec(b).parent;
    CutSpec cut = spec(b).cut;
    if (spec(b).immersed) {
      cut.transition_width = 0.0;
      cut.wall_patch.clear();
    }
    CutResult r = cut_hole(options.method, mesh(p), locators_[static_cast<std::size_t>(p)], mesh(b),
                           cut, previous_point_hosts_[static_cast<std::size_t>(b)]);
    if (spec(b).immersed) {
      // The cut at d0 = 0 hides the cells inside the boundary's host layer; of the layer itself
      // (the hosts of the boundary points), those whose centroid lies in the solid are hidden
      // too: the hole is then every parent cell with its centroid in the solid.
      std::vector<Index> layer = r.point_hosts;
      std::sort(layer.begin(), layer.end());
      layer.erase(std::unique(layer.begin(), layer.end()), layer.end());
      const Index start = mesh(b).n_cells() > 0 ? 0 : -1;
      for (Index c : layer)
        if (locators_[static_cast<std::size_t>(b)].locate(mesh(p).cell_centroid(c), start) >= 0)
          r.hidden.push_back(c);
      std::sort(r.hidden.begin(), r.hidden.end());
      auto& own = a.status[static_cast<std::size_t>(b)];
      std::fill(own.begin(), own.end(), CellStatus::hidden);
    }
    auto& st = a.status[static_cast<std::size_t>(p)];
    for (Index c : r.hidden) {
      if (st[static_cast<std::size_t>(c)] == CellStatus::hidden)
        throw MeshError(fmt::format("block '{}' and another block both cut cell {} of '{}': "
                                    "partially overlapping blocks (Fig. 4.7c) are not supported",
                                    mesh(b).name(), c, mesh(p).name()));
      st[static_cast<std::size_t>(c)] = CellStatus::hidden;
    }
    a.cut_points += r.points;
    previous_point_hosts_[static_cast<std::size_t>(b)] = r.point_hosts;
    cuts[static_cast<std::size_t>(b)] = std::move(r);
  }
  a.timings.cut = seconds_since(t0);

  // 2. Fringe layers: the parent's layer around each hole (the child is its donor block), the
  // child's outermost layer at b_out (the parent is its donor block); more layers outward.
  t0 = Clock::now();
  auto& fringe = fringe_;
  fringe.resize(static_cast<std::size_t>(nb));
  for (auto& f : fringe) f.clear();
  auto mark = [&](int b, Index c, int donor) {
    auto& st = a.status[static_cast<std::size_t>(b)];
    if (st[static_cast<std::size_t>(c)] != CellStatus::active) return false;
    st[static_cast<std::size_t>(c)] = CellStatus::fringe;
    a.donor_block[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)] = static_cast<std::int8_t>(donor);
    fringe[static_cast<std::size_t>(b)].push_back(c);
    return true;
  };
  auto grow = [&](int b, std::vector<Index> layer, int layers, int donor) {
    const Mesh& m = mesh(b);
    for (int l = 1; l < layers; ++l) {
      std::vector<Index> next;
      for (Index c : layer)
        for (Index n : m.cell_neighbours(c))
          if (n >= 0 && mark(b, n, donor)) next.push_back(n);
      layer = std::move(next);
    }
  };
  for (int b = 1; b < nb; ++b) {
    if (spec(b).immersed) continue;  // the hole's edge is a wall, not an interface
    const int p = spec(b).parent;
    const Mesh& m = mesh(p);
    std::vector<Index> layer;
    for (Index c : cuts[static_cast<std::size_t>(b)].hidden)
      for (Index n : m.cell_neighbours(c))
        if (n >= 0 && mark(p, n, b)) layer.push_back(n);
    grow(p, std::move(layer), spec(b).fringe_layers, b);
  }
  for (int b = 1; b < nb; ++b) {
    if (spec(b).immersed) continue;
    const Mesh& m = mesh(b);
    const Patch& outer = m.patches()[static_cast<std::size_t>(m.find_patch(spec(b).cut.outer_patch))];
    std::vector<Index> layer;
    for (Index f = outer.start; f < outer.start + outer.size; ++f)
      if (mark(b, m.face_owner(f), spec(b).parent)) layer.push_back(m.face_owner(f));
    grow(b, std::move(layer), spec(b).fringe_layers, spec(b).parent);
  }
  a.timings.fringe = seconds_since(t0);

  // 3. Donor search. Good starts: last step's host; for the parent's layer, the child cell that
  // owns the b_out face whose pushed point landed in the receiver; else the host of a
  // neighbouring receiver (receivers are resolved breadth-first along their layer).
  t0 = Clock::now();
  for (int b = 1; b < nb; ++b) {
    auto& hint = hint_[static_cast<std::size_t>(spec(b).parent)];
    const auto& r = cuts[static_cast<std::size_t>(b)];
    for (std::size_t k = 0; k < r.point_hosts.size(); ++k)
      hint[static_cast<std::size_t>(r.point_hosts[k])] = mesh(b).face_owner(r.point_faces[k]);
  }
  // Each receiver's stencil is built right after its host is found, while the host's data are
  // in cache: the host and its active face neighbours; an orphan where no valid host exists.
  std::size_t n_receivers = 0;
  for (const auto& f : fringe) n_receivers += f.size();
  a.stencils.receiver_block.reserve(n_receivers);
  a.stencils.receiver_cell.reserve(n_receivers);
  a.stencils.donor_block.reserve(n_receivers);
  a.stencils.offsets.reserve(n_receivers + 1);
  a.stencils.donor_cells.reserve(7 * n_receivers);
  a.stencils.weights.reserve(7 * n_receivers);
  std::array<Vec3, 32> donor_x;
  std::array<double, 32> w;
  auto build_stencil = [&](int b, Index c, int d, Index hc) {
    const Mesh& m = mesh(b);
    const auto& dst = a.status[static_cast<std::size_t>(d)];
    if (hc < 0 || dst[static_cast<std::size_t>(hc)] == CellStatus::hidden) {
      a.orphans.push_back({b, c, m.cell_centroid(c),
                           hc < 0 ? fmt::format("centroid is outside block '{}'", mesh(d).name())
                                  : fmt::format("its host cell {} in block '{}' is hidden (the "
                                                "overlap is thinner than the transition width "
                                                "and fringe layers need)", hc, mesh(d).name())});
      return;
    }
    if (dst[static_cast<std::size_t>(hc)] == CellStatus::fringe) ++a.chained_donors;
    const Mesh& dm = mesh(d);
    const std::size_t first = a.stencils.donor_cells.size();
    a.stencils.donor_cells.push_back(hc);
    donor_x[0] = dm.cell_centroid(hc);
    std::size_t count = 1;
    for (Index n : dm.cell_neighbours(hc))
      if (n >= 0 && dst[static_cast<std::size_t>(n)] == CellStatus::active && count < donor_x.size()) {
        a.stencils.donor_cells.push_back(n);
        donor_x[count++] = dm.cell_centroid(n);
      }
    if (!stencil_weights(options.scheme, m.dimension(), m.cell_centroid(c),
                         std::span<const Vec3>(donor_x.data(), count), std::span<double>(w.data(), count)) &&
        options.scheme == InterpolationScheme::linear)
      ++a.linear_fallbacks;
    a.stencils.weights.insert(a.stencils.weights.end(), w.begin(), w.begin() + static_cast<std::ptrdiff_t>(count));
    a.stencils.receiver_block.push_back(b);
    a.stencils.receiver_cell.push_back(c);
    a.stencils.donor_block.push_back(d);
    a.stencils.offsets.push_back(static_cast<Index>(first + count));
  };
  auto& queue = queue_;  // (receiver, walk start)
  for (int b = 0; b < nb; ++b) {
    const Mesh& m = mesh(b);
    auto& prev = previous_host_[static_cast<std::size_t>(b)];
    auto& hint = hint_[static_cast<std::size_t>(b)];
    const auto& donor_of = a.donor_block[static_cast<std::size_t>(b)];
    auto& queued = queued_[static_cast<std::size_t>(b)];  // all 0 between assemblies
    for (Index root : fringe[static_cast<std::size_t>(b)]) {
      if (queued[static_cast<std::size_t>(root)]) continue;
      queue.assign(1, {root, -1});
      queued[static_cast<std::size_t>(root)] = 1;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const auto [c, suggested] = queue[q];
        const int d = donor_of[static_cast<std::size_t>(c)];
        Index start = suggested;
        if (hint[static_cast<std::size_t>(c)] >= 0) start = hint[static_cast<std::size_t>(c)];
        if (prev[static_cast<std::size_t>(c)] >= 0) start = prev[static_cast<std::size_t>(c)];
        const Index found = locators_[static_cast<std::size_t>(d)].locate(m.cell_centroid(c), start, &a.search);
        prev[static_cast<std::size_t>(c)] = found;
        hint[static_cast<std::size_t>(c)] = -1;  // scratch back to its resting state
        build_stencil(b, c, d, found);
        for (Index n : m.cell_neighbours(c)) {
          if (n >= 0 && !queued[static_cast<std::size_t>(n)] &&
              a.status[static_cast<std::size_t>(b)][static_cast<std::size_t>(n)] == CellStatus::fringe &&
              donor_of[static_cast<std::size_t>(n)] == d) {
            queued[static_cast<std::size_t>(n)] = 1;
            queue.emplace_back(n, found >= 0 ? found : start);
          }
        }
      }
    }
  }
  for (int b = 0; b < nb; ++b)
    for (Index c : fringe[static_cast<std::size_t>(b)]) queued_[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)] = 0;
  // Hints set on cells that did not become receivers (red cells turned active) go back to -1.
  for (int b = 1; b < nb; ++b)
    for (Index h : cuts[static_cast<std::size_t>(b)].point_hosts)
      hint_[static_cast<std::size_t>(spec(b).parent)][static_cast<std::size_t>(h)] = -1;
  a.timings.donors = seconds_since(t0);
  // Counts from the lists (a pass over every cell would cost more than the search itself).
  a.counts.resize(static_cast<std::size_t>(nb));
  for (int b = 1; b < nb; ++b)
    a.counts[static_cast<std::size_t>(spec(b).parent)].hidden +=
        static_cast<Index>(cuts[static_cast<std::size_t>(b)].hidden.size());
  for (int b = 1; b < nb; ++b)
    if (spec(b).immersed) a.counts[static_cast<std::size_t>(b)].hidden += mesh(b).n_cells();
  for (int b = 0; b < nb; ++b) {
    auto& n = a.counts[static_cast<std::size_t>(b)];
    n.fringe = static_cast<Index>(fringe[static_cast<std::size_t>(b)].size());
    n.active = mesh(b).n_cells() - n.hidden - n.fringe;
  }
  a.timings.total = seconds_since(t_start);

  if (!a.orphans.empty() && !options.allow_orphans) {
    const Orphan& o = a.orphans.front();
    throw MeshError(fmt::format(
        "overset assembly: {} orphan cell(s) without a valid donor; first: cell {} of block '{}' "
        "at ({:.6g}, {:.6g}, {:.6g}): {} (set allow_orphans to write the assembly anyway)",
        a.orphans.size(), o.cell, mesh(o.block).name(), o.location.x(), o.location.y(),
        o.location.z(), o.reason));
  }
}

}  // namespace flapsim::cfd::overset
