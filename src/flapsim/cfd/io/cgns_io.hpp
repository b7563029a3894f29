#pragma once
/// @file
/// CGNS files (the HDF5-backed CGNS 3.4 library): reading every zone of base 1 into element
/// blocks, and writing face-based meshes with optional cell-centred fields.

#include <filesystem>
#include <span>
#include <vector>

#include "flapsim/cfd/io/cell_field.hpp"
#include "flapsim/cfd/mesh/element_block.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::io {

/// Reads every zone of the first base, one block per zone (named after the zone), in the order
/// the CGNS library lists them (by name for HDF5 files, not the order they were written).
///
/// Unstructured zones: element sections TRI_3, QUAD_4, TETRA_4, PYRA_5, PENTA_6, HEXA_8 and
/// MIXED of these (plus BAR_2 faces in 2D; NODE sections are skipped). Cells are the elements of
/// the base's cell dimension; boundary faces are the elements one dimension lower. Each BC_t of
/// the ZoneBC becomes a patch named after the BC: element sets (ElementRange/ElementList, or a
/// PointRange/PointList at FaceCenter/EdgeCenter) select boundary elements; vertex sets (at
/// Vertex) select the boundary elements, or failing those the cells' boundary faces, whose nodes
/// all lie in the set. Boundary elements no BC claims form a patch named after their section.
///
/// Structured zones become quads/hexes (mesh::structured_block) with patches imin .. kmax;
/// faces that a BC's PointRange/PointList covers (at Vertex or a face centre) go to a patch named
/// after the BC. Zone-to-zone connectivity is not read (those faces keep imin .. kmax).
///
/// Throws IoError naming the file for a missing, unreadable or malformed file and for
/// unsupported content (higher-order or polyhedral elements, cylindrical coordinates).
std::vector<mesh::ElementBlock> read_cgns(const std::filesystem::path& path);

/// Writes one unstructured zone per mesh (named after it, "block_<i>" if empty or repeated) in
/// one base: coordinates, one element section per cell type, one boundary element section per
/// patch with a BC_t of the patch's name (FamilySpecified, Family_t of the same name), and, if
/// `fields` is not empty, a FlowSolution at CellCenter. Each field holds components x (total
/// cells of all blocks) values, blocks in order; a 3-component field is written as nameX, nameY,
/// nameZ, any other multi-component one as name_0, name_1, .... All meshes must have the same
/// dimension. Throws IoError if the file cannot be written, for polygon/polyhedron cells or
/// faces of more than 4 nodes, or for fields that do not fit (before the file is opened).
void write_cgns(const std::filesystem::path& path, std::span<const mesh::Mesh* const> blocks,
                std::span<const CellField> fields = {});

}  // namespace flapsim::cfd::io
