#include "flapsim/cfd/mesh/structured.hpp"

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::mesh {

ElementBlock structured_block(std::string name, int ni, int nj, int nk, std::vector<Vec3> points) {
  const bool is_3d = nk > 1;
  if (ni < 2 || nj < 2 || nk < 1)
    throw MeshError(fmt::format("structured block '{}': needs at least 2 points along i and j "
                                "(got {} x {} x {})", name, ni, nj, nk));
  const auto n_points = static_cast<std::size_t>(ni) * nj * nk;
  if (points.size() != n_points)
    throw MeshError(fmt::format("structured block '{}': {} points given for {} x {} x {}", name,
                                points.size(), ni, nj, nk));
  ElementBlock b;
  b.name = std::move(name);
  b.dimension = is_3d ? 3 : 2;
  b.points = std::move(points);
  auto id = [&](int i, int j, int k) { return static_cast<Index>(i + ni * (j + nj * k)); };
  const int ck = is_3d ? nk - 1 : 1;
  b.cell_types.reserve(static_cast<std::size_t>(ni - 1) * (nj - 1) * ck);
  for (int k = 0; k < ck; ++k)
    for (int j = 0; j < nj - 1; ++j)
      for (int i = 0; i < ni - 1; ++i) {
        if (is_3d) {
          const Index n[8] = {id(i, j, k),         id(i + 1, j, k),         id(i + 1, j + 1, k),
                              id(i, j + 1, k),     id(i, j, k + 1),         id(i + 1, j, k + 1),
                              id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
          b.add_cell(CellType::hexa, n);
        } else {
          const Index n[4] = {id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0)};
          b.add_cell(CellType::quad, n);
        }
      }
  // Boundary faces, one patch per block side.
  if (!is_3d) {
    const Index imin = b.patch_index("imin"), imax = b.patch_index("imax");
    const Index jmin = b.patch_index("jmin"), jmax = b.patch_index("jmax");
    for (int j = 0; j < nj - 1; ++j) {
      const Index l[2] = {id(0, j + 1, 0), id(0, j, 0)};
      const Index r[2] = {id(ni - 1, j, 0), id(ni - 1, j + 1, 0)};
      b.add_boundary_face(imin, l);
      b.add_boundary_face(imax, r);
    }
    for (int i = 0; i < ni - 1; ++i) {
      const Index lo[2] = {id(i, 0, 0), id(i + 1, 0, 0)};
      const Index hi[2] = {id(i + 1, nj - 1, 0), id(i, nj - 1, 0)};
      b.add_boundary_face(jmin, lo);
      b.add_boundary_face(jmax, hi);
    }
    return b;
  }
  const Index p[6] = {b.patch_index("imin"), b.patch_index("imax"), b.patch_index("jmin"),
                      b.patch_index("jmax"), b.patch_index("kmin"), b.patch_index("kmax")};
  for (int k = 0; k < nk - 1; ++k)
    for (int j = 0; j < nj - 1; ++j) {
      const Index lo[4] = {id(0, j, k), id(0, j, k + 1), id(0, j + 1, k + 1), id(0, j + 1, k)};
      const int e = ni - 1;
      const Index hi[4] = {id(e, j, k), id(e, j + 1, k), id(e, j + 1, k + 1), id(e, j, k + 1)};
      b.add_boundary_face(p[0], lo);
      b.add_boundary_face(p[1], hi);
    }
  for (int k = 0; k < nk - 1; ++k)
    for (int i = 0; i < ni - 1; ++i) {
      const Index lo[4] = {id(i, 0, k), id(i + 1, 0, k), id(i + 1, 0, k + 1), id(i, 0, k + 1)};
      const int e = nj - 1;
      const Index hi[4] = {id(i, e, k), id(i, e, k + 1), id(i + 1, e, k + 1), id(i + 1, e, k)};
      b.add_boundary_face(p[2], lo);
      b.add_boundary_face(p[3], hi);
    }
  for (int j = 0; j < nj - 1; ++j)
    for (int i = 0; i < ni - 1; ++i) {
      const Index lo[4] = {id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)};
      const int e = nk - 1;
      const Index hi[4] = {id(i, j, e), id(i + 1, j, e), id(i + 1, j + 1, e), id(i, j + 1, e)};
      b.add_boundary_face(p[4], lo);
      b.add_boundary_face(p[5], hi);
    }
  return b;
}

ElementBlock structured_block(std::string name, int ni, int nj, int nk,
                              const std::function<Vec3(int, int, int)>& position) {
  std::vector<Vec3> points;
  if (ni > 0 && nj > 0 && nk > 0) points.reserve(static_cast<std::size_t>(ni) * nj * nk);
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) points.push_back(position(i, j, k));
  return structured_block(std::move(name), ni, nj, nk, std::move(points));
}

}  // namespace flapsim::cfd::mesh

namespace flapsim::cfd::mesh {

ElementBlock carved_box_block(std::string name, const Vec3& lo, const Vec3& hi,
                              const std::array<int, 3>& n, const Vec3& body_lo,
                              const Vec3& body_hi) {
  if (n[0] < 1 || n[1] < 1 || n[2] < 1 || !((hi - lo).array() > 0.0).all())
    throw MeshError(fmt::format("carved box '{}': needs positive extents and cell counts", name));
  const Vec3 h = (hi - lo).cwiseQuotient(Vec3(n[0], n[1], n[2]));
  ElementBlock b = structured_block(std::move(name), n[0] + 1, n[1] + 1, n[2] + 1,
                                    [&](int i, int j, int k) {
                                      return Vec3(lo.x() + h.x() * i, lo.y() + h.y() * j,
                                                  lo.z() + h.z() * k);
                                    });
  rename_patches(b, {"imin", "imax", "jmin", "jmax", "kmin", "kmax"}, "outer");
  // Cell (i, j, k) is number i + n0 (j + n1 k) in structured_block's order.
  keep_cells(b, [&](Index c) {
    const int i = c % n[0], j = (c / n[0]) % n[1], k = c / (n[0] * n[1]);
    const Vec3 x = lo + Vec3((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z());
    return !((x.array() > body_lo.array()).all() && (x.array() < body_hi.array()).all());
  }, "wall");
  return b;
}

}  // namespace flapsim::cfd::mesh
