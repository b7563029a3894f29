#include "flapsim/cfd/io/vtk_cells.hpp"

#include <algorithm>
#include <limits>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io::detail {

namespace {

using mesh::CellType;
using mesh::Index;

// VTK cell type ids (vtkCellType.h).
enum : std::int64_t {
  kVertex = 1, kPolyVertex = 2, kLine = 3, kPolyLine = 4, kTriangle = 5, kTriangleStrip = 6,
  kPolygon = 7, kPixel = 8, kQuad = 9, kTetra = 10, kVoxel = 11, kHexahedron = 12, kWedge = 13,
  kPyramid = 14, kPolyhedron = 42,
};

// Dimension of a VTK cell type: 0 vertices, 1 lines, 2 surface, 3 volume, -1 unsupported.
int vtk_dimension(std::int64_t t) {
  switch (t) {
    case kVertex: case kPolyVertex: return 0;
    case kLine: case kPolyLine: return 1;
    case kTriangle: case kPolygon: case kPixel: case kQuad: return 2;
    case kTetra: case kVoxel: case kHexahedron: case kWedge: case kPyramid: return 3;
    default: return -1;
  }
}

// Fixed point count of a type (0: any count with the given minimum).
int vtk_point_count(std::int64_t t) {
  switch (t) {
    case kVertex: return 1;
    case kLine: return 2;
    case kTriangle: return 3;
    case kPixel: case kQuad: case kTetra: return 4;
    case kPyramid: return 5;
    case kWedge: return 6;
    case kVoxel: case kHexahedron: return 8;
    default: return 0;
  }
}

}  // namespace

std::string vtk_type_name(std::int64_t type) {
  switch (type) {
    case kVertex: return "VTK_VERTEX";
    case kPolyVertex: return "VTK_POLY_VERTEX";
    case kLine: return "VTK_LINE";
    case kPolyLine: return "VTK_POLY_LINE";
    case kTriangle: return "VTK_TRIANGLE";
    case kTriangleStrip: return "VTK_TRIANGLE_STRIP";
    case kPolygon: return "VTK_POLYGON";
    case kPixel: return "VTK_PIXEL";
    case kQuad: return "VTK_QUAD";
    case kTetra: return "VTK_TETRA";
    case kVoxel: return "VTK_VOXEL";
    case kHexahedron: return "VTK_HEXAHEDRON";
    case kWedge: return "VTK_WEDGE";
    case kPyramid: return "VTK_PYRAMID";
    case kPolyhedron: return "VTK_POLYHEDRON";
    default: return "VTK cell type " + std::to_string(type);
  }
}

