#include "flapsim/cfd/io/vtu.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "flapsim/cfd/io/text_cursor.hpp"
#include "flapsim/cfd/io/vtk_cells.hpp"

namespace flapsim::cfd::io {

namespace {

namespace pt = boost::property_tree;
using detail::TextCursor;

// ---- base64 (RFC 4648). VTK writes header and data as one stream, some writers as two
// separately padded streams: the decoder accepts '=' padding in the middle for that reason.

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// Decodes `in` (white space ignored); returns false on a character outside the alphabet.
// Written into a sized buffer (not push_back): data arrays of large meshes are 100s of MB.
bool base64_decode(std::string_view in, std::string& out) {
  static const auto table = [] {
    std::array<signed char, 256> t{};
    t.fill(-1);
    for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(kBase64[i])] = static_cast<signed char>(i);
    t[static_cast<unsigned char>(' ')] = t[static_cast<unsigned char>('\n')] = -2;
    t[static_cast<unsigned char>('\r')] = t[static_cast<unsigned char>('\t')] = -2;
    t[static_cast<unsigned char>('=')] = -3;
    return t;
  }();
  out.resize(in.size() / 4 * 3 + 3);
  char* o = out.data();
  std::uint32_t acc = 0;
  int n = 0;
  auto flush_partial = [&]() {
    if (n == 1) return false;
    if (n == 2) *o++ = static_cast<char>((acc >> 4) & 0xff);
    if (n == 3) {
      *o++ = static_cast<char>((acc >> 10) & 0xff);
      *o++ = static_cast<char>((acc >> 2) & 0xff);
    }
    acc = 0;
    n = 0;
    return true;
  };
  for (const char ch : in) {
    const int v = table[static_cast<unsigned char>(ch)];
    if (v >= 0) {
      acc = (acc << 6) | static_cast<std::uint32_t>(v);
      if (++n == 4) {
        o[0] = static_cast<char>((acc >> 16) & 0xff);
        o[1] = static_cast<char>((acc >> 8) & 0xff);
        o[2] = static_cast<char>(acc & 0xff);
        o += 3;
        acc = 0;
        n = 0;
      }
    } else if (v == -3) {
      if (!flush_partial()) return false;
    } else if (v == -1) {
      return false;
    }
  }
  if (!flush_partial()) return false;
  out.resize(static_cast<std::size_t>(o - out.data()));
  return true;
}

void base64_encode(std::string_view in, std::string& out) {
  const std::size_t start = out.size();
  out.resize(start + (in.size() + 2) / 3 * 4);
  char* o = out.data() + start;
  std::size_t i = 0;
  auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(in[k])); };
  for (; i + 3 <= in.size(); i += 3, o += 4) {
    const std::uint32_t v = (byte(i) << 16) | (byte(i + 1) << 8) | byte(i + 2);
    o[0] = kBase64[(v >> 18) & 63];
    o[1] = kBase64[(v >> 12) & 63];
    o[2] = kBase64[(v >> 6) & 63];
    o[3] = kBase64[v & 63];
  }
  if (i + 1 == in.size()) {
    const std::uint32_t v = byte(i) << 16;
    o[0] = kBase64[(v >> 18) & 63];
    o[1] = kBase64[(v >> 12) & 63];
    o[2] = o[3] = '=';
  } else if (i + 2 == in.size()) {
    const std::uint32_t v = (byte(i) << 16) | (byte(i + 1) << 8);
    o[0] = kBase64[(v >> 18) & 63];
    o[1] = kBase64[(v >> 12) & 63];
    o[2] = kBase64[(v >> 6) & 63];
    o[3] = '=';
  }
}

// ---- reading

struct NumType {
  int size = 0;
  bool is_real = false;
  bool is_signed = true;
};

