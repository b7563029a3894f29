#include "flapsim/io/csv_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "flapsim/core/error.hpp"
#include "flapsim/core/units.hpp"

namespace flapsim::io {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string strip(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

std::string base_name(const std::string& header) { return strip(header.substr(0, header.find('['))); }

}  // namespace

CsvTable CsvTable::read(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("{}: cannot open", file));
  CsvTable t;
  t.file_ = file;
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(fmt::format("{}: empty file (expected a name[unit] header)", file));
  for (const auto& h : split(line)) t.headers_.push_back(strip(h));
  t.columns_.resize(t.headers_.size());
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (strip(line).empty()) continue;
    const auto cells = split(line);
    if (cells.size() != t.headers_.size())
      throw ConfigError(fmt::format("{}:{}: {} values for {} columns", file, line_no, cells.size(), t.headers_.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto v = units::parse_number(cells[c]);
      if (!v || !std::isfinite(*v))
        throw ConfigError(fmt::format("{}:{}: column '{}': '{}' is not a finite number", file, line_no,
                                      t.headers_[c], strip(cells[c])));
      t.columns_[c].push_back(*v);
    }
    ++t.rows_;
  }
  return t;
}

std::optional<std::size_t> CsvTable::find(const std::string& name) const {
  for (std::size_t c = 0; c < headers_.size(); ++c)
    if (base_name(headers_[c]) == name) return c;
  return std::nullopt;
}

std::string CsvTable::unit(std::size_t index) const {
  const std::string& h = headers_.at(index);
  const auto a = h.find('['), b = h.rfind(']');
  return a == std::string::npos || b == std::string::npos || b < a ? std::string() : h.substr(a + 1, b - a - 1);
}

std::vector<double> CsvTable::column(const std::string& name, const std::string& si_unit) const {
  const auto c = find(name);
  if (!c)
    throw ConfigError(fmt::format("{}: no column '{}' (columns: {})", file_, name, fmt::join(headers_, ", ")));
  const std::string u = unit(*c);
  double factor = 1.0;
  if (!u.empty() && u != si_unit && !(u == "1" && si_unit == "rad")) {
    try {
      factor = units::to_si("1 " + u, units::Dimension{si_unit});
    } catch (const std::exception& e) {
      throw ConfigError(fmt::format("{}: column '{}': unit '{}' is not a {}: {}", file_, headers_[*c], u, si_unit, e.what()));
    }
  }
  std::vector<double> v = columns_[*c];
  for (double& x : v) x *= factor;
  return v;
}

}  // namespace flapsim::io
