#include "flapsim/core/units.hpp"

#include <udunits2.h>

#include <charconv>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace flapsim::units {
namespace {

struct UnitFree {
  void operator()(ut_unit* u) const { ut_free(u); }
};
using UnitPtr = std::unique_ptr<ut_unit, UnitFree>;

// One unit system for the process; UDUNITS-2 reading is not thread-safe, so parse under a lock.
class UnitSystem {
 public:
  static UnitSystem& instance() {
    static UnitSystem s;
    return s;
  }
  std::mutex mutex;
  ut_system* system = nullptr;

 private:
  UnitSystem() {
    ut_set_error_message_handler(ut_ignore);
    system = ut_read_xml(nullptr);
    if (system == nullptr) throw std::runtime_error("cannot read the UDUNITS-2 unit database");
    // UDUNITS-2 knows "degree" and "°" but not the common ASCII symbol "deg".
    UnitPtr degree(ut_get_unit_by_name(system, "arc_degree"));
    if (degree) ut_map_symbol_to_unit("deg", UT_ASCII, degree.get());
  }
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool parse_plain(std::string_view s, double& value) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
  double v = 0;
  if (!parse_plain(text, v)) return std::nullopt;
  return v;
}

bool has_unit(std::string_view text) { return !parse_number(text).has_value(); }

double to_si(std::string_view text, const Dimension& dim) {
  const std::string_view t = trim(text);
  if (t.empty()) throw std::invalid_argument("empty value");
  if (const auto plain = parse_number(t)) {
    if (!std::isfinite(*plain)) throw std::invalid_argument("value is not finite");
    return *plain;
  }
  // Split "number unit": UDUNITS-2 parses the unit alone (it cannot scale a unit by 0, so
  // "0 deg" must not reach it as one expression).
  std::string_view num = t, unit;
  double value = 0;
  {
    const char* begin = t.data();
    const char* p = begin + ((t.front() == '+') ? 1 : 0);
    auto [ptr, ec] = std::from_chars(p, t.data() + t.size(), value);
    if (ptr == p) throw std::invalid_argument("'" + std::string(t) + "' does not start with a number");
    if (ec == std::errc::result_out_of_range || !std::isfinite(value))
      throw std::invalid_argument("'" + std::string(t) + "': number out of range");
    num = std::string_view(begin, static_cast<std::size_t>(ptr - begin));
    unit = trim(t.substr(num.size()));
  }
  const std::string u(unit);
  // Radians are dimensionless, so UDUNITS would take "10 Hz" for 10 rad/s and "628 rad/s" for
  // 628 Hz. Refuse the mix-ups instead of silently dropping a factor 2π.
  const bool wants_angle = dim.si.find("rad") != std::string::npos;
  const bool gives_angle = u.find("rad") != std::string::npos || u.find("deg") != std::string::npos ||
                           u.find("°") != std::string::npos || u.find("degree") != std::string::npos;
  if (!wants_angle && gives_angle)
    throw std::invalid_argument("'" + std::string(t) + "' has an angle unit, but " + dim.si +
                                " is expected");
  if (wants_angle && u.find("Hz") != std::string::npos)
    throw std::invalid_argument("'" + std::string(t) + "': Hz is a frequency; give an angle or "
                                "angular rate in rad or deg (e.g. rad/s)");
  UnitSystem& us = UnitSystem::instance();
  std::lock_guard lock(us.mutex);
  UnitPtr given(ut_parse(us.system, u.c_str(), UT_UTF8));
  if (!given) throw std::invalid_argument("'" + std::string(t) + "': unknown unit '" + u + "'");
  UnitPtr target(ut_parse(us.system, dim.si.c_str(), UT_ASCII));
  if (!target) throw std::logic_error("bad SI unit string in flapsim: " + dim.si);
  if (ut_are_convertible(given.get(), target.get()) == 0)
    throw std::invalid_argument("'" + std::string(t) + "' cannot be converted to " + dim.si +
                                " (wrong dimension)");
  cv_converter* conv = ut_get_converter(given.get(), target.get());
  const double v = cv_convert_double(conv, value);
  cv_free(conv);
  if (!std::isfinite(v)) throw std::invalid_argument("value is not finite");
  return v;
}

}  // namespace flapsim::units
