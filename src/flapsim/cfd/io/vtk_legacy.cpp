#include "flapsim/cfd/io/vtk_legacy.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "flapsim/cfd/io/text_cursor.hpp"
#include "flapsim/cfd/io/vtk_cells.hpp"

namespace flapsim::cfd::io {

namespace {

using detail::TextCursor;
using detail::VtkCells;

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& ch : u) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return u;
}

// A legacy data type: byte size in binary files (0 for bit), integer or real, signed.
struct DataType {
  int size = 0;
  bool is_real = false;
  bool is_signed = true;
  bool is_bit = false;
};

bool parse_data_type(std::string_view name, DataType& t) {
  const std::string n = upper(name);
  struct Entry {
    const char* name;
    DataType type;
  };
  static const Entry table[] = {
      {"BIT", {0, false, false, true}},          {"UNSIGNED_CHAR", {1, false, false, false}},
      {"CHAR", {1, false, true, false}},         {"UNSIGNED_SHORT", {2, false, false, false}},
      {"SHORT", {2, false, true, false}},        {"UNSIGNED_INT", {4, false, false, false}},
      {"INT", {4, false, true, false}},          {"UNSIGNED_LONG", {8, false, false, false}},
      {"LONG", {8, false, true, false}},         {"FLOAT", {4, true, true, false}},
      {"DOUBLE", {8, true, true, false}},        {"VTKTYPEINT8", {1, false, true, false}},
      {"VTKTYPEUINT8", {1, false, false, false}}, {"VTKTYPEINT16", {2, false, true, false}},
      {"VTKTYPEUINT16", {2, false, false, false}}, {"VTKTYPEINT32", {4, false, true, false}},
      {"VTKTYPEUINT32", {4, false, false, false}}, {"VTKTYPEINT64", {8, false, true, false}},
      {"VTKTYPEUINT64", {8, false, false, false}}, {"VTKIDTYPE", {8, false, true, false}},
      {"VTKTYPEFLOAT32", {4, true, true, false}}, {"VTKTYPEFLOAT64", {8, true, true, false}},
  };
  for (const Entry& e : table)
    if (n == e.name) {
      t = e.type;
      return true;
    }
  return false;
}

class LegacyParser {
 public:
  LegacyParser(std::string_view text, const std::filesystem::path& file)
      : cur_(text, file), file_(file) {}

