#include "flapsim/cfd/io/fluent_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "flapsim/cfd/io/text_cursor.hpp"

namespace flapsim::cfd::io {

namespace {

using detail::TextCursor;
using mesh::CellType;
using mesh::Index;

constexpr long long kMaxIndex = std::numeric_limits<Index>::max();
constexpr long long kMaxFaceNodes = 1024;  // polygonal faces beyond this are corrupt input

// Fluent's element type codes of section 12 (0 = mixed, listed per cell in the body).
bool fluent_cell_type(int code, int dimension, CellType& type) {
  switch (code) {
    case 1: type = CellType::triangle; return dimension == 2;
    case 3: type = CellType::quad; return dimension == 2;
    case 2: type = CellType::tetra; return dimension == 3;
    case 4: type = CellType::hexa; return dimension == 3;
    case 5: type = CellType::pyramid; return dimension == 3;
    case 6: type = CellType::prism; return dimension == 3;
    case 7: type = dimension == 2 ? CellType::polygon : CellType::polyhedron; return true;
    default: return false;
  }
}

// Zone types whose faces are interior even where a file lists them with one cell.
bool is_interior_zone(const std::string& type) { return type == "interior"; }

class FluentParser {
 public:
  FluentParser(std::string_view text, const std::filesystem::path& file) : cur_(text, file) {}

  mesh::FaceBlock parse(std::string name) {
    while (!cur_.at_end()) {
      cur_.expect_char('(', "at the start of a section");
      const long long id = cur_.integer("a section index", 10, true);
      switch (id) {
        case 2: read_dimension(); break;
        case 10: read_nodes(); break;
        case 12: read_cells(); break;
        case 13: read_faces(); break;
        case 39:
        case 45: read_zone_name(); break;
        default:
          if (id >= 2000)
            cur_.fail("binary Fluent sections are not supported (section " + std::to_string(id) +
                      "); write the mesh as ASCII");
          skip_balanced();  // 0 comment, 1 header, 18 periodic shadows, 58/59 trees, ...
      }
    }
    return finish(std::move(name));
  }

 private:
  // Skips to the ')' that closes the current section (whose '(' was consumed), minding strings.
  void skip_balanced() {
    const std::string_view text = cur_.text();
    std::size_t p = cur_.pos();
    int depth = 1;
    bool in_string = false;
    for (; p < text.size(); ++p) {
      const char ch = text[p];
      if (in_string) {
        if (ch == '\\') ++p;
        else if (ch == '"') in_string = false;
      } else if (ch == '"') {
        in_string = true;
      } else if (ch == '(') {
        ++depth;
      } else if (ch == ')' && --depth == 0) {
        cur_.advance_to(p + 1);
        return;
      }
    }
    cur_.advance_to(text.size());
    cur_.fail("unexpected end of file inside a section (unbalanced parentheses)");
  }

  // "(a b c ...)" of hex integers: the header of sections 10, 12, 13.
  std::vector<long long> read_header(std::string_view section) {
    cur_.expect_char('(', "after the section index of a " + std::string(section) + " section");
    std::vector<long long> h;
    while (cur_.peek_char() != ')') {
      if (h.size() >= 8) cur_.fail("too many entries in the " + std::string(section) + " header");
      h.push_back(cur_.integer("a hexadecimal number in the " + std::string(section) + " header",
                               16, true));
    }
    cur_.expect_char(')', "closing the header");
    return h;
  }

  // Range [first, last] of a header, 1-based, checked against Index and what the file can hold.
  long long checked_range(long long first, long long last, std::string_view what,
                          long long min_bytes_each) {
    if (first < 1 || last < first || last > kMaxIndex)
      cur_.fail("invalid " + std::string(what) + " range " + std::to_string(first) + ".." +
                std::to_string(last));
    const long long n = last - first + 1;
    // Both bounds keep allocations within what the file could describe (corrupt headers).
    if (n > static_cast<long long>(cur_.remaining()) / min_bytes_each + 1 ||
        last > static_cast<long long>(cur_.text().size()) / min_bytes_each + 1)
      cur_.fail(std::string(what) + " section declares " + std::to_string(n) + " entries, more "
                "than the rest of the file can hold");
    return n;
  }

