#include "flapsim/cfd/io/plot3d_reader.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "flapsim/cfd/io/text_cursor.hpp"
#include "flapsim/cfd/mesh/structured.hpp"

namespace flapsim::cfd::io {

namespace {

using detail::TextCursor;

struct BlockDims {
  std::array<long long, 3> n{1, 1, 1};
  long long points() const { return n[0] * n[1] * n[2]; }
};

// Integers of one line; false if a token is not an integer.
bool line_integers(std::string_view line, std::vector<long long>& out) {
  out.clear();
  TextCursor c(line, {});
  while (!c.at_end()) {
    long long v = 0;
    if (!detail::parse_int(c.token(), v)) return false;
    out.push_back(v);
  }
  return true;
}

std::string block_name(const std::filesystem::path& file, std::size_t b) {
  return file.stem().string() + ":" + std::to_string(b);
}

// Checks dimensions before anything is allocated: at least 2 points along i and j, and no
// more points than `max_points` (what the rest of the file can hold).
template <class Fail>
void check_dims(const std::vector<BlockDims>& dims, int d, long long max_points, Fail&& fail) {
  long long total = 0;
  for (std::size_t b = 0; b < dims.size(); ++b) {
    const auto& n = dims[b].n;
    if (n[0] < 2 || n[1] < 2 || n[2] < 1 || (d == 2 && n[2] != 1))
      fail("block " + std::to_string(b) + ": invalid dimensions " + std::to_string(n[0]) + " x " +
           std::to_string(n[1]) + (d == 3 ? " x " + std::to_string(n[2]) : std::string()) +
           " (at least 2 points along i and j)");
    if (n[0] > max_points || n[1] > max_points || n[2] > max_points ||
        dims[b].points() > max_points - total)
      fail("block " + std::to_string(b) + ": dimensions " + std::to_string(n[0]) + " x " +
           std::to_string(n[1]) + " x " + std::to_string(n[2]) +
           " need more points than the file holds");
    total += dims[b].points();
  }
}

mesh::ElementBlock make_block(const std::filesystem::path& file, std::size_t b,
                              const BlockDims& dims, std::vector<mesh::Vec3> points) {
  return mesh::structured_block(block_name(file, b), static_cast<int>(dims.n[0]),
                                static_cast<int>(dims.n[1]), static_cast<int>(dims.n[2]),
                                std::move(points));
}

// ---- formatted

std::vector<mesh::ElementBlock> read_formatted(std::string_view text,
                                               const std::filesystem::path& file) {
  TextCursor cur(text, file);
  std::vector<long long> ints;
  (void)cur.peek_char();  // to the first non-blank line
  const long first_line = cur.line();
  std::string_view line = cur.rest_of_line();
  if (!line_integers(line, ints) || ints.empty() || ints.size() > 3)
    throw IoError(file.string() + ":" + std::to_string(first_line) +
                  ": expected the block count or the dimensions of a single block on the first "
                  "line");
  auto fail_at = [&](long ln, const std::string& m) -> void {
    throw IoError(file.string() + ":" + std::to_string(ln) + ": " + m);
  };
  long long n_blocks = 1;
  int d = 0;
  std::vector<BlockDims> dims;
  if (ints.size() >= 2) {  // single block: its dimensions on the first line
    d = static_cast<int>(ints.size());
    dims.resize(1);
    for (int k = 0; k < d; ++k) dims[0].n[static_cast<std::size_t>(k)] = ints[static_cast<std::size_t>(k)];
  } else {
    n_blocks = ints[0];
    if (n_blocks < 1 || n_blocks > static_cast<long long>(text.size()) / 4)
      fail_at(first_line, "invalid block count " + std::to_string(n_blocks));
    (void)cur.peek_char();
    const long dim_line = cur.line();
    line = cur.rest_of_line();
    if (!line_integers(line, ints) || ints.empty())
      fail_at(dim_line, "expected block dimensions (integers)");
    const auto k = static_cast<long long>(ints.size());
    // The line holds all blocks' dimensions or one block's (written one block per line).
    if (k == 3 * n_blocks || k == 3) d = 3;
    else if (k == 2 * n_blocks || k == 2) d = 2;
    else
      fail_at(dim_line, "cannot tell 2D from 3D: " + std::to_string(k) + " integers on the "
              "first dimension line for " + std::to_string(n_blocks) + " blocks (expected " +
              std::to_string(2 * n_blocks) + " or " + std::to_string(3 * n_blocks) +
              ", or 2 or 3 per line)");
    dims.resize(static_cast<std::size_t>(n_blocks));
    std::size_t used = 0;
    for (std::size_t b = 0; b < dims.size(); ++b)
      for (int j = 0; j < d; ++j) {
        long long v;
        if (used < ints.size()) v = ints[used++];
        else v = cur.integer("a block dimension");
        dims[b].n[static_cast<std::size_t>(j)] = v;
      }
  }
  // Each coordinate takes at least two characters ("0 ").
  const long long max_points = static_cast<long long>(cur.remaining()) / (2LL * d) + 1;
  check_dims(dims, d, max_points, [&](const std::string& m) { cur.fail(m); });

  std::vector<mesh::ElementBlock> blocks;
  for (std::size_t b = 0; b < dims.size(); ++b) {
    const auto n = static_cast<std::size_t>(dims[b].points());
    std::vector<mesh::Vec3> points(n, mesh::Vec3::Zero());
    for (int k = 0; k < d; ++k)
      for (std::size_t i = 0; i < n; ++i) {
        const double v = cur.real("a coordinate of block " + std::to_string(b));
        if (!std::isfinite(v)) cur.fail("non-finite coordinate in block " + std::to_string(b));
        points[i][k] = v;
      }
    blocks.push_back(make_block(file, b, dims[b], std::move(points)));
  }
  if (!cur.at_end())
    cur.fail("unexpected data after the last block (iblank arrays and function files are not "
             "supported)");
  return blocks;
}

// ---- unformatted (Fortran sequential records)

class RecordReader {
 public:
  RecordReader(std::string_view data, const std::filesystem::path& file, bool little)
      : data_(data), file_(file.string()), little_(little) {}

