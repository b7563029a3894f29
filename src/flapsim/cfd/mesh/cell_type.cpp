#include "flapsim/cfd/mesh/cell_type.hpp"

#include <algorithm>

namespace flapsim::cfd::mesh {

int cell_node_count(CellType t) {
  switch (t) {
    case CellType::triangle: return 3;
    case CellType::quad: return 4;
    case CellType::tetra: return 4;
    case CellType::hexa: return 8;
    case CellType::prism: return 6;
    case CellType::pyramid: return 5;
    case CellType::polygon:
    case CellType::polyhedron: return 0;
  }
  return 0;
}

std::string_view cell_type_name(CellType t) {
  switch (t) {
    case CellType::triangle: return "triangle";
    case CellType::quad: return "quad";
    case CellType::polygon: return "polygon";
    case CellType::tetra: return "tetra";
    case CellType::hexa: return "hexa";
    case CellType::prism: return "prism";
    case CellType::pyramid: return "pyramid";
    case CellType::polyhedron: return "polyhedron";
  }
  return "unknown";
}

int vtk_cell_type(CellType t) {
  switch (t) {
    case CellType::triangle: return 5;
    case CellType::quad: return 9;
    case CellType::polygon: return 7;
    case CellType::tetra: return 10;
    case CellType::hexa: return 12;
    case CellType::prism: return 13;
    case CellType::pyramid: return 14;
    case CellType::polyhedron: return 42;
  }
  return 0;
}

namespace {
template <std::size_t N>
int copy_faces(const std::int8_t (&table)[N][4], std::int8_t (&faces)[6][4]) {
  for (std::size_t f = 0; f < N; ++f) std::copy(table[f], table[f] + 4, faces[f]);
  return static_cast<int>(N);
}
}  // namespace

int local_faces(CellType t, std::int8_t (&faces)[6][4]) {
  // VTK node orderings (vtkCellType.h documentation figures).
  static constexpr std::int8_t tri[3][4] = {{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 0, -1, -1}};
  static constexpr std::int8_t quad[4][4] = {
      {0, 1, -1, -1}, {1, 2, -1, -1}, {2, 3, -1, -1}, {3, 0, -1, -1}};
  static constexpr std::int8_t tet[4][4] = {
      {0, 2, 1, -1}, {0, 1, 3, -1}, {1, 2, 3, -1}, {0, 3, 2, -1}};
  static constexpr std::int8_t hex[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                            {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  static constexpr std::int8_t prism[5][4] = {
      {0, 1, 2, -1}, {3, 5, 4, -1}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
  static constexpr std::int8_t pyramid[5][4] = {
      {0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
  switch (t) {
    case CellType::triangle: return copy_faces(tri, faces);
    case CellType::quad: return copy_faces(quad, faces);
    case CellType::tetra: return copy_faces(tet, faces);
    case CellType::hexa: return copy_faces(hex, faces);
    case CellType::prism: return copy_faces(prism, faces);
    case CellType::pyramid: return copy_faces(pyramid, faces);
    case CellType::polygon:
    case CellType::polyhedron: return 0;
  }
  return 0;
}

}  // namespace flapsim::cfd::mesh
