#pragma once
/// @file
/// Restart files: named arrays of numbers and texts in one HDF5 file (`h5dump` and h5py read
/// them), written atomically: into `<file>.tmp`, flushed to the disk (fsync), then renamed over
/// `<file>`, so that a run killed at any moment leaves the last complete checkpoint. Names with
/// '/' are paths of groups ("flow/velocity").
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace flapsim::cfd::io {

/// Writes a checkpoint; nothing reaches `file` before commit().
class CheckpointWriter {
 public:
  /// Creates `<file>.tmp`; IoError if it cannot.
  explicit CheckpointWriter(std::filesystem::path file);
  /// An uncommitted file is removed.
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void put(const std::string& name, std::span<const double> values);
  void put(const std::string& name, std::span<const std::int64_t> values);
  void put(const std::string& name, double value);
  void put_text(const std::string& name, const std::string& text);
  /// Closes the file, flushes it to the disk and renames it over `file`. IoError on failure.
  void commit();

 private:
  std::filesystem::path file_, tmp_;
  std::int64_t h5_ = -1;
};

/// Reads a checkpoint; every missing or malformed entry is an IoError naming the file and entry.
class CheckpointReader {
 public:
  explicit CheckpointReader(std::filesystem::path file);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  bool has(const std::string& name) const;
  std::vector<double> doubles(const std::string& name) const;
  std::vector<std::int64_t> integers(const std::string& name) const;
  /// A one-element array as a number (IoError for any other length).
  double number(const std::string& name) const;
  std::string text(const std::string& name) const;
  const std::filesystem::path& path() const { return file_; }

 private:
  std::filesystem::path file_;
  std::int64_t h5_ = -1;
};

}  // namespace flapsim::cfd::io
