#pragma once
/// @file
/// Unit-annotated quantities ("15.3 mm", "2.352 uN*m/rad", "60 deg") converted to SI.
///
/// Parsing and dimensional analysis are delegated to UDUNITS-2 (Unidata), the library made for
/// the job; this file only adds the `deg` symbol and the SI target units flapsim expects.

#include <optional>
#include <string>
#include <string_view>

namespace flapsim::units {

/// The physical dimension a case key expects, named by its SI unit string (e.g. "m", "N*m/rad").
/// Radians are dimensionless, as in SI: "rad" and "1" are interchangeable.
struct Dimension {
  std::string si;  ///< SI unit the value is converted to, e.g. "kg*m^2"
};

/// Converts `text` to a number in the SI unit `dim.si`.
/// Plain numbers ("0.0153") are taken as SI already. Throws std::invalid_argument with a
/// readable reason if the text is not a number with a known, compatible unit.
double to_si(std::string_view text, const Dimension& dim);

/// Parses a plain floating-point number, the whole text (surrounding blanks allowed); nullopt if
/// anything else is there ("3.5x", "2.5 cm").
std::optional<double> parse_number(std::string_view text);

/// True if the text holds a unit (anything beyond a plain floating-point number).
bool has_unit(std::string_view text);

}  // namespace flapsim::units
