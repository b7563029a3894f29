#include "flapsim/cfd/io/cgns_io.hpp"

#include <cgnslib.h>

#include <algorithm>
#include <array>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "flapsim/cfd/mesh/structured.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {
namespace {

using mesh::CellType;
using mesh::ElementBlock;
using mesh::Index;
using mesh::Vec3;

// The CGNS library keeps global state (open-file table, last error): one user at a time.
std::mutex& cgns_mutex() {
  static std::mutex m;
  return m;
}

// Error context for one file: every cg_* call is checked and a failure becomes an IoError with
// CGNS's own message.
class CgnsFile {
 public:
  CgnsFile(const std::filesystem::path& path, int mode, const char* verb)
      : context_(std::string(verb) + " '" + path.string() + "'") {
    if (cg_open(path.string().c_str(), mode, &fn_) != CG_OK) {
      fn_ = -1;
      fail_cgns("cg_open");
    }
  }
  ~CgnsFile() {
    if (fn_ >= 0) cg_close(fn_);
  }
  CgnsFile(const CgnsFile&) = delete;
  CgnsFile& operator=(const CgnsFile&) = delete;

  int fn() const { return fn_; }
  /// Throws IoError with CGNS's message if `status` is not CG_OK.
  void check(int status, const char* call) const {
    if (status != CG_OK) fail_cgns(call);
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw IoError(context_ + ": " + reason);
  }
  /// Closes the file, checking the result (the HDF5 data is flushed here).
  void close() {
    const int fn = fn_;
    fn_ = -1;
    check(cg_close(fn), "cg_close");
  }