  void read_dimension() {
    const long long d = cur_.integer("the dimension (2 or 3)", 10, true);
    if (d != 2 && d != 3) cur_.fail("dimension must be 2 or 3, found " + std::to_string(d));
    if (dimension_ != 0 && dimension_ != d)
      cur_.fail("dimension " + std::to_string(d) + " contradicts the earlier " +
                std::to_string(dimension_));
    dimension_ = static_cast<int>(d);
    cur_.expect_char(')', "closing the dimension section");
  }

  void read_nodes() {
    const auto h = read_header("node");
    if (h.size() < 4) cur_.fail("node section header needs (zone first last type [ND])");
    if (h[0] == 0) {  // declaration of the total count
      if (h[2] < 0 || h[2] > static_cast<long long>(cur_.text().size()))
        cur_.fail("invalid node count " + std::to_string(h[2]));
      declared_nodes_ = h[2];
      end_section_without_body();
      return;
    }
    int nd = dimension_;
    if (h.size() >= 5) {
      if (h[4] != 2 && h[4] != 3)
        cur_.fail("node section ND must be 2 or 3, found " + std::to_string(h[4]));
      nd = static_cast<int>(h[4]);
      if (dimension_ == 0) dimension_ = nd;
    }
    if (nd == 0) cur_.fail("node section before the dimension section, without ND");
    if (cur_.peek_char() == ')') {  // no body
      cur_.expect_char(')', "closing the node section");
      return;
    }
    const long long n = checked_range(h[1], h[2], "node", 2LL * nd);
    if (declared_nodes_ >= 0 && h[2] > declared_nodes_)
      cur_.fail("node index " + std::to_string(h[2]) + " beyond the declared " +
                std::to_string(declared_nodes_) + " nodes");
    cur_.expect_char('(', "opening the node list");
    if (block_.points.size() < static_cast<std::size_t>(h[2])) {
      block_.points.resize(static_cast<std::size_t>(h[2]), mesh::Vec3::Zero());
      node_defined_.resize(static_cast<std::size_t>(h[2]), 0);
    }
    for (long long i = 0; i < n; ++i) {
      mesh::Vec3 x = mesh::Vec3::Zero();
      for (int k = 0; k < nd; ++k) {
        x[k] = cur_.real("a node coordinate", true);
        if (!std::isfinite(x[k])) cur_.fail("non-finite node coordinate");
      }
      const auto idx = static_cast<std::size_t>(h[1] - 1 + i);
      block_.points[idx] = x;
      node_defined_[idx] = 1;
    }
    cur_.expect_char(')', "closing the node list (more coordinates than the header declares?)");
    cur_.expect_char(')', "closing the node section");
  }

  void read_cells() {
    const auto h = read_header("cell");
    if (h.size() < 4) cur_.fail("cell section header needs (zone first last type [element-type])");
    if (h[0] == 0) {
      if (h[2] < 0 || h[2] > static_cast<long long>(cur_.text().size()))
        cur_.fail("invalid cell count " + std::to_string(h[2]));
      declared_cells_ = h[2];
      end_section_without_body();
      return;
    }
    const long long n = checked_range(h[1], h[2], "cell", 1);
    if (declared_cells_ >= 0 && h[2] > declared_cells_)
      cur_.fail("cell index " + std::to_string(h[2]) + " beyond the declared " +
                std::to_string(declared_cells_) + " cells");
    if (cell_code_.size() < static_cast<std::size_t>(h[2]))
      cell_code_.resize(static_cast<std::size_t>(h[2]), -1);
    const long long elem = h.size() >= 5 ? h[4] : -1;
    if (elem == 0) {  // mixed: one element type per cell in the body
      cur_.expect_char('(', "opening the element type list of a mixed cell zone");
      for (long long i = 0; i < n; ++i) {
        const long long code = cur_.integer("an element type", 16, true);
        check_cell_code(code);
        cell_code_[static_cast<std::size_t>(h[1] - 1 + i)] = static_cast<int>(code);
      }
      cur_.expect_char(')', "closing the element type list (more types than cells?)");
      cur_.expect_char(')', "closing the cell section");
      return;
    }
    if (elem > 0) {
      check_cell_code(elem);
      std::fill(cell_code_.begin() + (h[1] - 1), cell_code_.begin() + h[2], static_cast<int>(elem));
    }
    if (cur_.peek_char() == '(') {  // a body we do not need
      cur_.expect_char('(', "");
      skip_balanced();
    }
    cur_.expect_char(')', "closing the cell section");
  }

