#include "flapsim/cfd/io/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include <fmt/format.h>

#include "flapsim/cfd/io/cgns_io.hpp"
#include "flapsim/cfd/io/fluent_reader.hpp"
#include "flapsim/cfd/io/gmsh_reader.hpp"
#include "flapsim/cfd/io/plot3d_reader.hpp"
#include "flapsim/cfd/io/tecplot_writer.hpp"
#include "flapsim/cfd/io/vtk_legacy.hpp"
#include "flapsim/cfd/io/vtu.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {

namespace fs = std::filesystem;

namespace {

std::string extension(const fs::path& file) {
  std::string e = file.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// A Fluent mesh starts with "(" (a section); a gmsh mesh with "$MeshFormat".
bool is_fluent(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open mesh file", file.string()));
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) break;
  return c == '(';
}

// Builds a mesh and names the block after the file when the reader gave no name; MeshError
// (bad connectivity) becomes a message that names the file.
mesh::Mesh build(const fs::path& file, const mesh::ElementBlock& block) {
  try {
    mesh::Mesh m = mesh::Mesh::from_elements(block);
    if (m.name().empty()) m.set_name(file.stem().string());
    return m;
  } catch (const MeshError& e) {
    throw MeshError(fmt::format("{}: {}", file.string(), e.what()));
  }
}

}  // namespace

std::string readable_mesh_extensions() { return ".msh (gmsh or Fluent ASCII), .cgns, .xyz/.x/.p3d/.xy (Plot3D), .vtk, .vtu"; }

std::vector<mesh::Mesh> read_mesh_file(const fs::path& file) {
  const std::string ext = extension(file);
  std::vector<mesh::Mesh> out;
  if (ext == ".msh") {
    if (is_fluent(file)) {
      try {
        out.push_back(mesh::Mesh::from_faces(read_fluent_msh(file)));
      } catch (const MeshError& e) {
        throw MeshError(fmt::format("{}: {}", file.string(), e.what()));
      }
      if (out.back().name().empty()) out.back().set_name(file.stem().string());
    } else {
      out.push_back(build(file, read_gmsh(file)));
    }
  } else if (ext == ".cgns") {
    for (const auto& b : read_cgns(file)) out.push_back(build(file, b));
  } else if (ext == ".xyz" || ext == ".x" || ext == ".p3d" || ext == ".xy") {
    for (const auto& b : read_plot3d(file)) out.push_back(build(file, b));
  } else if (ext == ".vtk") {
    out.push_back(build(file, read_vtk_legacy(file)));
  } else if (ext == ".vtu") {
    out.push_back(build(file, read_vtu(file)));
  } else {
    throw IoError(fmt::format("{}: unknown mesh file extension '{}' (readable: {})", file.string(),
                              ext, readable_mesh_extensions()));
  }
  return out;
}

std::vector<fs::path> write_mesh_file(const fs::path& file, std::span<const mesh::Mesh* const> blocks,
                                      std::span<const std::vector<CellField>> fields) {
  const std::string ext = extension(file);
  if (!fields.empty() && fields.size() != blocks.size())
    throw IoError(fmt::format("{}: {} field sets for {} blocks", file.string(), fields.size(), blocks.size()));
  static const std::vector<CellField> none;
  auto fields_of = [&](std::size_t b) -> const std::vector<CellField>& { return fields.empty() ? none : fields[b]; };
  std::vector<fs::path> written;
  if (ext == ".cgns") {
    // One file, fields concatenated over the blocks (write_cgns' layout).
    std::vector<CellField> joined;
    if (!fields.empty())
      for (std::size_t k = 0; k < fields[0].size(); ++k) {
        CellField f{fields[0][k].name, fields[0][k].components, {}};
        for (std::size_t b = 0; b < blocks.size(); ++b)
          f.values.insert(f.values.end(), fields[b][k].values.begin(), fields[b][k].values.end());
        joined.push_back(std::move(f));
      }
    write_cgns(file, blocks, joined);
    written.push_back(file);
    return written;
  }
  if (ext != ".vtu" && ext != ".vtk" && ext != ".dat" && ext != ".tec" && ext != ".msh")
    throw IoError(fmt::format("{}: unknown output extension '{}' (.vtu, .vtk, .cgns, .dat/.tec, "
                              ".msh)", file.string(), ext));
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    fs::path target = file;
    if (blocks.size() > 1) {
      std::string name = blocks[b]->name().empty() ? fmt::format("block{}", b) : blocks[b]->name();
      std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_'; }, '_');
      target = file.parent_path() / (file.stem().string() + "_" + name + ext);
    }
    if (ext == ".vtu") write_vtu(target, *blocks[b], fields_of(b));
    else if (ext == ".vtk") write_vtk_legacy(target, *blocks[b], fields_of(b));
    else if (ext == ".msh") write_gmsh(target, *blocks[b]);
    else write_tecplot(target, *blocks[b], fields_of(b));
    written.push_back(target);
  }
  return written;
}

}  // namespace flapsim::cfd::io