 private:
  [[noreturn]] void fail_cgns(const char* call) const {
    const char* message = cg_get_error();
    fail(std::string(call) + " failed: " + (message && *message ? message : "unknown CGNS error"));
  }
  std::string context_;
  int fn_ = -1;
};

// Dimension of a supported linear element type, 0 for NODE, -1 if unsupported.
int element_dimension(CGNS_ENUMT(ElementType_t) type) {
  switch (type) {
    case CGNS_ENUMV(NODE): return 0;
    case CGNS_ENUMV(BAR_2): return 1;
    case CGNS_ENUMV(TRI_3):
    case CGNS_ENUMV(QUAD_4): return 2;
    case CGNS_ENUMV(TETRA_4):
    case CGNS_ENUMV(PYRA_5):
    case CGNS_ENUMV(PENTA_6):
    case CGNS_ENUMV(HEXA_8): return 3;
    default: return -1;
  }
}

// CGNS's linear cells have VTK's node order (PENTA_6: triangles 1-2-3 and 4-5-6 with edges 1-4,
// 2-5, 3-6; PYRA_5: base 1-2-3-4, apex 5), so nodes are copied as they are (minus one).
std::optional<CellType> cell_type_of(CGNS_ENUMT(ElementType_t) type) {
  switch (type) {
    case CGNS_ENUMV(TRI_3): return CellType::triangle;
    case CGNS_ENUMV(QUAD_4): return CellType::quad;
    case CGNS_ENUMV(TETRA_4): return CellType::tetra;
    case CGNS_ENUMV(PYRA_5): return CellType::pyramid;
    case CGNS_ENUMV(PENTA_6): return CellType::prism;
    case CGNS_ENUMV(HEXA_8): return CellType::hexa;
    default: return std::nullopt;
  }
}

CGNS_ENUMT(ElementType_t) cgns_type_of(CellType t) {
  switch (t) {
    case CellType::triangle: return CGNS_ENUMV(TRI_3);
    case CellType::quad: return CGNS_ENUMV(QUAD_4);
    case CellType::tetra: return CGNS_ENUMV(TETRA_4);
    case CellType::pyramid: return CGNS_ENUMV(PYRA_5);
    case CellType::prism: return CGNS_ENUMV(PENTA_6);
    case CellType::hexa: return CGNS_ENUMV(HEXA_8);
    default: return CGNS_ENUMV(ElementTypeNull);
  }
}

bool is_higher_order(CGNS_ENUMT(ElementType_t) type) {
  switch (type) {
    case CGNS_ENUMV(BAR_3): case CGNS_ENUMV(TRI_6): case CGNS_ENUMV(QUAD_8):
    case CGNS_ENUMV(QUAD_9): case CGNS_ENUMV(TETRA_10): case CGNS_ENUMV(PYRA_14):
    case CGNS_ENUMV(PENTA_15): case CGNS_ENUMV(PENTA_18): case CGNS_ENUMV(HEXA_20):
    case CGNS_ENUMV(HEXA_27): case CGNS_ENUMV(PYRA_13):
      return true;
    default: return type > CGNS_ENUMV(MIXED) && type != CGNS_ENUMV(NGON_n) &&
                    type != CGNS_ENUMV(NFACE_n);
  }
}

// Points of a zone from its CoordinateX/Y/Z arrays (a missing Z is z = 0). `rmax` is the
// vertex range (all ones below the index dimension).
std::vector<Vec3> read_coordinates(const CgnsFile& f, int B, int Z, const cgsize_t* rmax,
                                   std::size_t n_points) {
  int n_coords = 0;
  f.check(cg_ncoords(f.fn(), B, Z, &n_coords), "cg_ncoords");
  std::set<std::string> names;
  for (int c = 1; c <= n_coords; ++c) {
    char name[33] = {};
    CGNS_ENUMT(DataType_t) type;
    f.check(cg_coord_info(f.fn(), B, Z, c, &type, name), "cg_coord_info");
    names.insert(name);
  }
  if (!names.count("CoordinateX") || !names.count("CoordinateY"))
    f.fail("zone " + std::to_string(Z) +
           " has no CoordinateX/CoordinateY (only Cartesian coordinates are supported)");
  std::vector<Vec3> points(n_points, Vec3::Zero());
  std::vector<double> values(n_points);
  const cgsize_t rmin[3] = {1, 1, 1};
  const char* axes[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int k = 0; k < 3; ++k) {
    if (!names.count(axes[k])) continue;
    f.check(cg_coord_read(f.fn(), B, Z, axes[k], CGNS_ENUMV(RealDouble), rmin, rmax,
                          values.data()),
            "cg_coord_read");
    for (std::size_t i = 0; i < n_points; ++i) points[i][k] = values[i];
  }
  return points;
}

// One BC's point set as read from the file.
struct BcSet {
  std::string name;
  CGNS_ENUMT(PointSetType_t) type;
  CGNS_ENUMT(GridLocation_t) location;
  std::vector<cgsize_t> points;
};

std::vector<BcSet> read_bcs(const CgnsFile& f, int B, int Z, int index_dim) {
  int n_bc = 0;
  f.check(cg_nbocos(f.fn(), B, Z, &n_bc), "cg_nbocos");
  std::vector<BcSet> bcs;
  for (int bc = 1; bc <= n_bc; ++bc) {
    char name[33] = {};
    CGNS_ENUMT(BCType_t) bc_type;
    CGNS_ENUMT(PointSetType_t) set_type;
    cgsize_t n_points = 0, normal_size = 0;
    int normal_index[3] = {0, 0, 0}, n_dataset = 0;
    CGNS_ENUMT(DataType_t) normal_type;
    f.check(cg_boco_info(f.fn(), B, Z, bc, name, &bc_type, &set_type, &n_points, normal_index,
                         &normal_size, &normal_type, &n_dataset),
            "cg_boco_info");
    if (n_points < 0) f.fail("BC '" + std::string(name) + "' has a negative point count");
    const bool element_set =
        set_type == CGNS_ENUMV(ElementRange) || set_type == CGNS_ENUMV(ElementList);
    // Element sets hold element numbers (1 value each); point sets index_dim values per point.
    const std::size_t per_point = element_set ? 1 : static_cast<std::size_t>(index_dim);
    BcSet s{name, set_type, CGNS_ENUMV(Vertex), {}};
    s.points.resize(static_cast<std::size_t>(n_points) * per_point);
    // Room for a normal list, which cg_boco_read fills when the file has one.
    std::vector<double> normals(static_cast<std::size_t>(std::max<cgsize_t>(normal_size, 0)) * 3 + 3);
    if (n_points > 0)
      f.check(cg_boco_read(f.fn(), B, Z, bc, s.points.data(), normals.data()), "cg_boco_read");
    f.check(cg_boco_gridlocation_read(f.fn(), B, Z, bc, &s.location),
            "cg_boco_gridlocation_read");
    if (set_type == CGNS_ENUMV(ElementRange) || set_type == CGNS_ENUMV(ElementList))
      s.location = CGNS_ENUMV(FaceCenter);  // element numbers, whatever the location says
    if (set_type == CGNS_ENUMV(ElementRange)) s.type = CGNS_ENUMV(PointRange);
    if (set_type == CGNS_ENUMV(ElementList)) s.type = CGNS_ENUMV(PointList);
    if (s.type != CGNS_ENUMV(PointRange) && s.type != CGNS_ENUMV(PointList))
      f.fail("BC '" + s.name + "' has an unsupported point set type " +
             std::string(cg_PointSetTypeName(set_type)));
    if (s.type == CGNS_ENUMV(PointRange) && n_points != 2)
      f.fail("BC '" + s.name + "' has a PointRange of " + std::to_string(n_points) + " points");
    bcs.push_back(std::move(s));
  }
  return bcs;
}

bool is_face_location(CGNS_ENUMT(GridLocation_t) loc) {
  return loc == CGNS_ENUMV(FaceCenter) || loc == CGNS_ENUMV(EdgeCenter) ||
         loc == CGNS_ENUMV(IFaceCenter) || loc == CGNS_ENUMV(JFaceCenter) ||
         loc == CGNS_ENUMV(KFaceCenter);
}

// Sorted node list, the key that identifies a face whatever its orientation.
std::vector<Index> face_key(std::span<const Index> nodes) {
  std::vector<Index> key(nodes.begin(), nodes.end());
  std::sort(key.begin(), key.end());
  return key;
}

struct KeyHash {
  std::size_t operator()(const std::vector<Index>& k) const {
    std::size_t h = k.size();
    for (Index i : k) h = h * 1000003u ^ static_cast<std::size_t>(i);
    return h;
  }
};

// Faces of the cells that belong to one cell only.
std::vector<std::vector<Index>> cell_boundary_faces(const ElementBlock& b) {
  std::unordered_map<std::vector<Index>, std::pair<int, std::vector<Index>>, KeyHash> count;
  for (Index c = 0; c < b.n_cells(); ++c) {
    std::int8_t local[6][4];
    const int n_faces = mesh::local_faces(b.cell_types[c], local);
    const Index* nodes = b.cell_nodes.data() + b.cell_node_offsets[c];
    for (int lf = 0; lf < n_faces; ++lf) {
      std::vector<Index> face;
      for (int k = 0; k < 4 && local[lf][k] >= 0; ++k) face.push_back(nodes[local[lf][k]]);
      auto& entry = count[face_key(face)];
      if (entry.first++ == 0) entry.second = std::move(face);
    }
  }
  std::vector<std::vector<Index>> faces;
  for (auto& [key, entry] : count)
    if (entry.first == 1) faces.push_back(std::move(entry.second));
  std::sort(faces.begin(), faces.end());  // deterministic order
  return faces;
}

ElementBlock read_unstructured_zone(const CgnsFile& f, int B, int Z, int cell_dim,
                                    const std::string& zone_name, const cgsize_t* size) {
  const cgsize_t n_vertices = size[0];
  if (n_vertices <= 0) f.fail("zone '" + zone_name + "' has no vertices");
  ElementBlock block;
  block.name = zone_name;
  block.dimension = cell_dim;
  const cgsize_t rmax[3] = {n_vertices, 1, 1};
  block.points = read_coordinates(f, B, Z, rmax, static_cast<std::size_t>(n_vertices));

  // Boundary elements (dimension cell_dim - 1) by element number, with their section's name.
  struct FaceElement {
    std::vector<Index> nodes;
    std::string section;
    int bc = -1;  // BC that claims it
  };
  std::map<cgsize_t, FaceElement> faces;
  std::unordered_set<cgsize_t> cell_numbers;

  int n_sections = 0;
  f.check(cg_nsections(f.fn(), B, Z, &n_sections), "cg_nsections");
  for (int S = 1; S <= n_sections; ++S) {
    char name[33] = {};
    CGNS_ENUMT(ElementType_t) type;
    cgsize_t start = 0, end = 0;
    int n_boundary = 0, parent_flag = 0;
    f.check(cg_section_read(f.fn(), B, Z, S, name, &type, &start, &end, &n_boundary,
                            &parent_flag),
            "cg_section_read");
    const std::string section = name;
    if (end < start) f.fail("section '" + section + "' has an empty element range");
    const std::size_t count = static_cast<std::size_t>(end - start) + 1;
    cgsize_t data_size = 0;
    f.check(cg_ElementDataSize(f.fn(), B, Z, S, &data_size), "cg_ElementDataSize");
    if (data_size < 0) f.fail("section '" + section + "' has a negative data size");
    std::vector<cgsize_t> conn(static_cast<std::size_t>(data_size));
    std::vector<cgsize_t> offsets(count + 1, 0);
    if (type == CGNS_ENUMV(MIXED)) {
      f.check(cg_poly_elements_read(f.fn(), B, Z, S, conn.data(), offsets.data(), nullptr),
              "cg_poly_elements_read");
    } else if (type == CGNS_ENUMV(NGON_n) || type == CGNS_ENUMV(NFACE_n)) {
      f.fail("section '" + section + "': polyhedral (NGON_n/NFACE_n) sections are not supported");
    } else {
      if (is_higher_order(type))
        f.fail("section '" + section + "': second-order elements are not supported (" +
               cg_ElementTypeName(type) + ")");
      if (element_dimension(type) < 0)
        f.fail("section '" + section + "': unsupported element type " + cg_ElementTypeName(type));
      int npe = 0;
      f.check(cg_npe(type, &npe), "cg_npe");
      if (static_cast<std::size_t>(data_size) != count * static_cast<std::size_t>(npe))
        f.fail("section '" + section + "' has " + std::to_string(data_size) +
               " node indices for " + std::to_string(count) + " elements");
      f.check(cg_elements_read(f.fn(), B, Z, S, conn.data(), nullptr), "cg_elements_read");
      for (std::size_t e = 0; e <= count; ++e) offsets[e] = static_cast<cgsize_t>(e) * npe;
    }
    for (std::size_t e = 0; e < count; ++e) {
      cgsize_t lo = offsets[e];
      const cgsize_t hi = offsets[e + 1];
      if (lo < 0 || hi > data_size || hi <= lo)
        f.fail("section '" + section + "' has bad element offsets");
      CGNS_ENUMT(ElementType_t) etype = type;
      if (type == CGNS_ENUMV(MIXED)) {
        etype = static_cast<CGNS_ENUMT(ElementType_t)>(conn[lo++]);
        if (is_higher_order(etype))
          f.fail("section '" + section + "': second-order elements are not supported");
        int npe = 0;
        if (element_dimension(etype) < 0 || cg_npe(etype, &npe) != CG_OK || npe != hi - lo)
          f.fail("section '" + section + "' has a bad MIXED element");
      }
      const int dim = element_dimension(etype);
      if (dim == 0) continue;  // NODE: not a cell or a face
      std::vector<Index> nodes;
      for (cgsize_t k = lo; k < hi; ++k) {
        if (conn[k] < 1 || conn[k] > n_vertices)
          f.fail("section '" + section + "' refers to vertex " + std::to_string(conn[k]) +
                 " of " + std::to_string(n_vertices));
        nodes.push_back(static_cast<Index>(conn[k] - 1));
      }
      const cgsize_t number = start + static_cast<cgsize_t>(e);
      if (dim == cell_dim) {
        block.add_cell(*cell_type_of(etype), nodes);
        cell_numbers.insert(number);
      } else if (dim == cell_dim - 1) {
        faces[number] = FaceElement{std::move(nodes), section, -1};
      }  // lower-dimensional elements (3D edges) carry nothing for the mesh
    }
  }
  if (block.n_cells() == 0)
    f.fail("zone '" + zone_name + "' has no " + std::to_string(cell_dim) + "D cells");

  const std::vector<BcSet> bcs = read_bcs(f, B, Z, 1);
  std::vector<std::pair<std::string, std::vector<Index>>> vertex_bc_faces;  // from cell faces
  std::optional<std::vector<std::vector<Index>>> cell_faces;
  for (std::size_t b = 0; b < bcs.size(); ++b) {
    const BcSet& s = bcs[b];
    const int bc = static_cast<int>(b);
    auto for_each_value = [&](auto&& fn) {
      if (s.type == CGNS_ENUMV(PointRange)) {
        if (s.points[1] < s.points[0]) f.fail("BC '" + s.name + "' has a reversed range");
        for (cgsize_t v = s.points[0]; v <= s.points[1]; ++v) fn(v);
      } else {
        for (cgsize_t v : s.points) fn(v);
      }
    };
    if (is_face_location(s.location)) {
      for_each_value([&](cgsize_t number) {
        auto it = faces.find(number);
        if (it == faces.end()) {
          if (cell_numbers.count(number)) return;  // a cell: not a boundary face
          f.fail("BC '" + s.name + "' refers to element " + std::to_string(number) +
                 ", which is no boundary element");
        }
        if (it->second.bc < 0) it->second.bc = bc;
      });
    } else if (s.location == CGNS_ENUMV(Vertex)) {
      std::unordered_set<Index> vertices;
      for_each_value([&](cgsize_t v) {
        if (v < 1 || v > n_vertices)
          f.fail("BC '" + s.name + "' refers to vertex " + std::to_string(v));
        vertices.insert(static_cast<Index>(v - 1));
      });
      auto inside = [&](const std::vector<Index>& nodes) {
        return std::all_of(nodes.begin(), nodes.end(),
                           [&](Index n) { return vertices.count(n) > 0; });
      };
      if (!faces.empty()) {
        for (auto& [number, face] : faces)
          if (face.bc < 0 && inside(face.nodes)) face.bc = bc;
      } else {
        if (!cell_faces) cell_faces = cell_boundary_faces(block);
        for (auto& face : *cell_faces)
          if (!face.empty() && inside(face)) {
            vertex_bc_faces.emplace_back(s.name, std::move(face));
            face.clear();  // claimed
          }
      }
    } else {
      f.fail("BC '" + s.name + "' has an unsupported grid location " +
             std::string(cg_GridLocationName(s.location)));
    }
  }
  for (const auto& [number, face] : faces) {
    const std::string& patch = face.bc >= 0 ? bcs[face.bc].name : face.section;
    block.add_boundary_face(block.patch_index(patch), face.nodes);
  }
  for (const auto& [patch, nodes] : vertex_bc_faces)
    block.add_boundary_face(block.patch_index(patch), nodes);
  return block;
}

ElementBlock read_structured_zone(const CgnsFile& f, int B, int Z, int cell_dim,
                                  const std::string& zone_name, const cgsize_t* size) {
  int index_dim = 0;
  f.check(cg_index_dim(f.fn(), B, Z, &index_dim), "cg_index_dim");
  if (index_dim != cell_dim || (index_dim != 2 && index_dim != 3))
    f.fail("structured zone '" + zone_name + "' has index dimension " +
           std::to_string(index_dim));
  const int ni = static_cast<int>(size[0]), nj = static_cast<int>(size[1]);
  const int nk = index_dim == 3 ? static_cast<int>(size[2]) : 1;
  if (ni < 2 || nj < 2 || nk < 1 || (index_dim == 3 && nk < 2))
    f.fail("structured zone '" + zone_name + "' has fewer than 2 points along an index");
  const cgsize_t rmax[3] = {ni, nj, nk};
  std::vector<Vec3> points = read_coordinates(
      f, B, Z, rmax, static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj) * nk);
  ElementBlock block = mesh::structured_block(zone_name, ni, nj, nk, std::move(points));
  block.dimension = cell_dim;