  void check_cell_code(long long code) {
    CellType t{};
    if (dimension_ == 0) cur_.fail("cell section before the dimension is known");
    if (!fluent_cell_type(static_cast<int>(std::clamp(code, -1LL, 99LL)), dimension_, t))
      cur_.fail("element type " + std::to_string(code) + " is not valid in a " +
                std::to_string(dimension_) + "D mesh");
  }

  void read_faces() {
    const auto h = read_header("face");
    if (h.size() < 4) cur_.fail("face section header needs (zone first last bc-type face-type)");
    if (h[0] == 0) {
      end_section_without_body();
      return;
    }
    if (cur_.peek_char() == ')') {
      cur_.expect_char(')', "closing the face section");
      return;
    }
    const long long face_type = h.size() >= 5 ? h[4] : 0;
    if (face_type != 0 && face_type != 2 && face_type != 3 && face_type != 4 && face_type != 5)
      cur_.fail("unknown face type " + std::to_string(face_type));
    if (dimension_ == 0) cur_.fail("face section before the dimension is known");
    const long long n = checked_range(h[1], h[2], "face", 6);
    const long long zone = h[0];
    zone_bc_type_[zone] = h[3];
    cur_.expect_char('(', "opening the face list");
    Index nodes[kMaxFaceNodes];
    for (long long i = 0; i < n; ++i) {
      long long count = face_type;
      if (face_type == 0 || face_type == 5) count = cur_.integer("the node count of a face", 16, true);
      if (count < 2 || count > kMaxFaceNodes || (dimension_ == 2 && count != 2) ||
          (dimension_ == 3 && count < 3))
        cur_.fail("invalid node count " + std::to_string(count) + " for a face of a " +
                  std::to_string(dimension_) + "D mesh");
      for (long long k = 0; k < count; ++k) {
        const long long v = cur_.integer("a face node index", 16, true);
        const long long limit = declared_nodes_ >= 0 ? declared_nodes_ : kMaxIndex;
        if (v < 1 || v > limit)
          cur_.fail("face node index " + std::to_string(v) + " outside 1.." + std::to_string(limit));
        nodes[k] = static_cast<Index>(v - 1);
      }
      long long c0 = cur_.integer("the first cell of a face", 16, true);
      long long c1 = cur_.integer("the second cell of a face", 16, true);
      const long long climit = declared_cells_ >= 0 ? declared_cells_ : kMaxIndex;
      if (c0 < 0 || c1 < 0 || c0 > climit || c1 > climit)
        cur_.fail("face cell index outside 0.." + std::to_string(climit));
      if (c0 == 0) std::swap(c0, c1);
      if (c0 == 0) cur_.fail("face with no cell on either side");
      max_cell_ = std::max({max_cell_, c0, c1});
      block_.add_face(std::span<const Index>(nodes, static_cast<std::size_t>(count)),
                      static_cast<Index>(c0 - 1), static_cast<Index>(c1 - 1), -1);
      face_zone_.push_back(zone);
    }
    cur_.expect_char(')', "closing the face list (more faces than the header declares?)");
    cur_.expect_char(')', "closing the face section");
  }

  // "(45 (id type name [domain])(...))": zone ids here are decimal.
  void read_zone_name() {
    cur_.expect_char('(', "opening the zone description");
    const long long id = cur_.integer("a zone id", 10, true);
    const std::string type(cur_.required_token("a zone type", true));
    const std::string name(cur_.required_token("a zone name", true));
    for (int extra = 0; cur_.peek_char() != ')'; ++extra) {
      if (extra > 16 || cur_.at_end()) cur_.fail("unterminated zone description");
      (void)cur_.required_token("a zone attribute", true);
    }
    cur_.expect_char(')', "closing the zone description");
    zones_[id] = {type, name};
    if (cur_.peek_char() == '(') {  // boundary condition data: not needed for the mesh
      cur_.expect_char('(', "");
      skip_balanced();
    }
    cur_.expect_char(')', "closing the zone section");
  }

