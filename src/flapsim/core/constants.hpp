#pragma once
/// @file
/// Physical constants and default fluid properties (SI). Each default cites its source.

namespace flapsim::constants {

inline constexpr double pi = 3.14159265358979323846;
/// Standard gravity; the dissertation's Table 2.2 implies 9.8, spec/cases.md §0 adopts 9.81.
inline constexpr double g = 9.81;
/// Air at about 20 °C (spec/dynamics.md §0.1; reproduces the quoted added pitch inertia).
inline constexpr double rho_air = 1.2;
/// Dynamic viscosity of air at 20 °C [Pa·s].
inline constexpr double mu_air = 1.81e-5;
/// Deionized water (spec/dynamics.md §0.1).
inline constexpr double rho_water = 1000.0;
/// Dynamic viscosity of water at 20 °C [Pa·s].
inline constexpr double mu_water = 1.0e-3;
/// Kilograms to milligrams, for lift quoted "in mg".
inline constexpr double mg_per_kg = 1.0e6;

}  // namespace flapsim::constants
