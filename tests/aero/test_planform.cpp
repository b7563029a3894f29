// Planform geometry, blade elements and thin-plate mass properties.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "flapsim/aero/blade_elements.hpp"
#include "flapsim/aero/planform.hpp"
#include "flapsim/core/constants.hpp"

namespace flapsim::aero {
namespace {

constexpr double pi = constants::pi;

TEST(Planform, AnalyticAreasEqualClosedForms) {
  const double R = 0.015, c = 0.004;
  EXPECT_NEAR(planform_moments(Planform::analytic(Planform::Shape::kRectangle, R, c, 0)).area,
              R * c, 1e-15);
  // Quarter ellipse and full ellipse along the span.
  EXPECT_NEAR(planform_moments(Planform::analytic(Planform::Shape::kSemiEllipse, R, c, 0)).area,
              pi * R * c / 4, 1e-9 * R * c);
  EXPECT_NEAR(planform_moments(Planform::analytic(Planform::Shape::kEllipse, R, c, 0)).area,
              pi * R * c / 4, 1e-9 * R * c);
  // Bio law with p = 1: ∫ sin(πr/R) dr = 2R/π.
  EXPECT_NEAR(planform_moments(Planform::analytic(Planform::Shape::kBio, R, c, 0, 1.0)).area,
              2 * R * c / pi, 1e-12);
}

TEST(Planform, ThinPlateInertiaOfRectangleEqualsClosedForm) {
  const double R = 0.015, c = 0.004, dh = 0.001, m = 1e-6;
  const PlateInertia J =
      thin_plate_inertia(Planform::analytic(Planform::Shape::kRectangle, R, c, dh), m);
  EXPECT_NEAR(J.Jx, m * R * R / 3, 1e-12 * m * R * R);
  // ∫ x² over the chord from -(c - dh) to dh: (dh³ + (c - dh)³) / 3c.
  EXPECT_NEAR(J.Jy, m * (std::pow(dh, 3) + std::pow(c - dh, 3)) / (3 * c), 1e-12 * m * c * c);
  EXPECT_NEAR(J.Jz, J.Jx + J.Jy, 1e-20);
  EXPECT_NEAR(J.x_c, -(c / 2 - dh), 1e-12);
  EXPECT_NEAR(J.y_c, R / 2, 1e-12);
  EXPECT_NEAR(J.Jxy, -m * J.x_c * J.y_c, 1e-12 * std::abs(J.Jxy));  // -∫xy dm
  EXPECT_GT(J.Jxy, 0.0);  // CoM behind the axis on a right wing (spec §0.4)
}

TEST(Planform, TableInterpolatesLinearlyAndReadsCsvUnits) {
  const auto dir = std::filesystem::temp_directory_path() / "flapsim_planform_test";
  std::filesystem::create_directories(dir);
  const auto file = (dir / "p.csv").string();
  std::ofstream(file) << "r[mm],chord[mm],le_offset[mm]\n0,2,0.5\n10,4,1.0\n20,0,0\n";
  const Planform p = Planform::read_csv(file);
  EXPECT_DOUBLE_EQ(p.span(), 0.02);
  const Section s = p.section(0.005);
  EXPECT_NEAR(s.chord(), 0.003, 1e-15);
  EXPECT_NEAR(s.xi_le, -0.00075, 1e-15);
}

TEST(BladeElements, SpanSumsEqualElementSums) {
  const BladeElements e =
      make_blade_elements(Planform::analytic(Planform::Shape::kBio, 0.015, 0.004, 0.0008), 25);
  double c_r2 = 0, xd2_c2 = 0, width = 0;
  for (int i = 0; i < e.size(); ++i) {
    c_r2 += e.chord[i] * e.r[i] * e.r[i] * e.dr[i];
    xd2_c2 += e.x_d[i] * e.x_d[i] * e.chord[i] * e.chord[i] * e.dr[i];
    width += e.dr[i];
    EXPECT_NEAR(e.x_d[i], e.chord[i] / 2 - e.d_h[i], 1e-18);
  }
  EXPECT_DOUBLE_EQ(e.sums.c_r2, c_r2);
  EXPECT_DOUBLE_EQ(e.sums.xd2_c2, xd2_c2);
  EXPECT_NEAR(width, 0.015, 1e-15);
}

}  // namespace
}  // namespace flapsim::aero