  mesh::ElementBlock parse() {
    read_header();
    while (!cur_.at_end()) {
      const std::string key = upper(cur_.token());
      if (key == "POINTS") read_points();
      else if (key == "CELLS") read_cells();
      else if (key == "CELL_TYPES") read_cell_types();
      else if (key == "CELL_DATA" || key == "POINT_DATA") {
        data_n_ = count("the number of data values");
        data_is_cell_ = key == "CELL_DATA";
      } else if (key == "SCALARS") read_scalars();
      else if (key == "FIELD") read_field();
      else if (key == "METADATA") skip_metadata();
      else if (key == "VECTORS" || key == "NORMALS") skip_attribute(3);
      else if (key == "TENSORS") skip_attribute(9);
      else if (key == "TENSORS6") skip_attribute(6);
      else if (key == "GLOBAL_IDS" || key == "PEDIGREE_IDS") skip_attribute(1);
      else if (key == "TEXTURE_COORDINATES") {
        need_data("TEXTURE_COORDINATES");
        (void)cur_.required_token("an array name");
        const long long dim = count("the texture dimension");
        skip_values(data_type(), static_cast<std::uint64_t>(dim * data_n_), "texture coordinates");
      } else if (key == "COLOR_SCALARS") {
        need_data("COLOR_SCALARS");
        (void)cur_.required_token("an array name");
        const long long nv = count("the number of color components");
        DataType t = binary_ ? DataType{1, false, false, false} : DataType{4, true, true, false};
        skip_values(t, static_cast<std::uint64_t>(nv * data_n_), "color scalars");
      } else if (key == "LOOKUP_TABLE") {
        (void)cur_.required_token("a lookup table name");
        const long long n = count("the lookup table size");
        DataType t = binary_ ? DataType{1, false, false, false} : DataType{4, true, true, false};
        skip_values(t, static_cast<std::uint64_t>(4 * n), "lookup table");
      } else {
        fail("unknown keyword '" + TextCursor::shorten(key) + "'");
      }
    }
    if (!have_points_) fail("no POINTS section");
    if (!have_cells_) fail("no CELLS section");
    if (!have_types_) fail("no CELL_TYPES section");
    if (!patch_.empty()) cells_.patch_ids = std::move(patch_);
    else if (!physical_.empty()) cells_.patch_ids = std::move(physical_);
    return detail::element_block_from_vtk(std::move(cells_), file_.stem().string(), file_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    if (past_binary_) cur_.fail_at_byte(cur_.pos(), message);
    cur_.fail(message);
  }

  void read_header() {
    const std::string_view first = cur_.rest_of_line();
    const std::string up = upper(first);
    if (up.rfind("# VTK DATAFILE VERSION", 0) != 0)
      cur_.fail("not a legacy VTK file (expected '# vtk DataFile Version x.y' on line 1)");
    (void)cur_.rest_of_line();  // title
    std::string mode = upper(cur_.rest_of_line());
    mode.erase(std::remove_if(mode.begin(), mode.end(),
                              [](char ch) { return std::isspace(static_cast<unsigned char>(ch)); }),
               mode.end());
    if (mode == "BINARY") binary_ = true;
    else if (mode != "ASCII") cur_.fail("expected ASCII or BINARY on line 3, found '" +
                                        TextCursor::shorten(mode) + "'");
    if (upper(cur_.required_token("DATASET")) != "DATASET") cur_.fail("expected DATASET");
    const std::string kind = upper(cur_.required_token("a dataset type"));
    if (kind != "UNSTRUCTURED_GRID")
      cur_.fail("DATASET " + kind + " is not supported: only UNSTRUCTURED_GRID");
  }

  // A non-negative count no larger than the file (a larger one cannot be real).
  long long count(std::string_view what) {
    const long long n = cur_.integer(what);
    if (n < 0 || n > static_cast<long long>(cur_.text().size()))
      fail("invalid " + std::string(what) + " " + std::to_string(n));
    return n;
  }

  DataType data_type() {
    const std::string_view name = cur_.required_token("a data type");
    DataType t;
    if (!parse_data_type(name, t))
      fail("unsupported data type '" + TextCursor::shorten(name) + "'");
    return t;
  }

  void need_data(std::string_view key) {
    if (data_n_ < 0) fail(std::string(key) + " outside CELL_DATA or POINT_DATA");
  }

  // Binary data starts on the line after its keyword line.
  void begin_binary() {
    const std::string_view rest = cur_.rest_of_line();
    if (rest.find_first_not_of(" \t\r") != std::string_view::npos)
      fail("unexpected text '" + TextCursor::shorten(rest) + "' before binary data");
    past_binary_ = true;
  }

  void check_count(const DataType& t, std::uint64_t n, std::string_view what) {
    const std::uint64_t left = cur_.remaining();
    const bool fits = binary_ ? (t.is_bit ? (n + 7) / 8 <= left : n <= left / static_cast<std::uint64_t>(t.size))
                              : n <= (left + 1) / 2;
    if (!fits)
      fail("file ends before the " + std::to_string(n) + " values of the " + std::string(what));
  }

  // Reads n values of type t as T (integers: only integral values are accepted).
  template <class T>
  std::vector<T> read_values(const DataType& t, std::uint64_t n, std::string_view what) {
    check_count(t, n, what);
    std::vector<T> out;
    out.reserve(static_cast<std::size_t>(n));
    if (!binary_) {
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::string_view tok = cur_.required_token(std::string("a value of the ") + std::string(what));
        T value{};
        if (!detail::parse_value(tok, value))
          fail(std::string(std::is_integral_v<T> ? "expected an integer" : "expected a number") +
               " in the " + std::string(what) + ", found '" + TextCursor::shorten(tok) + "'");
        out.push_back(value);
      }
      return out;
    }
    begin_binary();
    check_count(t, n, what);
    const std::string_view text = cur_.text();
    std::size_t p = cur_.pos();
    if (t.is_bit) {
      for (std::uint64_t i = 0; i < n; ++i)
        out.push_back(static_cast<T>((static_cast<unsigned char>(text[p + i / 8]) >> (7 - i % 8)) & 1));
      cur_.set_pos(p + static_cast<std::size_t>((n + 7) / 8));
      return out;
    }
    for (std::uint64_t i = 0; i < n; ++i, p += static_cast<std::size_t>(t.size)) {
      std::uint64_t bits = 0;
      for (int k = 0; k < t.size; ++k) bits = (bits << 8) | static_cast<unsigned char>(text[p + k]);
      if (t.is_real) {
        const double d = detail::real_from_bits(bits, t.size);
        if constexpr (std::is_integral_v<T>) {
          if (!(d == std::floor(d) && std::fabs(d) < 9e15))
            cur_.fail_at_byte(p, "expected an integer in the " + std::string(what));
          out.push_back(static_cast<T>(d));
        } else {
          out.push_back(static_cast<T>(d));
        }
        continue;
      }
      const long long v = detail::integer_from_bits(bits, t.size, t.is_signed);
      if (!t.is_signed && t.size == 8 && v < 0)
        cur_.fail_at_byte(p, "value too large in the " + std::string(what));
      out.push_back(static_cast<T>(v));
    }
    cur_.set_pos(p);
    return out;
  }

