#pragma once
/// @file
/// A cell-centred field handed to the mesh writers (VTK, VTU, Tecplot).

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {

/// Values per cell, interleaved by component: values[c * components + k].
struct CellField {
  std::string name;
  int components = 1;
  std::vector<double> values;  ///< size components * n_cells
};

/// Throws IoError naming the file and the field if a field's size or component count does not
/// fit `n_cells` (checked before a writer opens its file, so a bad call leaves no partial file).
inline void check_cell_fields(const std::filesystem::path& file, std::span<const CellField> fields,
                              long long n_cells) {
  for (const CellField& f : fields) {
    if (f.name.empty())
      throw IoError(file.string() + ": a cell field has an empty name");
    if (f.components < 1)
      throw IoError(file.string() + ": cell field '" + f.name + "' has " +
                    std::to_string(f.components) + " components");
    const long long expected = static_cast<long long>(f.components) * n_cells;
    if (static_cast<long long>(f.values.size()) != expected)
      throw IoError(file.string() + ": cell field '" + f.name + "' has " +
                    std::to_string(f.values.size()) + " values, expected " +
                    std::to_string(expected) + " (" + std::to_string(f.components) +
                    " components x " + std::to_string(n_cells) + " cells)");
  }
}

}  // namespace flapsim::cfd::io
