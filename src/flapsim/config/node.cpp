#include "flapsim/config/node.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "flapsim/core/error.hpp"

namespace flapsim::config {
namespace {

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

// Child `name` of a JSON object, created on demand.
nlohmann::json& json_at(nlohmann::json& root, const std::string& dotted) {
  nlohmann::json* j = &root;
  for (const auto& p : split_path(dotted)) j = &(*j)[p];
  return *j;
}

}  // namespace

std::pair<std::string, std::string> split_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(fmt::format("--set {}: expected key=value", text));
  return {text.substr(0, eq), text.substr(eq + 1)};
}

YAML::Node load_yaml(const std::string& file,
                     const std::map<std::string, std::string>& overrides) {
  std::ifstream in(file);
  if (!in) throw ConfigError(fmt::format("{}: cannot open case file", file));
  std::stringstream text;
  text << in.rdbuf();
  return load_yaml_text(text.str(), file, overrides);
}

YAML::Node load_yaml_text(const std::string& text, const std::string& file,
                          const std::map<std::string, std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}:{}:{}: malformed YAML: {}", file, e.mark.line + 1,
                                  e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) throw ConfigError(fmt::format("{}: a case file must be a YAML mapping", file));
  for (const auto& [key, value] : overrides) {
    const auto parts = split_path(key);
    if (parts.empty() || std::any_of(parts.begin(), parts.end(), [](auto& p) { return p.empty(); }))
      throw ConfigError(fmt::format("--set {}: malformed key", key));
    // Walk by reassignment: yaml-cpp nodes are handles, so `node = node[p]` would alias.
    std::vector<YAML::Node> chain{root};
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = chain.back()[parts[i]];
      if (next.IsDefined() && !next.IsMap())
        throw ConfigError(fmt::format("--set {}: '{}' is not a section", key, parts[i]));
      chain.push_back(next);
    }
    YAML::Node parsed;
    try {
      parsed = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      throw ConfigError(fmt::format("--set {}: malformed value '{}': {}", key, value, e.msg));
    }
    chain.back()[parts.back()] = parsed.IsNull() ? YAML::Node(value) : parsed;
  }
  return root;
}

Node::Node(YAML::Node yaml, std::shared_ptr<const Source> source, std::string path,
           Resolved* resolved)
    : yaml_(std::move(yaml)), source_(std::move(source)), path_(std::move(path)),
      resolved_(resolved) {}

std::string Node::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

namespace {

// The --set that created or replaced `full` (equal, above it or below it), if any.
const std::pair<const std::string, std::string>* override_of(const Source& src,
                                                             const std::string& full) {
  for (const auto& kv : src.overrides) {
    const std::string& k = kv.first;
    if (full == k || full.rfind(k + ".", 0) == 0 || k.rfind(full + ".", 0) == 0) return &kv;
  }
  return nullptr;
}

}  // namespace

std::string Node::where(const std::string& key) const {
  const std::string full = key.empty() ? path_ : child_path(key);
  // A value that came from --set (or lies under one) has no line in the file.
  if (const auto* o = override_of(*source_, full))
    return fmt::format("--set {}={}: {}", o->first, o->second, full);
  YAML::Node n = key.empty() ? yaml_ : (yaml_.IsMap() ? yaml_[key] : YAML::Node());
  const YAML::Mark m = (n.IsDefined() && !n.Mark().is_null()) ? n.Mark() : yaml_.Mark();
  if (m.is_null()) return fmt::format("{}: {}", source_->file, full);
  return fmt::format("{}:{}: {}", source_->file, m.line + 1, full);
}

void Node::fail(const std::string& key, const std::string& reason) const {
  throw ConfigError(fmt::format("{}: {}", where(key), reason));
}

YAML::Node Node::get(const std::string& key) const {
  used_.insert(key);
  if (!yaml_.IsMap()) return YAML::Node();
  return yaml_[key];
}

bool Node::is_section(const std::string& key) const {
  return yaml_.IsMap() && yaml_[key].IsMap();
}