  [[noreturn]] void fail(std::size_t at, const std::string& m) const {
    throw IoError(file_ + ": byte offset " + std::to_string(at) + ": " + m);
  }
  bool at_end() const { return pos_ >= data_.size(); }
  std::size_t pos() const { return pos_; }

  std::uint32_t u32(std::size_t at) const {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const auto b = static_cast<std::uint32_t>(static_cast<unsigned char>(data_[at + (little_ ? 3 - k : k)]));
      v = (v << 8) | b;
    }
    return v;
  }
  std::uint64_t u64(std::size_t at) const {
    const std::uint64_t a = u32(at), b = u32(at + 4);
    return little_ ? (b << 32) | a : (a << 32) | b;
  }

  // The next record's payload: [len][payload][len].
  std::string_view record(const std::string& what) {
    if (data_.size() - pos_ < 4) fail(pos_, "file ends before the " + what + " record");
    const std::uint32_t len = u32(pos_);
    if (len > data_.size() - pos_ - 4 || data_.size() - pos_ - 4 - len < 4)
      fail(pos_, "the " + what + " record declares " + std::to_string(len) +
                     " bytes, more than the file holds");
    if (u32(pos_ + 4 + len) != len)
      fail(pos_ + 4 + len, "record markers of the " + what + " record do not match");
    std::string_view payload = data_.substr(pos_ + 4, len);
    record_start_ = pos_ + 4;
    pos_ += 8 + len;
    return payload;
  }
  std::size_t record_start() const { return record_start_; }

  std::int32_t i32_in(std::string_view rec, std::size_t k) const {
    return static_cast<std::int32_t>(u32(static_cast<std::size_t>(rec.data() - data_.data()) + 4 * k));
  }
  double real_in(std::string_view rec, std::size_t k, int size) const {
    const auto at = static_cast<std::size_t>(rec.data() - data_.data()) + static_cast<std::size_t>(size) * k;
    if (size == 4) {
      const std::uint32_t b = u32(at);
      float f;
      std::memcpy(&f, &b, 4);
      return f;
    }
    const std::uint64_t b = u64(at);
    double v;
    std::memcpy(&v, &b, 8);
    return v;
  }

