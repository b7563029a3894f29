#include "flapsim/cfd/overset/assembly.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::overset {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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
  previous_point_hosts_.resize(meshes_.size());
}

void OversetGrid::set_pose(int b, const mesh::RigidPose& pose) {
  auto& m = meshes_[static_cast<std::size_t>(b)];
  m.move_points(mesh::moved_points(reference_[static_cast<std::size_t>(b)], pose));
  locators_[static_cast<std::size_t>(b)].moved(pose, false);
}

void OversetGrid::deform(int b, std::vector<Vec3> points) {
  meshes_[static_cast<std::size_t>(b)].move_points(std::move(points));
  locators_[static_cast<std::size_t>(b)].moved(mesh::RigidPose{}, true);
}

Assembly OversetGrid::assemble(const AssemblyOptions& options) {
  const auto t_start = Clock::now();
  const int nb = n_blocks();
  Assembly a;
  a.status.resize(static_cast<std::size_t>(nb));
  a.donor_block.resize(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    a.status[static_cast<std::size_t>(b)].assign(static_cast<std::size_t>(mesh(b).n_cells()), CellStatus::active);
    a.donor_block[static_cast<std::size_t>(b)].assign(static_cast<std::size_t>(mesh(b).n_cells()), -1);
  }

  // 1. Every child cuts its parent. cut_by[b][c]: the child that hid parent cell c.
  std::vector<std::vector<int>> cut_by(static_cast<std::size_t>(nb));
  std::vector<CutResult> cuts(static_cast<std::size_t>(nb));
  auto t0 = Clock::now();
  for (int b = 1; b < nb; ++b) {
    const int p = spec(b).parent;
    auto& cb = cut_by[static_cast<std::size_t>(p)];
    if (cb.empty()) cb.assign(static_cast<std::size_t>(mesh(p).n_cells()), -1);
    CutResult r = cut_hole(options.method, mesh(p), locators_[static_cast<std::size_t>(p)], mesh(b),
                           spec(b).cut, previous_point_hosts_[static_cast<std::size_t>(b)]);
    auto& st = a.status[static_cast<std::size_t>(p)];
    for (Index c : r.hidden) {
      if (cb[static_cast<std::size_t>(c)] >= 0 && cb[static_cast<std::size_t>(c)] != b)
        throw MeshError(fmt::format("blocks '{}' and '{}' both cut cell {} of '{}': partially "
                                    "overlapping blocks (Fig. 4.7c) are not supported",
                                    mesh(cb[static_cast<std::size_t>(c)]).name(), mesh(b).name(), c, mesh(p).name()));
      st[static_cast<std::size_t>(c)] = CellStatus::hidden;
      cb[static_cast<std::size_t>(c)] = b;
    }
    a.cut_points += r.points;
    previous_point_hosts_[static_cast<std::size_t>(b)] = r.point_hosts;
    cuts[static_cast<std::size_t>(b)] = std::move(r);
  }
  a.timings.cut = seconds_since(t0);

  // 2. Fringe layers: the parent's layer around each hole (with the child as donor block), the
  // child's outermost layer at b_out (with the parent as donor block); more layers outward.
  t0 = Clock::now();
  struct Receiver {
    int block;
    Index cell;
  };
  std::vector<std::vector<Index>> fringe(static_cast<std::size_t>(nb));
  auto mark = [&](int b, Index c, int donor) {
    auto& st = a.status[static_cast<std::size_t>(b)];
    if (st[static_cast<std::size_t>(c)] != CellStatus::active) return false;
    st[static_cast<std::size_t>(c)] = CellStatus::fringe;
    a.donor_block[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)] = donor;
    fringe[static_cast<std::size_t>(b)].push_back(c);
    return true;
  };
  // Parent side: non-hidden neighbours of hidden cells.
  for (int b = 1; b < nb; ++b) {
    const int p = spec(b).parent;
    const Mesh& m = mesh(p);
    std::vector<Index> layer;
    for (Index c : cuts[static_cast<std::size_t>(b)].hidden)
      for (Index f : m.cell_faces(c)) {
        const Index n = m.across(f, c);
        if (n >= 0 && mark(p, n, b)) layer.push_back(n);
      }
    for (int l = 1; l < spec(b).fringe_layers; ++l) {
      std::vector<Index> next;
      for (Index c : layer)
        for (Index f : m.cell_faces(c)) {
          const Index n = m.across(f, c);
          if (n >= 0 && mark(p, n, b)) next.push_back(n);
        }
      layer = std::move(next);
    }
  }
  // Child side: owners of b_out faces, then inward.
  for (int b = 1; b < nb; ++b) {
    const Mesh& m = mesh(b);
    const Patch& outer = m.patches()[static_cast<std::size_t>(m.find_patch(spec(b).cut.outer_patch))];
    std::vector<Index> layer;
    for (Index f = outer.start; f < outer.start + outer.size; ++f)
      if (mark(b, m.face_owner(f), spec(b).parent)) layer.push_back(m.face_owner(f));
    for (int l = 1; l < spec(b).fringe_layers; ++l) {
      std::vector<Index> next;
      for (Index c : layer)
        for (Index f : m.cell_faces(c)) {
          const Index n = m.across(f, c);
          if (n >= 0 && mark(b, n, spec(b).parent)) next.push_back(n);
        }
      layer = std::move(next);
    }
  }
  a.timings.fringe = seconds_since(t0);

  // 3. Donor search. Good starts: last step's host; for the parent's layer the child cell owning
  // the b_out face whose pushed point landed in the receiver; else the host of a neighbouring
  // receiver (receivers are resolved breadth-first along their layer).
  t0 = Clock::now();
  std::vector<std::vector<Index>> host(static_cast<std::size_t>(nb));
  std::vector<std::vector<Index>> face_hint(static_cast<std::size_t>(nb));
  for (int b = 1; b < nb; ++b) {
    const int p = spec(b).parent;
    auto& hint = face_hint[static_cast<std::size_t>(p)];
    if (hint.empty()) hint.assign(static_cast<std::size_t>(mesh(p).n_cells()), -1);
    const auto& r = cuts[static_cast<std::size_t>(b)];
    for (std::size_t k = 0; k < r.point_hosts.size(); ++k)
      hint[static_cast<std::size_t>(r.point_hosts[k])] = mesh(b).face_owner(r.point_faces[k]);
  }
  constexpr Index kNotReceiver = -2, kUnresolved = -3, kQueued = -4;
  std::vector<std::pair<Index, Index>> queue;  // (receiver, walk start)
  for (int b = 0; b < nb; ++b) {
    const Mesh& m = mesh(b);
    auto& h = host[static_cast<std::size_t>(b)];
    h.assign(static_cast<std::size_t>(m.n_cells()), kNotReceiver);
    for (Index c : fringe[static_cast<std::size_t>(b)]) h[static_cast<std::size_t>(c)] = kUnresolved;
    auto& prev = previous_host_[static_cast<std::size_t>(b)];
    const auto& hint = face_hint[static_cast<std::size_t>(b)];
    const auto& donor_of = a.donor_block[static_cast<std::size_t>(b)];
    for (Index root : fringe[static_cast<std::size_t>(b)]) {
      if (h[static_cast<std::size_t>(root)] != kUnresolved) continue;
      queue.assign(1, {root, hint.empty() ? -1 : hint[static_cast<std::size_t>(root)]});
      h[static_cast<std::size_t>(root)] = kQueued;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const auto [c, suggested] = queue[q];
        const int d = donor_of[static_cast<std::size_t>(c)];
        Index start = prev[static_cast<std::size_t>(c)] >= 0 ? prev[static_cast<std::size_t>(c)] : suggested;
        if (!hint.empty() && hint[static_cast<std::size_t>(c)] >= 0 && prev[static_cast<std::size_t>(c)] < 0)
          start = hint[static_cast<std::size_t>(c)];
        const Index found = locators_[static_cast<std::size_t>(d)].locate(m.cell_centroid(c), start, &a.search);
        h[static_cast<std::size_t>(c)] = found;
        prev[static_cast<std::size_t>(c)] = found;
        for (Index f : m.cell_faces(c)) {
          const Index n = m.across(f, c);
          if (n >= 0 && h[static_cast<std::size_t>(n)] == kUnresolved &&
              donor_of[static_cast<std::size_t>(n)] == d) {
            h[static_cast<std::size_t>(n)] = kQueued;
            queue.push_back({n, found >= 0 ? found : start});
          }
        }
      }
    }
  }
  a.timings.donors = seconds_since(t0);

  // 4. Stencils: the host and its active face neighbours; orphans where no valid host exists.
  t0 = Clock::now();
  std::vector<Vec3> donor_x;
  std::vector<double> w;
  for (int b = 0; b < nb; ++b) {
    const Mesh& m = mesh(b);
    for (Index c : fringe[static_cast<std::size_t>(b)]) {
      const int d = a.donor_block[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)];
      const Index hc = host[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)];
      const auto& dst = a.status[static_cast<std::size_t>(d)];
      if (hc < 0 || dst[static_cast<std::size_t>(hc)] == CellStatus::hidden) {
        a.orphans.push_back({b, c, m.cell_centroid(c),
                             hc < 0 ? fmt::format("centroid is outside block '{}'", mesh(d).name())
                                    : fmt::format("its host cell {} in block '{}' is hidden (the "
                                                  "overlap is thinner than the transition width "
                                                  "and fringe layers need)", hc, mesh(d).name())});
        continue;
      }
      if (dst[static_cast<std::size_t>(hc)] == CellStatus::fringe) ++a.chained_donors;
      const Mesh& dm = mesh(d);
      const std::size_t first = a.stencils.donor_cells.size();
      a.stencils.donor_cells.push_back(hc);
      for (Index f : dm.cell_faces(hc)) {
        const Index n = dm.across(f, hc);
        if (n >= 0 && dst[static_cast<std::size_t>(n)] == CellStatus::active) a.stencils.donor_cells.push_back(n);
      }
      const std::size_t count = a.stencils.donor_cells.size() - first;
      donor_x.resize(count);
      w.resize(count);
      for (std::size_t k = 0; k < count; ++k) donor_x[k] = dm.cell_centroid(a.stencils.donor_cells[first + k]);
      if (!stencil_weights(options.scheme, m.dimension(), m.cell_centroid(c), donor_x, w) &&
          options.scheme == InterpolationScheme::linear)
        ++a.linear_fallbacks;
      a.stencils.weights.insert(a.stencils.weights.end(), w.begin(), w.end());
      a.stencils.receiver_block.push_back(b);
      a.stencils.receiver_cell.push_back(c);
      a.stencils.donor_block.push_back(d);
      a.stencils.offsets.push_back(static_cast<Index>(a.stencils.donor_cells.size()));
    }
  }
  a.timings.stencils = seconds_since(t0);
  for (const auto& s : a.status) a.counts.push_back(count_status(s));
  a.timings.total = seconds_since(t_start);

  if (!a.orphans.empty() && !options.allow_orphans) {
    const Orphan& o = a.orphans.front();
    throw MeshError(fmt::format(
        "overset assembly: {} orphan cell(s) without a valid donor; first: cell {} of block '{}' "
        "at ({:.6g}, {:.6g}, {:.6g}): {} (set allow_orphans to write the assembly anyway)",
        a.orphans.size(), o.cell, mesh(o.block).name(), o.location.x(), o.location.y(),
        o.location.z(), o.reason));
  }
  return a;
}

}  // namespace flapsim::cfd::overset