bool Node::has(const std::string& key) const {
  return yaml_.IsMap() && yaml_[key].IsDefined() && !yaml_[key].IsNull();
}

void Node::record(const std::string& key, nlohmann::json value, const std::string& unit) const {
  if (resolved_ == nullptr) return;
  json_at(resolved_->values, child_path(key)) = std::move(value);
  if (!unit.empty()) resolved_->units[child_path(key)] = unit;
}

Node Node::child(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "required section is missing");
  if (!n.IsMap()) fail(key, "must be a section (a YAML mapping)");
  return Node(n, source_, child_path(key), resolved_);
}

std::optional<Node> Node::optional_child(const std::string& key) const {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return child(key);
}

double Node::quantity(const std::string& key, const units::Dimension& dim, Bounds b) const {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, fmt::format("required value [{}] is missing", dim.si));
  if (!n.IsScalar()) fail(key, fmt::format("expected a value in {}", dim.si));
  double v = 0;
  try {
    v = units::to_si(n.Scalar(), dim);
  } catch (const std::invalid_argument& e) {
    fail(key, e.what());
  }
  const auto show = [&](double x) {
    return dim.si == "1" ? fmt::format("{:g}", x) : fmt::format("{:g} {}", x, dim.si);
  };
  if (b.min && (v < *b.min || (b.min_exclusive && v == *b.min)))
    fail(key, fmt::format("non-physical value {}: must be {} {}", show(v),
                          b.min_exclusive ? ">" : ">=", show(*b.min)));
  if (b.max && v > *b.max)
    fail(key, fmt::format("non-physical value {}: must be <= {}", show(v), show(*b.max)));
  record(key, v, dim.si);
  return v;
}

double Node::quantity_or(const std::string& key, const units::Dimension& dim, double fallback,
                         Bounds bounds) const {
  if (!has(key)) {
    used_.insert(key);
    record(key, fallback, dim.si);
    return fallback;
  }
  return quantity(key, dim, bounds);
}

std::vector<double> Node::quantity_list(const std::string& key,
                                        const units::Dimension& dim) const {
  YAML::Node n = get(key);
  std::vector<double> out;
  if (!n.IsDefined() || n.IsNull()) {
    record(key, out);
    return out;
  }
  if (!n.IsSequence()) fail(key, "expected a list of values");
  for (std::size_t i = 0; i < n.size(); ++i) {
    try {
      out.push_back(units::to_si(n[i].as<std::string>(), dim));
    } catch (const std::exception& e) {
      fail(key, fmt::format("item {}: {}", i + 1, e.what()));
    }
  }
  record(key, out, dim.si);
  return out;
}

std::vector<std::array<double, 3>> Node::triple_list(const std::string& key,
                                                     const units::Dimension& dim) const {
  YAML::Node n = get(key);
  std::vector<std::array<double, 3>> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, "expected a list of [x, y, z] triples");
  nlohmann::json rec = nlohmann::json::array();
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsSequence() || n[i].size() != 3)
      fail(key, fmt::format("item {}: expected [x, y, z]", i + 1));
    std::array<double, 3> p{};
    for (std::size_t a = 0; a < 3; ++a) {
      try {
        p[a] = units::to_si(n[i][a].as<std::string>(), dim);
      } catch (const std::exception& e) {
        fail(key, fmt::format("item {}: {}", i + 1, e.what()));
      }
    }
    out.push_back(p);
    rec.push_back(p);
  }
  record(key, rec, dim.si);
  return out;
}

std::vector<double> Node::vector_or(const std::string& key, const units::Dimension& dim,
                                    std::size_t n, const std::vector<double>& fallback) const {
  YAML::Node y = get(key);
  if (!y.IsDefined() || y.IsNull()) {
    record(key, fallback, dim.si);
    return fallback;
  }
  if (!y.IsSequence() || y.size() != n) fail(key, fmt::format("expected a list of {} values", n));
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    try {
      out[i] = units::to_si(y[i].as<std::string>(), dim);
    } catch (const std::exception& e) {
      fail(key, fmt::format("item {}: {}", i + 1, e.what()));
    }
  }
  record(key, out, dim.si);
  return out;
}

