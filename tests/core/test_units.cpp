// units::to_si: unit-annotated case values converted to SI, and the reasons given for bad text.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "flapsim/core/units.hpp"

namespace {

using flapsim::units::Dimension;
using flapsim::units::has_unit;
using flapsim::units::to_si;

constexpr double kPi = 3.14159265358979323846;

// |actual - expected| <= rel * |expected|: a relative tolerance, as EXPECT_NEAR wants an absolute one.
#define EXPECT_REL(actual, expected, rel) \
  EXPECT_NEAR((actual), (expected), (rel) * std::abs(static_cast<double>(expected)))

// The message of the std::invalid_argument thrown by to_si (fails the test if none is thrown).
std::string rejection(const std::string& text, const std::string& si) {
  try {
    const double v = to_si(text, Dimension{si});
    ADD_FAILURE() << "to_si(\"" << text << "\", " << si << ") accepted the text, gave " << v;
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "to_si(\"" << text << "\", " << si
                  << ") threw something other than std::invalid_argument: " << e.what();
  }
  return {};
}

::testing::AssertionResult Contains(const std::string& haystack, const std::string& needle) {
  if (haystack.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "message \"" << haystack << "\" lacks \"" << needle << "\"";
}

TEST(UnitsToSi, MillimetresToMetres) { EXPECT_REL(to_si("15.3 mm", {"m"}), 0.0153, 1e-12); }

TEST(UnitsToSi, MilligramSquareMillimetresToKilogramSquareMetres) {
  EXPECT_REL(to_si("1.7 mg*mm^2", {"kg*m^2"}), 1.7e-12, 1e-12);
}

TEST(UnitsToSi, MicroNewtonMetrePerRadianToNewtonMetrePerRadian) {
  EXPECT_REL(to_si("2.352 uN*m/rad", {"N*m/rad"}), 2.352e-6, 1e-12);
}

TEST(UnitsToSi, HertzToInverseSeconds) { EXPECT_REL(to_si("100 Hz", {"1/s"}), 100.0, 1e-12); }

TEST(UnitsToSi, DegreesToRadians) { EXPECT_REL(to_si("60 deg", {"rad"}), kPi / 3, 1e-12); }

TEST(UnitsToSi, NegativeDegreesToNegativeRadians) {
  EXPECT_REL(to_si("-16.17 deg", {"rad"}), -16.17 * kPi / 180, 1e-12);
}

TEST(UnitsToSi, MillisecondsToSeconds) { EXPECT_REL(to_si("0.1 ms", {"s"}), 1e-4, 1e-12); }

TEST(UnitsToSi, DensityIsAlreadySi) { EXPECT_REL(to_si("1.2 kg/m^3", {"kg/m^3"}), 1.2, 1e-12); }

TEST(UnitsToSi, PlainNumbersAreTakenAsSi) {
  EXPECT_EQ(to_si("0.0153", {"m"}), 0.0153);
  EXPECT_EQ(to_si("1.5e-6", {"N*m/rad"}), 1.5e-6);
  EXPECT_EQ(to_si("-3", {"rad"}), -3.0);
  EXPECT_EQ(to_si("  42  ", {"1"}), 42.0);
  EXPECT_EQ(to_si("+7", {"s"}), 7.0);
}

TEST(UnitsToSi, PlainExponentNotation) { EXPECT_EQ(to_si("1e-3", {"s"}), 1e-3); }

TEST(UnitsToSi, RadianMayBeOmittedWhereAnAngleIsExpected) {
  EXPECT_REL(to_si("3 uN*m", {"N*m/rad"}), 3e-6, 1e-12);
  EXPECT_REL(to_si("2 1/s", {"rad/s"}), 2.0, 1e-12);
}

// SI radians are dimensionless, so without these checks "10 Hz" would pass for 10 rad/s and
// "628 rad/s" for 628 Hz, silently losing 2π.
TEST(UnitsToSi, HzForAnAngularRateAndAngleUnitsForAFrequencyAreRefused) {
  const auto message = [](const char* text, const char* si) {
    try {
      to_si(text, {si});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("10 Hz", "rad/s").find("Hz is a frequency"), std::string::npos);
  EXPECT_NE(message("628 rad/s", "1/s").find("angle unit"), std::string::npos);
  EXPECT_NE(message("3 deg", "1").find("angle unit"), std::string::npos);
}

// A zero with a unit is an ordinary value ("phase: 0 deg", "initial.theta: 0 rad").
TEST(UnitsToSi, ZeroWithAUnitIsZero) {
  double v = -1;
  EXPECT_NO_THROW(v = to_si("0 deg", {"rad"}));
  EXPECT_EQ(v, 0.0);
  v = -1;
  EXPECT_NO_THROW(v = to_si("0 Hz", {"1/s"}));
  EXPECT_EQ(v, 0.0);
}

TEST(UnitsHasUnit, TellsPlainNumbersFromQuantities) {
  EXPECT_FALSE(has_unit("0.0153"));
  EXPECT_FALSE(has_unit("1e-3"));
  EXPECT_TRUE(has_unit("15.3 mm"));
  EXPECT_TRUE(has_unit("60 deg"));
}

TEST(UnitsToSiRejects, UnknownUnitSaysItIsNotAKnownUnit) {
  const std::string msg = rejection("3 foo", "m");
  EXPECT_TRUE(Contains(msg, "'3 foo'"));
  EXPECT_TRUE(Contains(msg, "known unit"));
}

TEST(UnitsToSiRejects, WrongDimensionNamesTargetUnit) {
  const std::string msg = rejection("3 mm", "kg");
  EXPECT_TRUE(Contains(msg, "'3 mm'"));
  EXPECT_TRUE(Contains(msg, "kg"));
  EXPECT_TRUE(Contains(msg, "wrong dimension"));
}

TEST(UnitsToSiRejects, MassForALengthIsAWrongDimension) {
  EXPECT_TRUE(Contains(rejection("15 mg", "m"), "wrong dimension"));
}

TEST(UnitsToSiRejects, EmptyTextSaysEmpty) {
  EXPECT_TRUE(Contains(rejection("", "m"), "empty"));
  EXPECT_TRUE(Contains(rejection("   ", "m"), "empty"));
}

TEST(UnitsToSiRejects, NanSaysNotFinite) {
  EXPECT_TRUE(Contains(rejection("nan", "m"), "not finite"));
  EXPECT_TRUE(Contains(rejection("NaN", "m"), "not finite"));
}

TEST(UnitsToSiRejects, InfSaysNotFinite) {
  EXPECT_TRUE(Contains(rejection("inf", "m"), "not finite"));
  EXPECT_TRUE(Contains(rejection("-inf", "m"), "not finite"));
}

TEST(UnitsToSiRejects, TextThatIsNotANumber) {
  EXPECT_FALSE(rejection("fifteen", "m").empty());
  EXPECT_FALSE(rejection("15.3 mm mm mm/", "m").empty());
}

}  // namespace
