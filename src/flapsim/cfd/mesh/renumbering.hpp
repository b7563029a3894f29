#pragma once
/// @file
/// Breadth-first cell renumbering (Table 4.1, spec/cfd.md §5.4): neighbours get close indices,
/// which narrows the FV matrix and gives the donor walks and the agglomeration good starts.

#include <vector>

#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::mesh {

/// New index of every cell (new_index[old]) from a breadth-first traversal of the face graph
/// starting at `seed`: the seed gets 0, then level by level each cell of the current level
/// (in new-index order) numbers its unnumbered neighbours in face order. Disconnected parts
/// restart from their lowest-numbered unnumbered cell (not in the dissertation: Table 4.1 stops
/// when the front is empty).
std::vector<Index> breadth_first_order(const Mesh& mesh, Index seed);

/// Cell nearest a point (by centroid): a seed "at the centre" or "at a corner" for Table 4.1.
Index nearest_cell(const Mesh& mesh, const Vec3& point);

/// Half-bandwidth of the cell-to-cell matrix: max |owner - neighbour| over interior faces.
Index matrix_bandwidth(const Mesh& mesh);

}  // namespace flapsim::cfd::mesh