std::vector<int> Node::integers(const std::string& key, std::size_t n, int min, int max) const {
  YAML::Node y = get(key);
  if (!y.IsDefined() || y.IsNull()) fail(key, fmt::format("required list of {} integers is missing", n));
  if (!y.IsSequence() || y.size() != n) fail(key, fmt::format("expected a list of {} integers", n));
  std::vector<int> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    try {
      out[i] = y[i].as<int>();
    } catch (const YAML::Exception&) {
      fail(key, fmt::format("item {}: '{}' is not an integer", i + 1, y[i].as<std::string>("")));
    }
    if (out[i] < min || out[i] > max)
      fail(key, fmt::format("item {}: {} is outside [{}, {}]", i + 1, out[i], min, max));
  }
  record(key, out);
  return out;
}

std::vector<std::string> Node::strings(const std::string& key) const {
  YAML::Node y = get(key);
  if (!y.IsDefined() || y.IsNull()) fail(key, "required list of names is missing");
  if (!y.IsSequence()) fail(key, "expected a list of names, e.g. [a, b]");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!y[i].IsScalar()) fail(key, fmt::format("item {} is not a name", i + 1));
    out.push_back(y[i].as<std::string>());
  }
  record(key, out);
  return out;
}

std::size_t Node::list_size(const std::string& key) const {
  if (!yaml_.IsMap()) return 0;
  const YAML::Node n = yaml_[key];
  return n.IsDefined() && n.IsSequence() ? n.size() : 0;
}

std::vector<std::string> Node::keys() const {
  std::vector<std::string> out;
  if (!yaml_.IsMap()) return out;
  for (const auto& kv : yaml_) out.push_back(kv.first.as<std::string>());
  return out;
}

int Node::integer_or(const std::string& key, int fallback, int min, int max) const {
  YAML::Node n = get(key);
  int v = fallback;
  if (n.IsDefined() && !n.IsNull()) {
    try {
      v = n.as<int>();
    } catch (const YAML::Exception&) {
      fail(key, "expected an integer");
    }
    if (v < min || v > max) fail(key, fmt::format("{} is out of range [{}, {}]", v, min, max));
  }
  record(key, v);
  return v;
}

bool Node::boolean_or(const std::string& key, bool fallback) const {
  YAML::Node n = get(key);
  bool v = fallback;
  if (n.IsDefined() && !n.IsNull()) {
    try {
      v = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false");
    }
  }
  record(key, v);
  return v;
}

std::string Node::string(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "required value is missing");
  if (!n.IsScalar()) fail(key, "expected a string");
  record(key, n.Scalar());
  return n.Scalar();
}

std::string Node::string_or(const std::string& key, const std::string& fallback) const {
  if (!has(key)) {
    used_.insert(key);
    record(key, fallback);
    return fallback;
  }
  return string(key);
}

std::string Node::choice_or(const std::string& key, const std::vector<std::string>& allowed,
                            const std::string& fallback) const {
  const std::string v = fallback.empty() ? string(key) : string_or(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end())
    fail(key, fmt::format("'{}' is not one of: {}", v, fmt::join(allowed, ", ")));
  return v;
}

void Node::finish() const {
  if (!yaml_.IsMap()) return;
  for (const auto& kv : yaml_) {
    const auto key = kv.first.as<std::string>();
    if (used_.count(key) == 0) {
      std::vector<std::string> known(used_.begin(), used_.end());
      const YAML::Mark m = kv.first.Mark();
      const auto* o = override_of(*source_, child_path(key));
      const std::string loc = o != nullptr ? fmt::format("--set {}={}", o->first, o->second)
                                           : fmt::format("{}:{}", source_->file, m.line + 1);
      throw ConfigError(fmt::format("{}: unknown key '{}'{} (known here: {})", loc,
                                    child_path(key), path_.empty() ? "" : " in section " + path_,
                                    fmt::join(known, ", ")));
    }
  }
}

}  // namespace flapsim::config
