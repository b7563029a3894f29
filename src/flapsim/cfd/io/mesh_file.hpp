#pragma once
/// @file
/// Mesh files by extension: one entry point for the CLI and the case files.
///   read:  .msh (gmsh 2.2/4.x or Fluent ASCII, told apart by content), .cgns, .xyz/.x/.p3d/.xy
///          (Plot3D), .vtk (legacy), .vtu
///   write: .vtu, .vtk, .cgns, .dat/.tec (Tecplot ASCII), .msh (gmsh 4.1)

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "flapsim/cfd/io/cell_field.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::io {

/// The blocks a file describes, as element blocks where the format is element-based, or built
/// meshes for face-based formats. Throws IoError for an unknown extension.
std::vector<mesh::Mesh> read_mesh_file(const std::filesystem::path& file);

/// Writes blocks with optional cell fields (per block). Formats that hold one block (.vtu,
/// .vtk, .dat, .msh) get one file per block when there are several: `stem_<block>.ext`.
/// Returns the files written. Throws IoError for an unknown extension.
std::vector<std::filesystem::path> write_mesh_file(
    const std::filesystem::path& file, std::span<const mesh::Mesh* const> blocks,
    std::span<const std::vector<CellField>> fields = {});

/// Extensions read_mesh_file accepts, for messages and --help.
std::string readable_mesh_extensions();

}  // namespace flapsim::cfd::io