mesh::ElementBlock element_block_from_vtk(VtkCells cells, std::string name,
                                          const std::filesystem::path& file) {
  const std::size_t n_cells = cells.types.size();
  auto where = [&](std::size_t c) {
    if (c < cells.cell_lines.size()) return file.string() + ":" + std::to_string(cells.cell_lines[c]) + ": ";
    return file.string() + ": cell " + std::to_string(c) + ": ";
  };
  if (cells.offsets.size() != n_cells + 1)
    throw IoError(file.string() + ": " + std::to_string(cells.offsets.size() - 1) +
                  " cells in the connectivity but " + std::to_string(n_cells) + " cell types");
  if (cells.points.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw IoError(file.string() + ": too many points");
  if (!cells.patch_ids.empty() && cells.patch_ids.size() != n_cells)
    throw IoError(file.string() + ": patch array has " + std::to_string(cells.patch_ids.size()) +
                  " values for " + std::to_string(n_cells) + " cells");
  const auto n_points = static_cast<std::int64_t>(cells.points.size());

  // Check every cell first, so that the block is built from valid data only.
  int dimension = 0;
  for (std::size_t c = 0; c < n_cells; ++c) {
    const std::int64_t t = cells.types[c];
    const int d = vtk_dimension(t);
    if (t == kPolyhedron)
      throw IoError(where(c) + "VTK_POLYHEDRON cells are not supported by this reader (the "
                    "element form has no faces of its own); use a face-based format");
    if (d < 0) {
      const bool high_order = t >= 21 && t != kPolyhedron;
      throw IoError(where(c) + vtk_type_name(t) +
                    (high_order ? " (higher-order cell) is not supported: linear cells only"
                                : " is not supported"));
    }
    const std::int64_t b = cells.offsets[c], e = cells.offsets[c + 1];
    if (b < 0 || e < b || e > static_cast<std::int64_t>(cells.connectivity.size()))
      throw IoError(where(c) + "cell offsets out of order or beyond the connectivity");
    const std::int64_t count = e - b;
    const int expected = vtk_point_count(t);
    if (expected > 0 && count != expected)
      throw IoError(where(c) + "expected " + std::to_string(expected) + " point indices for " +
                    vtk_type_name(t) + ", found " + std::to_string(count));
    if (t == kPolygon && count < 3)
      throw IoError(where(c) + "VTK_POLYGON with " + std::to_string(count) + " points");
    if ((t == kPolyLine && count < 2) || (t == kPolyVertex && count < 1))
      throw IoError(where(c) + vtk_type_name(t) + " with " + std::to_string(count) + " points");
    for (std::int64_t k = b; k < e; ++k)
      if (cells.connectivity[static_cast<std::size_t>(k)] < 0 ||
          cells.connectivity[static_cast<std::size_t>(k)] >= n_points)
        throw IoError(where(c) + "point index " +
                      std::to_string(cells.connectivity[static_cast<std::size_t>(k)]) +
                      " outside 0.." + std::to_string(n_points - 1));
    dimension = std::max(dimension, d);
  }
  if (dimension < 2) throw IoError(file.string() + ": no 2D or 3D cells");

  mesh::ElementBlock block;
  block.name = std::move(name);
  block.dimension = dimension;
  block.points = std::move(cells.points);
  Index default_patch = -1;
  std::vector<Index> nodes;
  for (std::size_t c = 0; c < n_cells; ++c) {
    const std::int64_t t = cells.types[c];
    const int d = vtk_dimension(t);
    nodes.clear();
    for (std::int64_t k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
      nodes.push_back(static_cast<Index>(cells.connectivity[static_cast<std::size_t>(k)]));
    // Pixels and voxels number their points lexicographically, not around the face.
    if (t == kPixel || t == kVoxel) std::swap(nodes[2], nodes[3]);
    if (t == kVoxel) std::swap(nodes[6], nodes[7]);
    if (d == dimension) {
      CellType type = CellType::polygon;
      switch (t) {
        case kTriangle: type = CellType::triangle; break;
        case kPixel: case kQuad: type = CellType::quad; break;
        case kPolygon: type = CellType::polygon; break;
        case kTetra: type = CellType::tetra; break;
        case kVoxel: case kHexahedron: type = CellType::hexa; break;
        case kWedge: type = CellType::prism; break;
        case kPyramid: type = CellType::pyramid; break;
        default: break;
      }
      block.add_cell(type, nodes);
    } else if (d == dimension - 1 && t != kPolyLine) {
      Index patch;
      if (!cells.patch_ids.empty()) {
        patch = block.patch_index("patch_" + std::to_string(cells.patch_ids[c]));
      } else {
        if (default_patch < 0) default_patch = block.patch_index("vtk_boundary");
        patch = default_patch;
      }
      block.add_boundary_face(patch, nodes);
    }
    // Vertices, poly-lines and (in 3D) lines carry no cells or boundary faces: dropped.
  }
  return block;
}

VtkCellArrays vtk_cell_arrays(const mesh::Mesh& mesh) {
  VtkCellArrays a;
  const Index n = mesh.n_cells();
  a.offsets.reserve(static_cast<std::size_t>(n));
  a.types.reserve(static_cast<std::size_t>(n));
  for (Index c = 0; c < n; ++c) {
    const CellType t = mesh.cell_type(c);
    for (const Index v : mesh.cell_nodes(c)) a.connectivity.push_back(v);
    a.offsets.push_back(static_cast<std::int64_t>(a.connectivity.size()));
    a.types.push_back(static_cast<std::uint8_t>(mesh::vtk_cell_type(t)));
    if (t == CellType::polyhedron) a.has_polyhedra = true;
  }
  if (!a.has_polyhedra) return a;
  a.faceoffsets.assign(static_cast<std::size_t>(n), -1);
  for (Index c = 0; c < n; ++c) {
    if (mesh.cell_type(c) != CellType::polyhedron) continue;
    const auto faces = mesh.cell_faces(c);
    a.faces.push_back(static_cast<std::int64_t>(faces.size()));
    for (const Index f : faces) {
      const auto fn = mesh.face_nodes(f);
      a.faces.push_back(static_cast<std::int64_t>(fn.size()));
      // Mesh faces point out of their owner; VTK wants each face out of this cell.
      if (mesh.face_owner(f) == c)
        for (const Index v : fn) a.faces.push_back(v);
      else
        for (auto it = fn.rbegin(); it != fn.rend(); ++it) a.faces.push_back(*it);
    }
    a.faceoffsets[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(a.faces.size());
  }
  return a;
}

}  // namespace flapsim::cfd::io::detail
