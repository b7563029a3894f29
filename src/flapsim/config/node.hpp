#pragma once
/// @file
/// A validating view of a YAML case: typed, unit-aware getters that name file:line and key in
/// every error, record each resolved value (in SI, defaults included) for summary.json, and
/// reject keys that nothing read.

#include <yaml-cpp/yaml.h>

#include <array>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "flapsim/core/units.hpp"

namespace flapsim::config {

/// Where a case came from: the file name and the `--set` overrides applied to it.
struct Source {
  std::string file;
  std::map<std::string, std::string> overrides;  ///< dotted key -> value as given on the CLI
};

/// What a case resolved to: every value read (SI, defaults included) and the SI unit of each
/// quantity key, both by dotted path.
struct Resolved {
  nlohmann::json values = nlohmann::json::object();
  std::map<std::string, std::string> units;
};

/// Admissible range of a numeric value.
struct Bounds {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;
  static Bounds positive() { return {0.0, std::nullopt, true}; }
  static Bounds non_negative() { return {0.0, std::nullopt, false}; }
  static Bounds any() { return {}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, false}; }
};

/// One mapping node of a case file. Getters are keyed by the child name; the node remembers which
/// children were read so that finish() can reject the rest as unknown.
class Node {
 public:
  Node(YAML::Node yaml, std::shared_ptr<const Source> source, std::string path,
       Resolved* resolved);

  /// Dotted path of this node, e.g. "hinge.limit" ("" for the root).
  const std::string& path() const { return path_; }
  /// "file:line: key" for a message about child `key` (or this node if empty).
  std::string where(const std::string& key = {}) const;
  /// Throws ConfigError "file:line: key: reason".
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  bool has(const std::string& key) const;
  /// True if child `key` is a mapping (a section), false for a scalar, a list or nothing.
  bool is_section(const std::string& key) const;
  Node child(const std::string& key) const;
  std::optional<Node> optional_child(const std::string& key) const;

  double quantity(const std::string& key, const units::Dimension& dim, Bounds bounds) const;
  double quantity_or(const std::string& key, const units::Dimension& dim, double fallback,
                     Bounds bounds) const;
  std::vector<double> quantity_list(const std::string& key, const units::Dimension& dim) const;
  /// A list of [a, b, c] triples of quantities (e.g. points), converted to SI.
  std::vector<std::array<double, 3>> triple_list(const std::string& key,
                                                 const units::Dimension& dim) const;
  /// A list of `n` quantities [a, b, ...] (a point, an extent), converted to SI; `fallback` if
  /// the key is absent.
  std::vector<double> vector_or(const std::string& key, const units::Dimension& dim, std::size_t n,
                                const std::vector<double>& fallback) const;
  /// A list of `n` integers, each in [min, max].
  std::vector<int> integers(const std::string& key, std::size_t n, int min, int max) const;
  /// A list of strings (patch names, ...).
  std::vector<std::string> strings(const std::string& key) const;
  /// Number of items of a list value (0 if absent or not a list).
  std::size_t list_size(const std::string& key) const;
  /// Child keys of this mapping in file order (for sections keyed by user-chosen names).
  std::vector<std::string> keys() const;
  int integer_or(const std::string& key, int fallback, int min, int max) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  /// A string that must be one of `allowed`.
  std::string choice_or(const std::string& key, const std::vector<std::string>& allowed,
                        const std::string& fallback) const;

  /// Throws if a child key was never read (unknown key), naming it and the keys that are known.
  void finish() const;

 private:
  YAML::Node get(const std::string& key) const;
  std::string child_path(const std::string& key) const;
  void record(const std::string& key, nlohmann::json value, const std::string& unit = {}) const;

  YAML::Node yaml_;
  std::shared_ptr<const Source> source_;
  std::string path_;
  Resolved* resolved_;
  mutable std::set<std::string> used_;
};

/// Loads a YAML case file and applies `--set key=value` overrides (dotted keys).
/// Throws ConfigError naming the file and line for malformed YAML or a bad override.
YAML::Node load_yaml(const std::string& file, const std::map<std::string, std::string>& overrides);
/// The same for YAML text; `file` names it in messages.
YAML::Node load_yaml_text(const std::string& text, const std::string& file,
                          const std::map<std::string, std::string>& overrides);

/// Splits "a.b=value" into key and value; throws ConfigError if there is no '='.
std::pair<std::string, std::string> split_override(const std::string& text);

}  // namespace flapsim::config
