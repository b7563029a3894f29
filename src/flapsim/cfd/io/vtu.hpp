#pragma once
/// @file
/// VTK XML unstructured grids (.vtu): reader to the element form, writer of a mesh with cell
/// fields, and the ParaView collection (.pvd) that strings .vtu files into a time series.

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "flapsim/cfd/io/cell_field.hpp"
#include "flapsim/cfd/mesh/element_block.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::io {

/// Reads a .vtu file (all Pieces, concatenated): DataArrays in format "ascii" or "binary"
/// (base64, uncompressed, header_type UInt32 or UInt64, either byte order) of any VTK numeric
/// type. Cells are treated as by read_vtk_legacy (lower-dimension cells are boundary faces,
/// patches from a CellData array "patch" or "gmsh:physical"). Throws IoError naming the file
/// and the element for malformed XML or data, compressed files, appended data and polyhedra.
mesh::ElementBlock read_vtu(const std::filesystem::path& file);

/// Writes the mesh with its cell fields as a .vtu, every DataArray base64 binary with a UInt64
/// header. Polyhedra are VTK_POLYHEDRON (42) with faces/faceoffsets arrays, polygons
/// VTK_POLYGON (7). Throws IoError for a field of the wrong size or an unwritable file.
void write_vtu(const std::filesystem::path& file, const mesh::Mesh& mesh,
               std::span<const CellField> fields = {});

/// A ParaView collection file listing one .vtu per time. Every add() rewrites the whole file
/// (to a temporary, then renamed over it), so the .pvd is valid whenever a run stops.
class PvdWriter {
 public:
  /// Writes an empty collection to `pvd_file`; throws IoError if it cannot.
  explicit PvdWriter(std::filesystem::path pvd_file);
  /// Appends a data set at `time`; `vtu_file_relative` is written as given (relative to the
  /// .pvd's folder). Throws IoError if the file cannot be rewritten.
  void add(double time, const std::filesystem::path& vtu_file_relative);
  const std::filesystem::path& path() const { return path_; }

 private:
  void rewrite() const;

  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace flapsim::cfd::io
