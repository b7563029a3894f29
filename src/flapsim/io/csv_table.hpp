#pragma once
/// @file
/// Reads a numeric CSV table with a `name[unit]` header: the files flapsim writes (timeseries,
/// forces) and measured data in the same layout. Hand-written because Debian has no C++ CSV
/// library; the format is flapsim's own (one header line, comma separated, numbers only).

#include <optional>
#include <string>
#include <vector>

namespace flapsim::io {

/// A table: column headers as written and the values by column.
class CsvTable {
 public:
  /// Reads `file`. Throws IoError if it cannot be opened, ConfigError naming the file, line and
  /// column for a cell that is not a finite number or a row of the wrong length.
  static CsvTable read(const std::string& file);

  const std::string& file() const { return file_; }
  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& headers() const { return headers_; }

  /// Index of the column whose name (the header without its `[unit]`) is `name`; nullopt if none.
  std::optional<std::size_t> find(const std::string& name) const;
  /// Values of column `name` converted to SI `si_unit` from the unit of its header (e.g. a
  /// `lift[mN]` column read as N). Throws ConfigError naming the file and column if it is missing
  /// or its unit does not convert.
  std::vector<double> column(const std::string& name, const std::string& si_unit) const;
  /// The unit of column `index` as written in its header ("" if none).
  std::string unit(std::size_t index) const;

 private:
  std::string file_;
  std::vector<std::string> headers_;
  std::vector<std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

}  // namespace flapsim::io