  void skip_values(const DataType& t, std::uint64_t n, std::string_view what) {
    check_count(t, n, what);
    if (!binary_) {
      for (std::uint64_t i = 0; i < n; ++i)
        (void)cur_.required_token(std::string("a value of the ") + std::string(what));
      return;
    }
    begin_binary();
    check_count(t, n, what);
    const std::uint64_t bytes = t.is_bit ? (n + 7) / 8 : n * static_cast<std::uint64_t>(t.size);
    cur_.set_pos(cur_.pos() + static_cast<std::size_t>(bytes));
  }

  void read_points() {
    const long long n = count("number of points");
    const DataType t = data_type();
    const auto xyz = read_values<double>(t, static_cast<std::uint64_t>(3 * n), "POINTS");
    cells_.points.resize(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < cells_.points.size(); ++i)
      cells_.points[i] = mesh::Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    for (const double v : xyz)
      if (!std::isfinite(v)) fail("non-finite point coordinate");
    have_points_ = true;
  }

  void read_cells() {
    const long long a = count("number of cells");
    const long long b = count("size of the cell list");
    // Version 5 files: "CELLS n_offsets n_connectivity", then OFFSETS and CONNECTIVITY arrays.
    // (A look-ahead: in a binary classic file this reads bytes that are then read again.)
    const TextCursor::Mark m = cur_.mark();
    {
      const std::string next = upper(cur_.token());
      if (next == "OFFSETS") {
        const DataType ot = data_type();
        cells_.offsets = read_values<std::int64_t>(ot, static_cast<std::uint64_t>(a), "OFFSETS");
        if (upper(cur_.required_token("CONNECTIVITY")) != "CONNECTIVITY")
          fail("expected CONNECTIVITY after the OFFSETS array");
        const DataType ct = data_type();
        cells_.connectivity =
            read_values<std::int64_t>(ct, static_cast<std::uint64_t>(b), "CONNECTIVITY");
        if (cells_.offsets.empty()) cells_.offsets.push_back(0);
        if (cells_.offsets.front() != 0 || cells_.offsets.back() != b)
          fail("OFFSETS must start at 0 and end at the connectivity size " + std::to_string(b));
        have_cells_ = true;
        return;
      }
      cur_.reset(m);
    }
    // Classic form: per cell its point count, then the point ids; b values in all.
    cells_.offsets.assign(1, 0);
    cells_.connectivity.clear();
    cells_.cell_lines.clear();
    const DataType int32{4, false, true, false};
    if (binary_) {
      const auto list = read_values<std::int64_t>(int32, static_cast<std::uint64_t>(b), "CELLS");
      std::size_t p = 0;
      for (long long c = 0; c < a; ++c) {
        if (p >= list.size()) fail("CELLS list ends after " + std::to_string(c) + " cells");
        const std::int64_t k = list[p++];
        if (k < 0 || k > static_cast<std::int64_t>(list.size() - p))
          fail("cell " + std::to_string(c) + " has an invalid point count " + std::to_string(k));
        cells_.connectivity.insert(cells_.connectivity.end(), list.begin() + static_cast<std::ptrdiff_t>(p),
                                   list.begin() + static_cast<std::ptrdiff_t>(p + static_cast<std::size_t>(k)));
        p += static_cast<std::size_t>(k);
        cells_.offsets.push_back(static_cast<std::int64_t>(cells_.connectivity.size()));
      }
      if (p != list.size()) fail("CELLS size " + std::to_string(b) + " does not match its cells");
    } else {
      check_count(int32, static_cast<std::uint64_t>(b), "CELLS");
      long long used = 0;
      cells_.cell_lines.reserve(static_cast<std::size_t>(a));
      for (long long c = 0; c < a; ++c) {
        (void)cur_.peek_char();
        cells_.cell_lines.push_back(cur_.line());
        const long long k = cur_.integer("the point count of a cell");
        if (k < 0 || k > b - used - 1)
          fail("invalid point count " + std::to_string(k) + " (CELLS declares " +
               std::to_string(b) + " values in all)");
        for (long long i = 0; i < k; ++i) cells_.connectivity.push_back(cur_.integer("a point index"));
        used += k + 1;
        cells_.offsets.push_back(static_cast<std::int64_t>(cells_.connectivity.size()));
      }
      if (used != b)
        fail("CELLS declares " + std::to_string(b) + " values, the cells hold " + std::to_string(used));
    }
    have_cells_ = true;
  }

