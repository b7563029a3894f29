#pragma once
/// @file
/// Hole cutting: the cells of a parent block covered by a child block, deeper than the
/// transition width d0 inside the child's outer boundary b_out, are hidden (spec/cfd.md §2,
/// §5.3, §5.5). Three methods that should agree up to one cell layer:
///  - distance: every parent cell against every b_out face (§5.3, cost N_A x N_bout);
///  - box_pruned: the same for the parent cells inside b_out's bounding box only;
///  - search: Table 4.2 — push b_out face centroids inward by d0, locate their hosts (a closed
///    "red" layer) and flood-fill the enclosed region from a seed (cost ~ N_bout + N_hidden).

#include <string>
#include <vector>

#include "flapsim/cfd/overset/cell_status.hpp"
#include "flapsim/cfd/overset/donor_search.hpp"

namespace flapsim::cfd::overset {

enum class HoleCutMethod { distance, box_pruned, search };

/// Parses "distance" | "box-pruned" | "search" (ConfigError naming `key` otherwise).
HoleCutMethod parse_hole_cut_method(const std::string& text, const std::string& key);
std::string hole_cut_method_name(HoleCutMethod m);

/// What the child block cuts with.
struct CutSpec {
  std::string outer_patch = "outer";  ///< b_out
  std::string wall_patch;             ///< b_in (seed of the flood fill), "" if the block is solid
  double transition_width = 0.0;      ///< d0 [m]
  /// Sample points per b_out face edge for the search method: 0 = face centroids only
  /// (Table 4.2 step 1), n >= 2 = n per edge on every face, -1 = automatic (samples at half a
  /// parent cell where b_out is coarser than that, §5.5). 1 is the same as 0.
  int auxiliary_points = -1;
};

/// Cells of the parent to hide, and what the search method found on its way.
struct CutResult {
  std::vector<Index> hidden;      ///< parent cells, ascending
  std::vector<Index> point_hosts; ///< search: host of each pushed point (warm start next time)
  std::vector<Index> point_faces; ///< search: child b_out face of each pushed point
  Index seed = -1;                ///< search: flood-fill seed in the parent
  long points = 0;                ///< search: number of pushed points
};

/// Cuts `parent` by `child` with the given method. `previous_hosts` (may be empty) are the
/// point hosts of the last assembly of a moving child: walks start from them. Throws MeshError
/// when the cut fails: b_out missing or leaving the parent, no seed, or a flood fill that leaks
/// to the parent's boundary (the message names the blocks and the location).
CutResult cut_hole(HoleCutMethod method, const Mesh& parent, const CellLocator& parent_locator,
                   const Mesh& child, const CutSpec& spec,
                   const std::vector<Index>& previous_hosts = {});

/// Signed depth of point x inside b_out along the normal of its nearest b_out face centroid
/// (positive inside): the distance-based test of §5.3, exposed for the tests.
double depth_inside(const Mesh& child, Index outer_patch, const Vec3& x);

}  // namespace flapsim::cfd::overset