  const std::vector<BcSet> bcs = read_bcs(f, B, Z, index_dim);
  if (bcs.empty()) return block;
  auto ijk = [&](Index node) {
    return std::array<cgsize_t, 3>{node % ni + 1, (node / ni) % nj + 1, node / (ni * nj) + 1};
  };
  // New patch of each boundary face: the first BC that covers it, else its imin .. kmax patch.
  std::vector<std::string> face_patch(block.boundary_face_patch.size());
  for (std::size_t fc = 0; fc < face_patch.size(); ++fc)
    face_patch[fc] = block.patch_names[block.boundary_face_patch[fc]];
  std::vector<bool> claimed(face_patch.size(), false);
  for (const BcSet& s : bcs) {
    const bool face_centred = is_face_location(s.location);
    if (!face_centred && s.location != CGNS_ENUMV(Vertex))
      f.fail("BC '" + s.name + "' has an unsupported grid location " +
             std::string(cg_GridLocationName(s.location)));
    std::set<std::array<cgsize_t, 3>> list;
    std::array<cgsize_t, 3> lo{1, 1, 1}, hi{1, 1, 1};
    const std::size_t n_pts = s.points.size() / static_cast<std::size_t>(index_dim);
    for (std::size_t p = 0; p < n_pts; ++p) {
      std::array<cgsize_t, 3> q{1, 1, 1};
      for (int d = 0; d < index_dim; ++d) q[d] = s.points[p * index_dim + d];
      if (s.type == CGNS_ENUMV(PointRange)) (p == 0 ? lo : hi) = q;
      else list.insert(q);
    }
    // Normal direction of a face-centred set: given by I/J/KFaceCenter, else the index that is
    // constant over the set at a boundary value (1 or the vertex count; face indices there).
    int normal = -1;
    if (s.location == CGNS_ENUMV(IFaceCenter)) normal = 0;
    if (s.location == CGNS_ENUMV(JFaceCenter)) normal = 1;
    if (s.location == CGNS_ENUMV(KFaceCenter)) normal = 2;
    if (normal < 0 && face_centred) {
      std::array<cgsize_t, 3> bmin = lo, bmax = hi;
      if (s.type == CGNS_ENUMV(PointList) && !list.empty()) {
        bmin = bmax = *list.begin();
        for (const auto& q : list)
          for (int d = 0; d < 3; ++d) bmin[d] = std::min(bmin[d], q[d]), bmax[d] = std::max(bmax[d], q[d]);
      }
      const cgsize_t n_dir[3] = {ni, nj, nk};
      for (int d = 0; d < index_dim && normal < 0; ++d)
        if (bmin[d] == bmax[d] && (bmin[d] == 1 || bmin[d] == n_dir[d])) normal = d;
    }
    auto covers = [&](const std::array<cgsize_t, 3>& q) {
      if (s.type == CGNS_ENUMV(PointList)) return list.count(q) > 0;
      for (int d = 0; d < 3; ++d)
        if (q[d] < std::min(lo[d], hi[d]) || q[d] > std::max(lo[d], hi[d])) return false;
      return true;
    };
    for (std::size_t fc = 0; fc < face_patch.size(); ++fc) {
      if (claimed[fc]) continue;
      const Index* nodes = block.boundary_face_nodes.data() + block.boundary_face_offsets[fc];
      const Index n = block.boundary_face_offsets[fc + 1] - block.boundary_face_offsets[fc];
      bool in = true;
      if (face_centred) {
        // A face-centred index is the face's lowest (i, j, k) corner.
        std::array<cgsize_t, 3> corner = ijk(nodes[0]);
        bool flat[3] = {true, true, true};  // index constant over the face's nodes
        for (Index k = 1; k < n; ++k)
          for (int d = 0; d < 3; ++d) {
            flat[d] = flat[d] && ijk(nodes[k])[d] == corner[d];
            corner[d] = std::min(corner[d], ijk(nodes[k])[d]);
          }
        in = (normal < 0 || flat[normal]) && covers(corner);
      } else {
        for (Index k = 0; k < n && in; ++k) in = covers(ijk(nodes[k]));
      }
      if (in) {
        face_patch[fc] = s.name;
        claimed[fc] = true;
      }
    }
  }
  // Rebuild the patch list without the patches the BCs emptied.
  block.patch_names.clear();
  for (std::size_t fc = 0; fc < face_patch.size(); ++fc)
    block.boundary_face_patch[fc] = block.patch_index(face_patch[fc]);
  return block;
}

}  // namespace