  void read_cell_types() {
    const long long n = count("number of cell types");
    cells_.types = read_values<std::int64_t>(DataType{4, false, true, false},
                                             static_cast<std::uint64_t>(n), "CELL_TYPES");
    if (have_cells_ && static_cast<std::size_t>(n) + 1 != cells_.offsets.size())
      fail("CELL_TYPES has " + std::to_string(n) + " entries for " +
           std::to_string(cells_.offsets.size() - 1) + " cells");
    have_types_ = true;
  }

  bool is_patch_name(const std::string& name) const { return name == "patch" || name == "gmsh:physical"; }
  void keep_patch(const std::string& name, std::vector<std::int64_t> ids) {
    (name == "patch" ? patch_ : physical_) = std::move(ids);
  }

  void read_scalars() {
    need_data("SCALARS");
    const std::string name(cur_.required_token("an array name"));
    const DataType t = data_type();
    long long ncomp = 1;
    // The optional component count is on the same line.
    const TextCursor::Mark m = cur_.mark();
    const std::string_view rest = cur_.rest_of_line();
    cur_.reset(m);
    if (rest.find_first_not_of(" \t\r") != std::string_view::npos) ncomp = count("the component count");
    if (ncomp < 1 || ncomp > 4) fail("SCALARS component count must be 1 to 4");
    const TextCursor::Mark m2 = cur_.mark();
    if (upper(cur_.token()) == "LOOKUP_TABLE") (void)cur_.required_token("a lookup table name");
    else cur_.reset(m2);
    const auto n = static_cast<std::uint64_t>(ncomp * data_n_);
    if (data_is_cell_ && ncomp == 1 && is_patch_name(name))
      keep_patch(name, read_values<std::int64_t>(t, n, "patch array"));
    else
      skip_values(t, n, "SCALARS " + name);
  }

  void skip_attribute(int per_value) {
    need_data("attribute");
    const std::string name(cur_.required_token("an array name"));
    const DataType t = data_type();
    skip_values(t, static_cast<std::uint64_t>(per_value * data_n_), name);
  }

  void read_field() {
    (void)cur_.required_token("a field name");
    const long long n_arrays = count("the number of field arrays");
    for (long long i = 0; i < n_arrays; ++i) {
      std::string name(cur_.required_token("a field array name"));
      while (upper(name) == "METADATA") {
        skip_metadata();
        name = std::string(cur_.required_token("a field array name"));
      }
      if (name == "NULL_ARRAY") continue;
      const long long ncomp = count("the component count");
      const long long ntuples = count("the tuple count");
      const DataType t = data_type();
      if (ncomp * ntuples > static_cast<long long>(cur_.text().size())) fail("field array too large");
      const auto n = static_cast<std::uint64_t>(ncomp * ntuples);
      if (data_is_cell_ && ncomp == 1 && is_patch_name(name) &&
          ntuples + 1 == static_cast<long long>(cells_.offsets.size()))
        keep_patch(name, read_values<std::int64_t>(t, n, "patch array"));
      else
        skip_values(t, n, "field array " + name);
    }
  }

