#pragma once
/// @file
/// Overset cell status (spec/cfd.md §2; the codes of the author's public code).

#include <cstdint>
#include <string_view>

namespace flapsim::cfd::overset {

/// Role of a cell in the overset assembly. The numeric codes are written to the output files.
enum class CellStatus : std::uint8_t {
  hidden = 0,  ///< hole: removed from the flow computation
  active = 1,  ///< regular cell
  fringe = 2,  ///< interpolation cell: its value comes from donors in another block
};

constexpr std::string_view status_name(CellStatus s) {
  switch (s) {
    case CellStatus::hidden: return "hidden";
    case CellStatus::active: return "active";
    case CellStatus::fringe: return "fringe";
  }
  return "unknown";
}

}  // namespace flapsim::cfd::overset
