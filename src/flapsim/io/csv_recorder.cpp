#include "flapsim/io/csv_recorder.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <cstring>
#include <filesystem>

#include "flapsim/core/error.hpp"

namespace flapsim::io {

CsvRecorder::CsvRecorder(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns), last_flush_(std::chrono::steady_clock::now()) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr)
    throw IoError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  buffer_ = fmt::format("{}\n", fmt::join(columns, ","));
  bytes_ = static_cast<long>(buffer_.size());
  flush();
}

void cut_back_to_checkpoint(const std::string& path, long bytes, const std::string& header) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || static_cast<long>(size) < bytes || bytes < static_cast<long>(header.size()))
    throw IoError(fmt::format("{}: shorter than at the checkpoint ({} bytes): cannot restart", path, bytes));
  // The header first: a file of other columns is refused untouched.
  std::string head(header.size(), '\0');
  std::FILE* in = std::fopen(path.c_str(), "r");
  const bool same = in != nullptr && std::fread(head.data(), 1, head.size(), in) == head.size() && head == header;
  if (in != nullptr) std::fclose(in);
  if (!same) throw IoError(fmt::format("{}: its columns are not those of this run: cannot restart", path));
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(bytes), ec);
  if (ec) throw IoError(fmt::format("{}: cannot cut back to the checkpoint: {}", path, ec.message()));
}

CsvRecorder::CsvRecorder(const std::string& path, const std::vector<std::string>& columns, Resume at)
    : path_(path), columns_(columns), rows_(at.rows), bytes_(at.bytes), last_flush_(std::chrono::steady_clock::now()) {
  cut_back_to_checkpoint(path, at.bytes, fmt::format("{}\n", fmt::join(columns, ",")));
  file_ = std::fopen(path.c_str(), "a");
  if (file_ == nullptr) throw IoError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
}

CsvRecorder::~CsvRecorder() {
  if (file_ != nullptr) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    std::fclose(file_);
  }
}

void CsvRecorder::write(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error(fmt::format("{}: row of {} values for {} columns", path_, row.size(),
                                       columns_.size()));
  // Check the whole row first: a refused row leaves nothing behind, not half a line.
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (!std::isfinite(row[i])) {
      flush();
      throw SimulationError(fmt::format("{}: non-finite value in column {} at row {}", path_,
                                        i < columns_.size() ? columns_[i] : "?", rows_ + 1));
    }
  }
  // Shortest round-trip form; std::to_chars into one stack buffer per row, appended once (fmt
  // through a back_inserter grew the string per character: a fifth of a 1 s flight's run time).
  char line[32 * 64];
  std::size_t n = 0;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (n + 32 > sizeof line) buffer_.append(line, n), bytes_ += static_cast<long>(n), n = 0;
    if (i > 0) line[n++] = ',';
    n = static_cast<std::size_t>(std::to_chars(line + n, line + sizeof line, row[i]).ptr - line);
  }
  line[n++] = '\n';
  buffer_.append(line, n);
  bytes_ += static_cast<long>(n);
  ++rows_;
  // The clock on every row (tens of ns beside the microseconds of formatting it): a slow writer,
  // one row a flow step, must reach the disk as often as a fast one.
  if (buffer_.size() > (1u << 20) || std::chrono::steady_clock::now() - last_flush_ >= std::chrono::milliseconds(500))
    flush();
}

void CsvRecorder::flush() {
  if (file_ == nullptr) return;
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw IoError(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
  buffer_.clear();
  std::fflush(file_);
  last_flush_ = std::chrono::steady_clock::now();
}

}  // namespace flapsim::io