  void end_section_without_body() {
    if (cur_.peek_char() == '(') {
      cur_.expect_char('(', "");
      skip_balanced();
    }
    cur_.expect_char(')', "closing the section");
  }

  mesh::FaceBlock finish(std::string name) {
    const std::string& file = cur_.file();
    if (dimension_ == 0) throw IoError(file + ": no dimension section and no node section");
    if (block_.points.empty()) throw IoError(file + ": no nodes");
    if (block_.n_faces() == 0) throw IoError(file + ": no faces");
    if (declared_nodes_ >= 0 && static_cast<long long>(block_.points.size()) != declared_nodes_)
      throw IoError(file + ": node sections define " + std::to_string(block_.points.size()) +
                    " nodes, the declaration says " + std::to_string(declared_nodes_));
    const auto undefined = std::find(node_defined_.begin(), node_defined_.end(), 0);
    if (undefined != node_defined_.end())
      throw IoError(file + ": node " + std::to_string(undefined - node_defined_.begin() + 1) +
                    " is not defined by any node section");
    for (const Index v : block_.face_nodes)
      if (v >= static_cast<Index>(block_.points.size()))
        throw IoError(file + ": a face refers to node " + std::to_string(v + 1) + " of " +
                      std::to_string(block_.points.size()));
    long long n_cells = declared_cells_ >= 0 ? declared_cells_
                                             : static_cast<long long>(cell_code_.size());
    if (n_cells == 0) n_cells = max_cell_;
    if (max_cell_ > n_cells)
      throw IoError(file + ": a face refers to cell " + std::to_string(max_cell_) + " of " +
                    std::to_string(n_cells));
    block_.name = std::move(name);
    block_.dimension = dimension_;
    block_.n_cells = static_cast<Index>(n_cells);
    // Cell types only where every cell has a definite one: a partial list would be misleading.
    if (static_cast<long long>(cell_code_.size()) == n_cells &&
        std::find(cell_code_.begin(), cell_code_.end(), -1) == cell_code_.end()) {
      block_.cell_types.resize(cell_code_.size());
      for (std::size_t c = 0; c < cell_code_.size(); ++c)
        fluent_cell_type(cell_code_[c], dimension_, block_.cell_types[c]);
    }
    // Patches in the order the face zones appear; interior faces keep -1.
    std::map<long long, Index> zone_patch;
    for (Index f = 0; f < block_.n_faces(); ++f) {
      if (block_.face_cell1[f] >= 0) continue;
      const long long zone = face_zone_[f];
      auto it = zone_patch.find(zone);
      if (it == zone_patch.end()) {
        auto z = zones_.find(zone);
        std::string patch = z != zones_.end() ? z->second.name : "zone_" + std::to_string(zone);
        it = zone_patch.emplace(zone, block_.patch_index(patch)).first;
      }
      block_.face_patch[f] = it->second;
    }
    // Faces of an interior zone with one cell: a file error, not a boundary.
    for (Index f = 0; f < block_.n_faces(); ++f) {
      if (block_.face_cell1[f] >= 0) continue;
      auto z = zones_.find(face_zone_[f]);
      if ((z != zones_.end() && is_interior_zone(z->second.type)) ||
          zone_bc_type_[face_zone_[f]] == 2)
        throw IoError(file + ": face " + std::to_string(f + 1) + " of interior zone " +
                      std::to_string(face_zone_[f]) + " has only one cell");
    }
    return std::move(block_);
  }

  struct ZoneInfo {
    std::string type, name;
  };

  TextCursor cur_;
  mesh::FaceBlock block_;
  int dimension_ = 0;
  long long declared_nodes_ = -1, declared_cells_ = -1;
  long long max_cell_ = 0;
  std::vector<char> node_defined_;
  std::vector<int> cell_code_;          // Fluent element type per cell, -1 where none is given
  std::vector<long long> face_zone_;    // zone id per face
  std::map<long long, long long> zone_bc_type_;
  std::map<long long, ZoneInfo> zones_;  // from sections 39/45
};

}  // namespace

mesh::FaceBlock read_fluent_msh(const std::filesystem::path& file) {
  const std::string text = detail::read_file_bytes(file);
  FluentParser parser(text, file);
  return parser.parse(file.stem().string());
}

}  // namespace flapsim::cfd::io
