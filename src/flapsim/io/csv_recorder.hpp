#pragma once
/// @file
/// Streams rows of numbers to a CSV file with a `name[unit]` header, flushing at the first row
/// written half a second or more after the last flush (and at 1 MiB), so that a run that fails
/// or is killed leaves what it computed on disk.

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace flapsim::io {

/// Cuts a run's text file back to its length at a checkpoint (`bytes`), so that a restarted run
/// continues it. IoError, the file untouched, if it is shorter or does not start with `header`
/// (another run's file).
void cut_back_to_checkpoint(const std::string& path, long bytes, const std::string& header);

class CsvRecorder {
 public:
  /// Opens (truncates) `path` and writes the header. Throws IoError if it cannot.
  CsvRecorder(const std::string& path, const std::vector<std::string>& columns);
  /// Where a restarted run takes up a file: its length and rows at the checkpoint.
  struct Resume {
    long bytes = 0;
    long rows = 0;
  };
  /// Continues `path` as it was at a checkpoint: cut back to `at.bytes` (what was written after
  /// the checkpoint is dropped), the rows appended from there. IoError if the file is shorter or
  /// its header is not `columns`.
  CsvRecorder(const std::string& path, const std::vector<std::string>& columns, Resume at);
  ~CsvRecorder();
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  /// Appends one row (shortest decimal form that reads back to the same double). Refuses non-finite values so
  /// that no NaN is written silently: throws SimulationError naming the column.
  void write(const std::vector<double>& row);
  void flush();
  long rows() const { return rows_; }
  /// Where the file stands after flush(): for a restart file.
  Resume position() const { return {bytes_, rows_}; }

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<std::string> columns_;
  std::string buffer_;
  long rows_ = 0;
  long bytes_ = 0;  ///< bytes written or buffered, header included
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace flapsim::io