bool parse_num_type(const std::string& name, NumType& t) {
  static const std::pair<const char*, NumType> table[] = {
      {"Int8", {1, false, true}},    {"UInt8", {1, false, false}},  {"Int16", {2, false, true}},
      {"UInt16", {2, false, false}}, {"Int32", {4, false, true}},   {"UInt32", {4, false, false}},
      {"Int64", {8, false, true}},   {"UInt64", {8, false, false}}, {"Float32", {4, true, true}},
      {"Float64", {8, true, true}},
  };
  for (const auto& [n, type] : table)
    if (name == n) {
      t = type;
      return true;
    }
  return false;
}

class VtuReader {
 public:
  explicit VtuReader(const std::filesystem::path& file) : file_(file), name_(file.string()) {}

  mesh::ElementBlock read() {
    std::string text = detail::read_file_bytes(file_);
    // Raw appended data is not XML: refuse it before the XML parser trips over the bytes.
    if (text.find("<AppendedData") != std::string::npos)
      fail("appended data (<AppendedData>) is not supported; write the file with inline "
           "ascii or binary DataArrays");
    pt::ptree tree;
    try {
      std::istringstream in(std::move(text));  // moved, not copied: large files are 100s of MB
      pt::read_xml(in, tree);
    } catch (const pt::xml_parser_error& e) {
      throw IoError(name_ + ":" + std::to_string(e.line()) + ": malformed XML: " + e.message());
    }
    const auto vtk = tree.get_child_optional("VTKFile");
    if (!vtk) fail("no VTKFile element");
    const std::string type = vtk->get("<xmlattr>.type", "");
    if (type != "UnstructuredGrid")
      fail("VTKFile type '" + type + "' is not supported: only UnstructuredGrid");
    if (vtk->get_optional<std::string>("<xmlattr>.compressor"))
      fail("compressed data (compressor=\"" + vtk->get("<xmlattr>.compressor", "") +
           "\") is not supported; write the file uncompressed");
    const std::string order = vtk->get("<xmlattr>.byte_order", "LittleEndian");
    if (order != "LittleEndian" && order != "BigEndian") fail("unknown byte_order '" + order + "'");
    swap_ = (order == "BigEndian") != (std::endian::native == std::endian::big);
    const std::string header = vtk->get("<xmlattr>.header_type", "UInt32");
    if (header == "UInt32") header_size_ = 4;
    else if (header == "UInt64") header_size_ = 8;
    else fail("unknown header_type '" + header + "'");

    const auto grid = vtk->get_child_optional("UnstructuredGrid");
    if (!grid) fail("no UnstructuredGrid element");
    detail::VtkCells cells;
    int piece_index = 0;
    for (const auto& [key, piece] : *grid) {
      if (key != "Piece") continue;
      read_piece(piece, piece_index++, cells);
    }
    if (piece_index == 0) fail("no Piece element");
    return detail::element_block_from_vtk(std::move(cells), file_.stem().string(), file_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw IoError(name_ + ": " + message); }

  long long count_attribute(const pt::ptree& e, const std::string& attr, const std::string& where) const {
    const std::string s = e.get("<xmlattr>." + attr, "");
    long long v = 0;
    if (!detail::parse_int(s, v) || v < 0 || v > std::numeric_limits<mesh::Index>::max())
      fail(where + ": invalid " + attr + " '" + TextCursor::shorten(s) + "'");
    return v;
  }

  // The DataArray child of `parent` with Name = name (or the first one when name is empty).
  const pt::ptree* find_array(const pt::ptree& parent, const std::string& name) const {
    for (const auto& [key, child] : parent)
      if (key == "DataArray" && (name.empty() || child.get("<xmlattr>.Name", "") == name))
        return &child;
    return nullptr;
  }

  // Decodes a DataArray of `expected` values (components included) as T.
  template <class T>
  std::vector<T> decode(const pt::ptree& da, std::size_t expected, const std::string& where) const {
    NumType t;
    const std::string type = da.get("<xmlattr>.type", "");
    if (!parse_num_type(type, t)) fail(where + ": unsupported DataArray type '" + type + "'");
    const std::string format = da.get("<xmlattr>.format", "");
    std::vector<T> out;
    if (format == "ascii") {
      const std::string& text = da.data();
      if (expected > text.size() / 2 + 1)
        fail(where + ": " + std::to_string(expected) + " values declared, the text holds fewer");
      out.reserve(expected);
      TextCursor cur(text, file_);
      while (!cur.at_end()) {
        const std::string_view tok = cur.token();
        if (out.size() == expected) fail(where + ": more values than the " + std::to_string(expected) + " expected");
        T value{};
        if (!detail::parse_value(tok, value))
          fail(where + (std::is_integral_v<T> ? ": expected an integer, found '" : ": expected a number, found '") +
               TextCursor::shorten(tok) + "'");
        out.push_back(value);
      }
      if (out.size() != expected)
        fail(where + ": " + std::to_string(out.size()) + " values, expected " + std::to_string(expected));
      return out;
    }
    if (format == "appended") fail(where + ": appended data is not supported");
    if (format != "binary") fail(where + ": unknown DataArray format '" + format + "'");
    std::string bytes;
    if (!base64_decode(da.data(), bytes)) fail(where + ": invalid base64 data");
    if (bytes.size() < static_cast<std::size_t>(header_size_))
      fail(where + ": binary data shorter than its header");
    const std::uint64_t nbytes = read_uint(bytes.data(), header_size_);
    if (nbytes > bytes.size() - static_cast<std::size_t>(header_size_))
      fail(where + ": header declares " + std::to_string(nbytes) + " bytes, the data holds " +
           std::to_string(bytes.size() - static_cast<std::size_t>(header_size_)));
    if (nbytes != static_cast<std::uint64_t>(expected) * static_cast<std::uint64_t>(t.size))
      fail(where + ": " + std::to_string(nbytes) + " bytes of data for " + std::to_string(expected) +
           " values of " + type);
    out.reserve(expected);
    const char* p = bytes.data() + header_size_;
    for (std::size_t i = 0; i < expected; ++i, p += t.size) {
      const std::uint64_t bits = read_uint(p, t.size);
      if (t.is_real) {
        const double d = detail::real_from_bits(bits, t.size);
        if constexpr (std::is_integral_v<T>) {
          if (!(d == std::floor(d) && std::fabs(d) < 9e15))
            fail(where + ": expected integers, found " + std::to_string(d));
        }
        out.push_back(static_cast<T>(d));
      } else {
        const long long v = detail::integer_from_bits(bits, t.size, t.is_signed);
        if (!t.is_signed && t.size == 8 && v < 0) fail(where + ": value out of range");
        out.push_back(static_cast<T>(v));
      }
    }
    return out;
  }

  // An unsigned integer of `size` bytes in the file's byte order.
  std::uint64_t read_uint(const char* p, int size) const {
    std::uint64_t v = 0;
    const bool little = (std::endian::native == std::endian::little) != swap_;
    for (int k = 0; k < size; ++k) {
      const auto b = static_cast<std::uint64_t>(static_cast<unsigned char>(p[little ? size - 1 - k : k]));
      v = (v << 8) | b;
    }
    return v;
  }

  void read_piece(const pt::ptree& piece, int index, detail::VtkCells& cells) const {
    const std::string where = "Piece " + std::to_string(index);
    const long long n_points = count_attribute(piece, "NumberOfPoints", where);
    const long long n_cells = count_attribute(piece, "NumberOfCells", where);
    const auto point_base = static_cast<std::int64_t>(cells.points.size());
    const auto conn_base = static_cast<std::int64_t>(cells.connectivity.size());

    const auto points = piece.get_child_optional("Points");
    const pt::ptree* pda = points ? find_array(*points, "") : nullptr;
    if (!pda) fail(where + ": no Points DataArray");
    if (pda->get("<xmlattr>.NumberOfComponents", "1") != "3")
      fail(where + ": Points must have 3 components");
    const auto xyz = decode<double>(*pda, static_cast<std::size_t>(3 * n_points), where + ", Points");
    for (long long i = 0; i < n_points; ++i) {
      const auto k = static_cast<std::size_t>(3 * i);
      if (!std::isfinite(xyz[k]) || !std::isfinite(xyz[k + 1]) || !std::isfinite(xyz[k + 2]))
        fail(where + ", Points: non-finite coordinate of point " + std::to_string(i));
      cells.points.emplace_back(xyz[k], xyz[k + 1], xyz[k + 2]);
    }

    const auto cell_el = piece.get_child_optional("Cells");
    if (!cell_el) fail(where + ": no Cells element");
    const pt::ptree* oda = find_array(*cell_el, "offsets");
    const pt::ptree* cda = find_array(*cell_el, "connectivity");
    const pt::ptree* tda = find_array(*cell_el, "types");
    if (!oda || !cda || !tda) fail(where + ": Cells needs connectivity, offsets and types arrays");
    const auto types = decode<std::int64_t>(*tda, static_cast<std::size_t>(n_cells), where + ", types");
    const auto offsets = decode<std::int64_t>(*oda, static_cast<std::size_t>(n_cells), where + ", offsets");
    const std::int64_t n_conn = offsets.empty() ? 0 : offsets.back();
    if (n_conn < 0 || n_conn > static_cast<std::int64_t>(cda->data().size()))
      fail(where + ", offsets: last offset " + std::to_string(n_conn) + " is not a connectivity size");
    const auto conn = decode<std::int64_t>(*cda, static_cast<std::size_t>(n_conn), where + ", connectivity");
    std::int64_t prev = 0;
    for (long long c = 0; c < n_cells; ++c) {
      const std::int64_t o = offsets[static_cast<std::size_t>(c)];
      if (o < prev) fail(where + ", offsets: decreasing at cell " + std::to_string(c));
      prev = o;
      cells.offsets.push_back(conn_base + o);
      cells.types.push_back(types[static_cast<std::size_t>(c)]);
    }
    for (const std::int64_t v : conn) {
      if (v < 0 || v >= n_points)
        fail(where + ", connectivity: point index " + std::to_string(v) + " outside 0.." +
             std::to_string(n_points - 1));
      cells.connectivity.push_back(point_base + v);
    }

    // Patch ids: "patch" first, else "gmsh:physical"; missing in one piece means missing.
    std::vector<std::int64_t> patch;
    if (const auto cd = piece.get_child_optional("CellData")) {
      for (const char* name : {"patch", "gmsh:physical"}) {
        const pt::ptree* a = find_array(*cd, name);
        if (a && a->get("<xmlattr>.NumberOfComponents", "1") == "1") {
          patch = decode<std::int64_t>(*a, static_cast<std::size_t>(n_cells),
                                       where + ", CellData " + name);
          break;
        }
      }
    }
    if (index == 0 || !cells.patch_ids.empty()) {
      if (patch.empty()) cells.patch_ids.clear();
      else cells.patch_ids.insert(cells.patch_ids.end(), patch.begin(), patch.end());
    }
  }

  std::filesystem::path file_;
  std::string name_;
  bool swap_ = false;
  int header_size_ = 4;
};

// ---- writing

std::string xml_escape(std::string_view s) {
  std::string out;
  for (const char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

// One inline binary DataArray: UInt64 byte count, then the values in native byte order, as
// one base64 stream (as VTK writes it). The values are encoded in place, without a copy.
template <class T>
void append_array(std::string& out, const char* type, const std::string& name, int components,
                  std::span<const T> values) {
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += xml_escape(name);
  out += '"';
  if (components != 1) {
    out += " NumberOfComponents=\"";
    out += std::to_string(components);
    out += '"';
  }
  out += " format=\"binary\">\n          ";
  const std::uint64_t nbytes = values.size() * sizeof(T);
  const auto* data = reinterpret_cast<const char*>(values.data());
  // 8 header bytes + 1 data byte fill three base64 groups; the rest continues group-aligned.
  char head[9];
  std::memcpy(head, &nbytes, 8);
  const std::size_t first = nbytes > 0 ? 1 : 0;
  if (first) head[8] = data[0];
  base64_encode(std::string_view(head, 8 + first), out);
  if (nbytes > 1) base64_encode(std::string_view(data + 1, nbytes - 1), out);
  out += "\n        </DataArray>\n";
}

}  // namespace

mesh::ElementBlock read_vtu(const std::filesystem::path& file) { return VtuReader(file).read(); }

void write_vtu(const std::filesystem::path& file, const mesh::Mesh& mesh,
               std::span<const CellField> fields) {
  check_cell_fields(file, fields, mesh.n_cells());
  const detail::VtkCellArrays a = detail::vtk_cell_arrays(mesh);
  std::vector<double> xyz;
  xyz.reserve(3 * mesh.points().size());
  for (const mesh::Vec3& x : mesh.points()) xyz.insert(xyz.end(), {x.x(), x.y(), x.z()});

  // Written array by array: the encoding of one array is in memory at a time, not the file's.
  std::ofstream os(file, std::ios::binary | std::ios::trunc);
  if (!os) throw IoError(file.string() + ": cannot open file for writing");
  std::string out;
  const auto flush = [&] {
    os.write(out.data(), static_cast<std::streamsize>(out.size()));
    out.clear();
  };
  const auto put_array = [&](const char* type, const std::string& name, int components, const auto& values) {
    append_array<typename std::decay_t<decltype(values)>::value_type>(out, type, name, components, values);
    flush();
  };
  out += "<?xml version=\"1.0\"?>\n<!-- written by flapsim: mesh '" + xml_escape(mesh.name()) +
         "' -->\n";
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
  out += std::endian::native == std::endian::big ? "BigEndian" : "LittleEndian";
  out += "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(mesh.n_points()) + "\" NumberOfCells=\"" +
         std::to_string(mesh.n_cells()) + "\">\n";
  out += "      <Points>\n";
  put_array("Float64", "Points", 3, xyz);
  out += "      </Points>\n      <Cells>\n";
  put_array("Int64", "connectivity", 1, a.connectivity);
  put_array("Int64", "offsets", 1, a.offsets);
  put_array("UInt8", "types", 1, a.types);
  if (a.has_polyhedra) {
    put_array("Int64", "faces", 1, a.faces);
    put_array("Int64", "faceoffsets", 1, a.faceoffsets);
  }
  out += "      </Cells>\n";
  if (!fields.empty()) {
    out += "      <CellData>\n";
    for (const CellField& f : fields) put_array("Float64", f.name, f.components, f.values);
    out += "      </CellData>\n";
  }
  out += "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  flush();
  os.flush();
  if (!os) throw IoError(file.string() + ": write failed");
}

PvdWriter::PvdWriter(std::filesystem::path pvd_file) : path_(std::move(pvd_file)) { rewrite(); }

void PvdWriter::add(double time, const std::filesystem::path& vtu_file_relative) {
  entries_.emplace_back(time, vtu_file_relative.generic_string());
  rewrite();
}

void PvdWriter::rewrite() const {
  std::string out = "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const auto& [time, file] : entries_) {
    out += "    <DataSet timestep=\"";
    detail::append_number(out, time);
    out += "\" group=\"\" part=\"0\" file=\"" + xml_escape(file) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  // Write beside the target and rename: a reader (or a crash) never sees half a file.
  std::filesystem::path tmp = path_;
  tmp += ".tmp";
  detail::write_file_bytes(tmp, out);
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw IoError(path_.string() + ": cannot replace the collection file: " + ec.message());
}

}  // namespace flapsim::cfd::io