 private:
  std::string_view data_;
  std::string file_;
  bool little_;
  std::size_t pos_ = 0, record_start_ = 0;
};

// A Fortran file starts with a 4, 8 or 12 byte record (block count, 2D or 3D dimensions)
// framed by equal markers: that frame tells it from text and gives the byte order.
bool detect_unformatted(std::string_view data, bool& little) {
  if (data.size() < 8) return false;
  for (const bool le : {true, false}) {
    RecordReader r(data, {}, le);
    const std::uint32_t len = r.u32(0);
    if ((len == 4 || len == 8 || len == 12) && data.size() >= 8 + len && r.u32(4 + len) == len) {
      little = le;
      return true;
    }
  }
  return false;
}

std::vector<mesh::ElementBlock> read_unformatted(std::string_view data,
                                                 const std::filesystem::path& file, bool little) {
  RecordReader r(data, file, little);
  std::string_view rec = r.record("first");
  long long n_blocks = 1;
  std::vector<BlockDims> dims;
  int d = 0;
  if (rec.size() == 4) {
    n_blocks = r.i32_in(rec, 0);
    if (n_blocks < 1 || n_blocks > static_cast<long long>(data.size()) / 8)
      r.fail(r.record_start(), "invalid block count " + std::to_string(n_blocks));
    rec = r.record("dimensions");
    if (static_cast<long long>(rec.size()) == 12 * n_blocks) d = 3;
    else if (static_cast<long long>(rec.size()) == 8 * n_blocks) d = 2;
    else
      r.fail(r.record_start(), "dimension record of " + std::to_string(rec.size()) +
                                   " bytes for " + std::to_string(n_blocks) + " blocks");
  } else {
    d = static_cast<int>(rec.size() / 4);
  }
  const std::size_t dims_at = r.record_start();
  dims.resize(static_cast<std::size_t>(n_blocks));
  for (std::size_t b = 0; b < dims.size(); ++b)
    for (int k = 0; k < d; ++k)
      dims[b].n[static_cast<std::size_t>(k)] = r.i32_in(rec, b * static_cast<std::size_t>(d) + static_cast<std::size_t>(k));
  check_dims(dims, d, static_cast<long long>(data.size()) / (4LL * d) + 1,
             [&](const std::string& m) { r.fail(dims_at, m); });

  std::vector<mesh::ElementBlock> blocks;
  for (std::size_t b = 0; b < dims.size(); ++b) {
    const auto n = static_cast<std::size_t>(dims[b].points());
    std::vector<mesh::Vec3> points(n, mesh::Vec3::Zero());
    const std::string what = "coordinates of block " + std::to_string(b);
    rec = r.record(what);
    const std::size_t len = rec.size(), dn = static_cast<std::size_t>(d) * n;
    int size = 0;
    if (len == 8 * dn || len == 8 * dn + 4 * n) size = 8;       // float64 [+ iblank]
    else if (len == 4 * dn || len == 4 * dn + 4 * n) size = 4;  // float32 [+ iblank]
    if (size > 0) {
      for (int k = 0; k < d; ++k)
        for (std::size_t i = 0; i < n; ++i)
          points[i][k] = r.real_in(rec, static_cast<std::size_t>(k) * n + i, size);
    } else if (len == 8 * n || len == 4 * n) {  // one record per coordinate
      size = len == 8 * n ? 8 : 4;
      for (int k = 0; k < d; ++k) {
        if (k > 0) rec = r.record(what);
        if (rec.size() != static_cast<std::size_t>(size) * n)
          r.fail(r.record_start(), "record of " + std::to_string(rec.size()) + " bytes for " +
                                       std::to_string(n) + " coordinates of block " + std::to_string(b));
        for (std::size_t i = 0; i < n; ++i) points[i][k] = r.real_in(rec, i, size);
      }
    } else {
      r.fail(r.record_start(), "record of " + std::to_string(len) + " bytes does not fit " +
                                   std::to_string(n) + " points of block " + std::to_string(b));
    }
    for (const mesh::Vec3& x : points)
      if (!x.allFinite()) r.fail(r.record_start(), "non-finite coordinate in block " + std::to_string(b));
    blocks.push_back(make_block(file, b, dims[b], std::move(points)));
  }
  if (!r.at_end()) r.fail(r.pos(), "unexpected data after the last block");
  return blocks;
}

}  // namespace

std::vector<mesh::ElementBlock> read_plot3d(const std::filesystem::path& file) {
  const std::string data = detail::read_file_bytes(file);
  bool little = true;
  if (detect_unformatted(data, little)) return read_unformatted(data, file, little);
  if (data.find('\0') != std::string::npos)
    throw IoError(file.string() + ": binary data that is not a Fortran unformatted Plot3D file");
  return read_formatted(data, file);
}

}  // namespace flapsim::cfd::io