  // "METADATA" then lines up to an empty one (VTK 5.1 writes INFORMATION blocks there).
  void skip_metadata() {
    (void)cur_.rest_of_line();
    while (cur_.remaining() > 0) {
      const std::string_view line = cur_.rest_of_line();
      if (line.find_first_not_of(" \t\r") == std::string_view::npos) break;
    }
  }

  TextCursor cur_;
  std::filesystem::path file_;
  bool binary_ = false;
  bool past_binary_ = false;  // messages give byte offsets once binary data was read
  long long data_n_ = -1;
  bool data_is_cell_ = false;
  bool have_points_ = false, have_cells_ = false, have_types_ = false;
  VtkCells cells_;
  std::vector<std::int64_t> patch_, physical_;
};

}  // namespace

mesh::ElementBlock read_vtk_legacy(const std::filesystem::path& file) {
  const std::string text = detail::read_file_bytes(file);
  LegacyParser parser(text, file);
  return parser.parse();
}

void write_vtk_legacy(const std::filesystem::path& file, const mesh::Mesh& mesh,
                      std::span<const CellField> fields) {
  check_cell_fields(file, fields, mesh.n_cells());
  for (const CellField& f : fields)
    if (f.name.find_first_of(" \t\r\n") != std::string::npos)
      throw IoError(file.string() + ": cell field '" + f.name +
                    "': names in legacy VTK files cannot contain white space");
  using detail::append_number;
  std::string out;
  out += "# vtk DataFile Version 3.0\n";
  out += "flapsim mesh " + mesh.name() + "\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out += "POINTS " + std::to_string(mesh.n_points()) + " double\n";
  for (const mesh::Vec3& x : mesh.points()) {
    append_number(out, x.x());
    out += ' ';
    append_number(out, x.y());
    out += ' ';
    append_number(out, x.z());
    out += '\n';
  }
  const detail::VtkCellArrays a = detail::vtk_cell_arrays(mesh);
  // Polyhedra carry their face stream in place of the point list (VTK's legacy convention).
  std::size_t size = 0;
  std::string cells;
  std::int64_t face_begin = 0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) {
    const auto uc = static_cast<std::size_t>(c);
    // One CELLS entry: the count, then values [b, e) of `list`.
    auto append_entry = [&](const auto& list, std::int64_t b, std::int64_t e) {
      append_number(cells, static_cast<long long>(e - b));
      for (std::int64_t k = b; k < e; ++k) {
        cells += ' ';
        append_number(cells, static_cast<long long>(list[static_cast<std::size_t>(k)]));
      }
      size += static_cast<std::size_t>(e - b) + 1;
    };
    if (a.has_polyhedra && a.faceoffsets[uc] >= 0) {
      append_entry(a.faces, face_begin, a.faceoffsets[uc]);
      face_begin = a.faceoffsets[uc];
    } else {
      append_entry(a.connectivity, uc == 0 ? 0 : a.offsets[uc - 1], a.offsets[uc]);
    }
    cells += '\n';
  }
  out += "CELLS " + std::to_string(mesh.n_cells()) + " " + std::to_string(size) + "\n";
  out += cells;
  out += "CELL_TYPES " + std::to_string(mesh.n_cells()) + "\n";
  for (const std::uint8_t t : a.types) {
    append_number(out, static_cast<long long>(t));
    out += '\n';
  }
  if (!fields.empty()) {
    out += "CELL_DATA " + std::to_string(mesh.n_cells()) + "\n";
    out += "FIELD FieldData " + std::to_string(fields.size()) + "\n";
    for (const CellField& f : fields) {
      out += f.name;
      out += " " + std::to_string(f.components) + " " + std::to_string(mesh.n_cells()) + " double\n";
      for (std::size_t i = 0; i < f.values.size(); ++i) {
        append_number(out, f.values[i]);
        out += (i + 1) % static_cast<std::size_t>(f.components) == 0 ? '\n' : ' ';
      }
    }
  }
  detail::write_file_bytes(file, out);
}

}  // namespace flapsim::cfd::io