std::vector<ElementBlock> read_cgns(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw IoError("cannot read '" + path.string() + "': no such file");
  std::lock_guard lock(cgns_mutex());
  CgnsFile f(path, CG_MODE_READ, "reading");
  int n_bases = 0;
  f.check(cg_nbases(f.fn(), &n_bases), "cg_nbases");
  if (n_bases < 1) f.fail("no CGNSBase_t node");
  const int B = 1;
  char base_name[33] = {};
  int cell_dim = 0, phys_dim = 0;
  f.check(cg_base_read(f.fn(), B, base_name, &cell_dim, &phys_dim), "cg_base_read");
  if (cell_dim != 2 && cell_dim != 3)
    f.fail("base '" + std::string(base_name) + "' has cell dimension " + std::to_string(cell_dim));
  int n_zones = 0;
  f.check(cg_nzones(f.fn(), B, &n_zones), "cg_nzones");
  if (n_zones < 1) f.fail("base '" + std::string(base_name) + "' has no zones");
  std::vector<ElementBlock> blocks;
  for (int Z = 1; Z <= n_zones; ++Z) {
    CGNS_ENUMT(ZoneType_t) zone_type;
    f.check(cg_zone_type(f.fn(), B, Z, &zone_type), "cg_zone_type");
    char zone_name[33] = {};
    cgsize_t size[9] = {};
    f.check(cg_zone_read(f.fn(), B, Z, zone_name, size), "cg_zone_read");
    if (zone_type == CGNS_ENUMV(Unstructured))
      blocks.push_back(read_unstructured_zone(f, B, Z, cell_dim, zone_name, size));
    else if (zone_type == CGNS_ENUMV(Structured))
      blocks.push_back(read_structured_zone(f, B, Z, cell_dim, zone_name, size));
    else
      f.fail("zone '" + std::string(zone_name) + "' has an unknown zone type");
    if (cell_dim == 2) {
      for (const Vec3& p : blocks.back().points)
        if (p.z() != 0.0) f.fail("2D zone '" + std::string(zone_name) + "' has points off z = 0");
    }
  }
  f.close();
  return blocks;
}

