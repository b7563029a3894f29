#include "flapsim/cfd/io/tecplot_writer.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "flapsim/cfd/io/text_cursor.hpp"

namespace flapsim::cfd::io {

namespace {

using mesh::CellType;
using mesh::Index;

// Tecplot's node lists per cell: the standard collapsed forms of the smaller shapes.
int brick_nodes(CellType t, std::span<const Index> n, Index (&out)[8]) {
  switch (t) {
    case CellType::hexa:
      for (int k = 0; k < 8; ++k) out[k] = n[static_cast<std::size_t>(k)];
      return 8;
    case CellType::tetra: {  // base 0 1 2 2, apex 3 3 3 3
      const Index m[8] = {n[0], n[1], n[2], n[2], n[3], n[3], n[3], n[3]};
      std::copy(m, m + 8, out);
      return 8;
    }
    case CellType::prism: {  // triangles 0 1 2 2 and 3 4 5 5
      const Index m[8] = {n[0], n[1], n[2], n[2], n[3], n[4], n[5], n[5]};
      std::copy(m, m + 8, out);
      return 8;
    }
    case CellType::pyramid: {  // base 0 1 2 3, apex 4 4 4 4
      const Index m[8] = {n[0], n[1], n[2], n[3], n[4], n[4], n[4], n[4]};
      std::copy(m, m + 8, out);
      return 8;
    }
    case CellType::quad:
      for (int k = 0; k < 4; ++k) out[k] = n[static_cast<std::size_t>(k)];
      return 4;
    case CellType::triangle: {
      const Index m[4] = {n[0], n[1], n[2], n[2]};
      std::copy(m, m + 4, out);
      return 4;
    }
    case CellType::polygon:
    case CellType::polyhedron: return 0;
  }
  return 0;
}

std::string quoted(const std::string& s) {
  std::string out(1, '"');
  for (const char ch : s) out += ch == '"' ? '\'' : ch;  // Tecplot has no escape for quotes
  out += '"';
  return out;
}

// Tecplot ASCII lines must stay short: values go a few to a line.
void append_values(std::string& out, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    detail::append_number(out, v[i]);
    out += (i + 1) % 8 == 0 || i + 1 == v.size() ? '\n' : ' ';
  }
}

}  // namespace

void write_tecplot(const std::filesystem::path& file, const mesh::Mesh& mesh,
                   std::span<const CellField> fields) {
  check_cell_fields(file, fields, mesh.n_cells());
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const CellType t = mesh.cell_type(c);
    if (t == CellType::polygon || t == CellType::polyhedron)
      throw IoError(file.string() +
                    ": Tecplot writer: polyhedral cells are not supported, write .vtu (cell " +
                    std::to_string(c) + " is a " + std::string(mesh::cell_type_name(t)) + ")");
  }
  const bool is_3d = mesh.dimension() == 3;
  std::vector<std::string> names = {"X", "Y"};
  if (is_3d) names.push_back("Z");
  const std::size_t n_coord = names.size();
  for (const CellField& f : fields) {
    for (int k = 0; k < f.components; ++k) {
      // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on the chained operator+.
      std::string name = f.name;
      if (f.components == 3) {
        name += '_';
        name += "xyz"[k];
      } else if (f.components > 1) {
        name += '_';
        name += std::to_string(k);
      }
      names.push_back(std::move(name));
    }
  }
  std::string out = "TITLE = ";
  out += quoted("flapsim mesh " + mesh.name());
  out += "\nVARIABLES =";
  for (const std::string& n : names) {
    out += ' ';
    out += quoted(n);
  }
  out += "\nZONE T=";
  out += quoted(mesh.name().empty() ? "mesh" : mesh.name());
  out += ", NODES=";
  out += std::to_string(mesh.n_points());
  out += ", ELEMENTS=";
  out += std::to_string(mesh.n_cells());
  out += ", DATAPACKING=BLOCK, ZONETYPE=";
  out += is_3d ? "FEBRICK" : "FEQUADRILATERAL";
  if (names.size() > n_coord) {
    out += ", VARLOCATION=([";
    out += std::to_string(n_coord + 1);
    out += '-';
    out += std::to_string(names.size());
    out += "]=CELLCENTERED)";
  }
  out += "\n";
  std::vector<double> v(mesh.points().size());
  for (std::size_t k = 0; k < n_coord; ++k) {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = mesh.points()[i][static_cast<Eigen::Index>(k)];
    append_values(out, v);
  }
  v.resize(static_cast<std::size_t>(mesh.n_cells()));
  for (const CellField& f : fields)
    for (int k = 0; k < f.components; ++k) {
      for (std::size_t c = 0; c < v.size(); ++c)
        v[c] = f.values[c * static_cast<std::size_t>(f.components) + static_cast<std::size_t>(k)];
      append_values(out, v);
    }
  // Connectivity, 1-based.
  Index nodes[8];
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const int n = brick_nodes(mesh.cell_type(c), mesh.cell_nodes(c), nodes);
    for (int k = 0; k < n; ++k) {
      detail::append_number(out, static_cast<long long>(nodes[k]) + 1);
      out += k + 1 == n ? '\n' : ' ';
    }
  }
  detail::write_file_bytes(file, out);
}

}  // namespace flapsim::cfd::io