namespace {

// CGNS names are at most 32 characters.
std::string cgns_name(std::string name) {
  if (name.size() > 32) name.resize(32);
  return name;
}

// Makes `name` unique among `taken` (CGNS needs unique sibling names) by appending _2, _3, ...
std::string unique_name(const std::string& name, std::set<std::string>& taken) {
  std::string candidate = cgns_name(name);
  for (int k = 2; taken.count(candidate); ++k) {
    // append() rather than operator+: GCC 12 gives a false -Wrestrict on "_" + to_string.
    std::string suffix("_");
    suffix.append(std::to_string(k));
    candidate = cgns_name(name).substr(0, 32 - suffix.size());
    candidate.append(suffix);
  }
  taken.insert(candidate);
  return candidate;
}

}  // namespace

void write_cgns(const std::filesystem::path& path, std::span<const mesh::Mesh* const> blocks,
                std::span<const CellField> fields) {
  const std::string file = path.string();
  if (blocks.empty()) throw IoError("writing '" + file + "': no mesh blocks");
  long long total_cells = 0;
  for (const mesh::Mesh* m : blocks) {
    if (m == nullptr) throw IoError("writing '" + file + "': null mesh block");
    if (m->dimension() != blocks[0]->dimension())
      throw IoError("writing '" + file + "': blocks of different dimensions");
    for (Index c = 0; c < m->n_cells(); ++c)
      if (cgns_type_of(m->cell_type(c)) == CGNS_ENUMV(ElementTypeNull))
        throw IoError("writing '" + file + "': a " + std::string(cell_type_name(m->cell_type(c))) +
                      " cell cannot be written (no NGON/NFACE support)");
    total_cells += m->n_cells();
  }
  check_cell_fields(path, fields, total_cells);
  const int dim = blocks[0]->dimension();

  std::lock_guard lock(cgns_mutex());
  CgnsFile f(path, CG_MODE_WRITE, "writing");
  int B = 0;
  f.check(cg_base_write(f.fn(), "Base", dim, dim, &B), "cg_base_write");
  std::set<std::string> zone_names, family_names;
  long long cell_offset = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const mesh::Mesh& m = *blocks[b];
    std::string zone_name = m.name().empty() ? "block_" + std::to_string(b) : m.name();
    if (zone_names.count(cgns_name(zone_name))) zone_name = "block_" + std::to_string(b);
    zone_name = unique_name(zone_name, zone_names);
    cgsize_t size[3] = {m.n_points(), m.n_cells(), 0};
    int Z = 0;
    f.check(cg_zone_write(f.fn(), B, zone_name.c_str(), size, CGNS_ENUMV(Unstructured), &Z),
            "cg_zone_write");
    const char* axes[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    std::vector<double> values(static_cast<std::size_t>(m.n_points()));
    for (int k = 0; k < dim; ++k) {
      for (Index p = 0; p < m.n_points(); ++p) values[p] = m.points()[p][k];
      int C = 0;
      f.check(cg_coord_write(f.fn(), B, Z, CGNS_ENUMV(RealDouble), axes[k], values.data(), &C),
              "cg_coord_write");
    }

    // Cells sorted by type into one section each (element numbers 1 .. n_cells); order[i] is
    // the mesh cell written as element i + 1, which the solution arrays follow.
    std::set<std::string> section_names;
    std::vector<Index> order(static_cast<std::size_t>(m.n_cells()));
    for (Index c = 0; c < m.n_cells(); ++c) order[c] = c;
    std::stable_sort(order.begin(), order.end(), [&](Index a, Index c) {
      return m.cell_type(a) < m.cell_type(c);
    });
    cgsize_t next = 1;
    for (std::size_t i = 0; i < order.size();) {
      const CellType type = m.cell_type(order[i]);
      std::vector<cgsize_t> conn;
      std::size_t j = i;
      for (; j < order.size() && m.cell_type(order[j]) == type; ++j)
        for (Index n : m.cell_nodes(order[j])) conn.push_back(n + 1);
      const auto count = static_cast<cgsize_t>(j - i);
      const std::string name =
          unique_name(std::string("Elements_") + cg_ElementTypeName(cgns_type_of(type)),
                      section_names);
      int S = 0;
      f.check(cg_section_write(f.fn(), B, Z, name.c_str(), cgns_type_of(type), next,
                               next + count - 1, 0, conn.data(), &S),
              "cg_section_write");
      next += count;
      i = j;
    }

    // One boundary section per patch (MIXED if it has triangles and quads) and its BC.
    for (const mesh::Patch& patch : m.patches()) {
      if (patch.size == 0) continue;
      std::vector<cgsize_t> conn, offsets{0};
      std::set<std::size_t> sizes;
      for (Index fc = patch.start; fc < patch.start + patch.size; ++fc) {
        const auto nodes = m.face_nodes(fc);
        const bool ok = dim == 2 ? nodes.size() == 2 : (nodes.size() == 3 || nodes.size() == 4);
        if (!ok)
          f.fail("patch '" + patch.name + "' has a " + std::to_string(nodes.size()) +
                 "-node face, not representable as a CGNS element");
        sizes.insert(nodes.size());
      }
      const bool mixed = sizes.size() > 1;
      for (Index fc = patch.start; fc < patch.start + patch.size; ++fc) {
        const auto nodes = m.face_nodes(fc);
        if (mixed)
          conn.push_back(nodes.size() == 3 ? CGNS_ENUMV(TRI_3) : CGNS_ENUMV(QUAD_4));
        for (Index n : nodes) conn.push_back(n + 1);
        offsets.push_back(static_cast<cgsize_t>(conn.size()));
      }
      const std::size_t n_nodes = *sizes.begin();
      const CGNS_ENUMT(ElementType_t) type =
          mixed ? CGNS_ENUMV(MIXED)
                : (n_nodes == 2 ? CGNS_ENUMV(BAR_2)
                                : (n_nodes == 3 ? CGNS_ENUMV(TRI_3) : CGNS_ENUMV(QUAD_4)));
      const std::string name = unique_name(patch.name, section_names);
      const cgsize_t first = next, last = next + patch.size - 1;
      int S = 0;
      if (mixed)
        f.check(cg_poly_section_write(f.fn(), B, Z, name.c_str(), type, first, last, 0,
                                      conn.data(), offsets.data(), &S),
                "cg_poly_section_write");
      else
        f.check(cg_section_write(f.fn(), B, Z, name.c_str(), type, first, last, 0, conn.data(),
                                 &S),
                "cg_section_write");
      next = last + 1;

      const std::string bc_name = cgns_name(patch.name);
      const cgsize_t range[2] = {first, last};
      int BC = 0;
      f.check(cg_boco_write(f.fn(), B, Z, bc_name.c_str(), CGNS_ENUMV(FamilySpecified),
                            CGNS_ENUMV(PointRange), 2, range, &BC),
              "cg_boco_write");
      f.check(cg_boco_gridlocation_write(f.fn(), B, Z, BC,
                                         dim == 2 ? CGNS_ENUMV(EdgeCenter)
                                                  : CGNS_ENUMV(FaceCenter)),
              "cg_boco_gridlocation_write");
      if (!family_names.count(bc_name)) {
        int F = 0;
        f.check(cg_family_write(f.fn(), B, bc_name.c_str(), &F), "cg_family_write");
        family_names.insert(bc_name);
      }
      f.check(cg_goto(f.fn(), B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"), "cg_goto");
      f.check(cg_famname_write(bc_name.c_str()), "cg_famname_write");
    }

    if (!fields.empty()) {
      int sol = 0;
      f.check(cg_sol_write(f.fn(), B, Z, "FlowSolution", CGNS_ENUMV(CellCenter), &sol),
              "cg_sol_write");
      std::set<std::string> field_names;
      std::vector<double> data(order.size());
      for (const CellField& field : fields) {
        for (int k = 0; k < field.components; ++k) {
          std::string name = field.name;
          if (field.components == 3) name += "XYZ"[k];
          else if (field.components > 1) name.append("_").append(std::to_string(k));
          name = unique_name(name, field_names);
          for (std::size_t i = 0; i < order.size(); ++i)
            data[i] = field.values[static_cast<std::size_t>(
                (cell_offset + order[i]) * field.components + k)];
          int F = 0;
          f.check(cg_field_write(f.fn(), B, Z, sol, CGNS_ENUMV(RealDouble), name.c_str(),
                                 data.data(), &F),
                  "cg_field_write");
        }
      }
    }
    cell_offset += m.n_cells();
  }
  f.close();
}

}  // namespace flapsim::cfd::io
