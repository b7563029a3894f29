// Vehicles defined from their parts (issue 13): the shipped presets against the Appendix B
// tables, the inertia conversions against closed forms and the table's own root values, the
// consistency checks, and the ways a case names a vehicle.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/vehicle_file.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/units.hpp"

namespace flapsim::config {
namespace {

namespace fs = std::filesystem;
using mav::MavModel;

// tests/data/chang2019_appendix_b.csv: (vehicle, quantity) -> SI value.
std::map<std::pair<std::string, std::string>, double> appendix_b() {
  std::ifstream in(std::string(FLAPSIM_TEST_DATA) + "/chang2019_appendix_b.csv");
  std::map<std::pair<std::string, std::string>, double> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string mav, q, value, unit;
    std::getline(ss, mav, ',');
    std::getline(ss, q, ',');
    std::getline(ss, value, ',');
    std::getline(ss, unit, ',');
    const std::string si = unit == "mg" ? "kg" : unit == "mm" ? "m" : unit == "mg*mm^2" ? "kg*m^2" : "N*m/rad";
    out[{mav, q}] = units::to_si(value + " " + unit, units::Dimension{si});
  }
  return out;
}

TEST(VehiclePresets, ReproduceTheAppendixBTables) {
  const auto table = appendix_b();
  ASSERT_EQ(table.size(), 40u);
  for (const std::string name : {"MAV_I", "MAV_II"}) {
    SCOPED_TRACE(name);
    const MavModel m = vehicle_preset(name).model;
    const auto t = [&](const char* q) { return table.at({name, q}); };
    const double tol = 1e-12;  // relative: the files hold the tables' decimals
    const auto near = [&](double got, double want) { EXPECT_NEAR(got, want, tol * std::abs(want) + 1e-18); };
    near(m.body.mass, t("body_mass"));
    near(m.body.inertia(0, 0), t("body_J11"));
    near(m.body.inertia(0, 2), t("body_J13"));
    near(m.body.inertia(2, 0), t("body_J13"));
    near(m.body.inertia(1, 1), t("body_J22"));
    near(m.body.inertia(2, 2), t("body_J33"));
    near(m.body.length, t("body_length"));
    near(m.body.head_to_com, t("head_to_com"));
    const mav::WingParams& w1 = m.wings[0];  // left: the tables' wing
    near(w1.mass, t("wing_mass"));
    near(w1.inertia(0, 0), t("wing_J11"));
    near(w1.inertia(0, 1), t("wing_J12"));
    near(w1.inertia(1, 1), t("wing_J22"));
    near(w1.inertia(2, 2), t("wing_J33"));
    near(w1.com_i.x(), t("com_x"));
    near(w1.com_i.y(), t("com_y"));
    near(w1.root_b.x(), t("root_x"));
    near(w1.root_b.y(), t("root_y"));
    near(w1.root_b.z(), t("root_z"));
    near(w1.hinge_stiffness, t("hinge_stiffness"));
    // The right wing is the mirror image (spec §0.3): J(1,2), the CoM's and root's y flip.
    const mav::WingParams& w2 = m.wings[1];
    near(w2.inertia(0, 1), -t("wing_J12"));
    near(w2.com_i.y(), -t("com_y"));
    near(w2.root_b.y(), -t("root_y"));
    near(w2.root_b.z(), t("root_z"));
    // Table A.2's own root values follow from the CoM ones by the parallel-axis theorem (MAV II
    // agrees to about 1.5 %, spec/cases.md §3).
    const double m_w = w1.mass;
    const Vec3 c = w1.com_i;
    EXPECT_NEAR(w1.inertia(1, 1) + m_w * c.x() * c.x(), t("wing_root_J22"), 0.02 * t("wing_root_J22"));
    EXPECT_NEAR(w1.inertia(0, 1) - m_w * c.x() * c.y(), t("wing_root_J12"), 0.02 * std::abs(t("wing_root_J12")));
  }
  EXPECT_EQ(vehicle_preset_names(), (std::vector<std::string>{"MAV_I", "MAV_II"}));
  EXPECT_THROW(vehicle_preset("MAV_III"), ConfigError);
}

// Writes vehicle texts into a temporary folder and reads them back.
class VehicleFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / fs::path("flapsim_vehicle_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string file = (dir_ / name).string();
    std::ofstream(file) << text;
    return file;
  }
  std::string error_of(const std::string& text) const {
    try {
      read_vehicle_file(write("v.yaml", text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

// A rectangular plate wing: the thin-plate inertia has a closed form about the plate's centre.
const char* kRectangleVehicle = R"(kind: vehicle
name: test
body:
  mass: 60 mg
  inertia: {Jx: 215 mg*mm^2, Jy: 4400 mg*mm^2, Jz: 4400 mg*mm^2}
  length: 27 mm
  head_to_com: 14 mm
  diameter: 3 mm
wing:
  planform: {shape: rectangle, span: 12 mm, max_chord: 3 mm, le_offset: 1 mm}
  mass: 1.2 mg
  inertia: {thin_plate: true}
  root: [6 mm, 2 mm, 0 mm]
  hinge_stiffness: 1.5 uN*m/rad
)";

// kRectangleVehicle with its mirrored `wing:` written out as `wings: {left, right}`, the same wing
// on both sides, the left one's root at `left_root` (a `root: [...]` line).
std::string with_both_wings(const std::string& left_root) {
  const std::string t = kRectangleVehicle;
  std::string both = t.substr(0, t.find("wing:\n")) + "wings:\n  left:\n";
  std::stringstream ss(t.substr(t.find("wing:\n") + 6));
  std::string right;
  for (std::string line; std::getline(ss, line);) {
    right += "  " + line + "\n";
    both += "  " + (line.find("root:") != std::string::npos ? "  " + left_root : line) + "\n";
  }
  return both + "  right:\n" + right;
}

TEST_F(VehicleFile, ThinPlateInertiaOfARectangleEqualsItsClosedForm) {
  const MavModel m = read_vehicle_file(write("rect.yaml", kRectangleVehicle)).model;
  const mav::WingParams& w = m.wings[1];  // right wing, wing axes
  const double R = 12e-3, c = 3e-3, d = 1e-3, mass = 1.2e-6;
  EXPECT_NEAR(w.com_i.x(), d - c / 2, 1e-9);  // x toward the LE: LE at +d, TE at d - c
  EXPECT_NEAR(w.com_i.y(), R / 2, 1e-9);
  EXPECT_NEAR(w.inertia(0, 0), mass * R * R / 12, 1e-6 * mass * R * R / 12);
  EXPECT_NEAR(w.inertia(1, 1), mass * c * c / 12, 1e-6 * mass * c * c / 12);
  EXPECT_NEAR(w.inertia(2, 2), mass * (R * R + c * c) / 12, 1e-6 * mass * R * R / 12);
  EXPECT_NEAR(w.inertia(0, 1), 0.0, 1e-9 * mass * R * R);
  EXPECT_NEAR(m.wings[0].com_i.y(), -R / 2, 1e-9);  // the left wing mirrored
  EXPECT_NEAR(m.wings[0].root_b.y(), -2e-3, 1e-15);
}

TEST_F(VehicleFile, InertiaAboutTheRootEqualsTheSameWingAboutItsCom) {
  std::string about_root = kRectangleVehicle;
  // MAV I's wing about the root (Table A.2 root values; Jx, Jz moved with the parallel axes).
  const std::string com_form =
      "  com: [-0.2841 mm, 6.902 mm]\n  inertia: {about: com, Jx: 16.989 mg*mm^2, Jy: 1.268 "
      "mg*mm^2, Jz: 18.254 mg*mm^2, Jxy: 0.261 mg*mm^2}\n";
  const double m = 1.192, x = -0.2841, y = 6.902;  // mg, mm
  const std::string root_form = fmt::format(
      "  com: [-0.2841 mm, 6.902 mm]\n  inertia: {{about: root, Jx: {} mg*mm^2, Jy: {} mg*mm^2, "
      "Jz: {} mg*mm^2, Jxy: {} mg*mm^2}}\n",
      16.989 + m * y * y, 1.268 + m * x * x, 18.254 + m * (x * x + y * y), 0.261 - m * x * y);
  const auto with = [&](const std::string& inertia) {
    std::string t = kRectangleVehicle;
    t.replace(t.find("  inertia: {thin_plate: true}\n"), 30, inertia);
    t.replace(t.find("mass: 1.2 mg"), 12, "mass: 1.192 mg");
    t.replace(t.find("span: 12 mm"), 11, "span: 15 mm");
    return t;
  };
  const MavModel a = read_vehicle_file(write("com.yaml", with(com_form))).model;
  const MavModel b = read_vehicle_file(write("root.yaml", with(root_form))).model;
  EXPECT_LT((a.wings[1].inertia - b.wings[1].inertia).norm(), 1e-9 * a.wings[1].inertia.norm());
  EXPECT_NEAR(b.wings[1].inertia(0, 1), 0.261e-12, 1e-18);
}

TEST_F(VehicleFile, ExplicitLeftAndRightWingsEqualTheMirroredDefinition) {
  const MavModel a = read_vehicle_file(write("mirror.yaml", kRectangleVehicle)).model;
  const MavModel b =
      read_vehicle_file(write("both.yaml", with_both_wings("root: [6 mm, -2 mm, 0 mm]"))).model;
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((a.wings[i].inertia - b.wings[i].inertia).norm(), 1e-24);
    EXPECT_LT((a.wings[i].com_i - b.wings[i].com_i).norm(), 1e-15);
    EXPECT_LT((a.wings[i].root_b - b.wings[i].root_b).norm(), 1e-15);
  }
}

TEST_F(VehicleFile, NonPhysicalVehiclesAreErrorsNamingTheLineAndReason) {
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = kRectangleVehicle;
    t.replace(t.find(from), from.size(), to);
    return error_of(t);
  };
  // CoM outside the planform: beyond the span, and ahead of the leading edge.
  EXPECT_NE(edit("  inertia: {thin_plate: true}",
                 "  com: [0 mm, 20 mm]\n  inertia: {Jx: 20 mg*mm^2, Jy: 1 mg*mm^2, Jz: 21 mg*mm^2}")
                .find("v.yaml:10: wing: the CoM is 20 mm outboard of the root, outside the planform"),
            std::string::npos);
  EXPECT_NE(edit("  inertia: {thin_plate: true}",
                 "  com: [2 mm, 5 mm]\n  inertia: {Jx: 20 mg*mm^2, Jy: 1 mg*mm^2, Jz: 21 mg*mm^2}")
                .find("off the planform's chord"),
            std::string::npos);
  // A root inside the body's cylinder (radius 1.5 mm).
  EXPECT_NE(edit("root: [6 mm, 2 mm, 0 mm]", "root: [6 mm, 1 mm, 0.5 mm]").find("lies inside the body"),
            std::string::npos);
  // Zero mass and non-physical inertia.
  EXPECT_NE(edit("  mass: 60 mg", "  mass: 0 mg").find("v.yaml:4: body.mass: non-physical value"),
            std::string::npos);
  EXPECT_NE(edit("Jx: 215 mg*mm^2, Jy: 4400", "Jx: 215 mg*mm^2, Jxy: 5000 mg*mm^2, Jy: 4400")
                .find("v.yaml:4: body: inertia matrix is not positive definite"),
            std::string::npos);
  EXPECT_NE(edit("Jz: 4400 mg*mm^2}", "Jz: 9000 mg*mm^2}").find("violate the triangle inequality"),
            std::string::npos);
  // Keys: unknown, contradictory, and a thin plate given a CoM.
  EXPECT_NE(edit("  diameter: 3 mm", "  diameter: 3 mm\n  colour: red").find("unknown key 'body.colour'"),
            std::string::npos);
  EXPECT_NE(edit("  root:", "  com: [0 mm, 5 mm]\n  root:").find("a thin plate's CoM follows from its planform"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kRectangleVehicle) + "wings: {}\n").find("either 'wing' (mirrored) or 'wings'"),
            std::string::npos);
  EXPECT_NE(error_of("kind: vehicle\nbody: [1, 2]\n").find("v.yaml"), std::string::npos);
}

// Root axes (a tilted stroke plane or hinge) in F_b: the right wing's as written, the mirrored
// left wing's as their mirror image, and an explicit left wing's as written (hinge outboard).
TEST_F(VehicleFile, RootAxesGiveTheRootFrameOnBothSides) {
  std::string t = kRectangleVehicle;
  const std::string axes = "  root_axes: {stroke: [2, 0, 1], hinge: [0, 3, 0]}\n";
  t.insert(t.find("  hinge_stiffness"), axes);
  const MavModel a = read_vehicle_file(write("tilt.yaml", t)).model;
  const Vec3 s = Vec3(2, 0, 1).normalized();
  const Mat3& R2 = a.wings[1].R_rb;
  EXPECT_LT((R2.row(0).transpose() - s).norm(), 1e-15);              // x_r: the stroke axis
  EXPECT_LT((R2.row(1).transpose() - Vec3::UnitY()).norm(), 1e-15);  // y_r: the hinge, outboard
  EXPECT_NEAR(R2.determinant(), 1.0, 1e-15);
  const Mat3& R1 = a.wings[0].R_rb;  // mirrored: stroke M s, y_r = -(M hinge) = +y_b
  EXPECT_LT((R1.row(0).transpose() - Vec3(s.x(), -s.y(), s.z())).norm(), 1e-15);
  EXPECT_LT((R1.row(1).transpose() - Vec3::UnitY()).norm(), 1e-15);
  // The same left wing written out, its axes in F_b: the hinge points outboard to -y_b.
  std::string both = with_both_wings("root: [6 mm, -2 mm, 0 mm]");
  const auto left = both.find("  right:");
  both.insert(both.find("    hinge_stiffness", left), "  " + axes);
  both.insert(both.find("    hinge_stiffness"), "    root_axes: {stroke: [2, 0, 1], hinge: [0, -3, 0]}\n");
  const MavModel b = read_vehicle_file(write("tilt_both.yaml", both)).model;
  for (int i = 0; i < 2; ++i) EXPECT_LT((a.wings[i].R_rb - b.wings[i].R_rb).norm(), 1e-15) << i;
  // A hinge 1 mrad off perpendicular is squared up; further off, or a zero axis, is an error.
  std::string near = t;
  near.replace(near.find("hinge: [0, 3, 0]"), 16, "hinge: [0.0005, 1, 0]");
  EXPECT_NEAR(read_vehicle_file(write("near.yaml", near)).model.wings[1].R_rb.row(1).dot(s), 0.0, 1e-15);
  std::string off = t;
  off.replace(off.find("hinge: [0, 3, 0]"), 16, "hinge: [0.1, 1, 0]");
  EXPECT_NE(error_of(off).find("v.yaml:14: wing.root_axes: the stroke and hinge axes must be perpendicular (they are 84.89 deg apart)"),
            std::string::npos) << error_of(off);
  std::string zero = t;
  zero.replace(zero.find("stroke: [2, 0, 1]"), 17, "stroke: [0, 0, 0]");
  EXPECT_NE(error_of(zero).find("wing.root_axes: the stroke axis is zero"), std::string::npos) << error_of(zero);
}

TEST_F(VehicleFile, ALeftWingRootOnTheRightSideIsAnError) {
  const std::string both = with_both_wings("root: [6 mm, 2 mm, 0 mm]");  // left at y_b > 0
  EXPECT_NE(error_of(both).find("wings.left: root at y_b = 2 mm is on the right side"), std::string::npos);
}

// --- How a case names its vehicle ------------------------------------------------------------

const std::string kOpenLoop = std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav1_open_loop.yaml";

TEST_F(VehicleFile, SetReachesTheKeysOfAPresetVehicle) {
  const MavCase a = load_mav_case(kOpenLoop);
  const MavCase b = load_mav_case(kOpenLoop, {{"vehicle.body.mass", "70 mg"},
                                              {"vehicle.wing.hinge_stiffness", "2 uN*m/rad"}});
  EXPECT_DOUBLE_EQ(a.model.vehicle.body.mass, 60e-6);
  EXPECT_DOUBLE_EQ(b.model.vehicle.body.mass, 70e-6);
  EXPECT_DOUBLE_EQ(b.model.vehicle.wings[0].hinge_stiffness, 2e-6);
  EXPECT_DOUBLE_EQ(b.model.vehicle.wings[1].hinge_stiffness, 2e-6);
  // The resolved values name the vehicle's keys under `vehicle`.
  EXPECT_DOUBLE_EQ(b.resolved.values["vehicle"]["body"]["mass"].get<double>(), 70e-6);
  EXPECT_EQ(b.resolved.values["vehicle"]["preset"].get<std::string>(), "MAV_I");
  // A bad value names the --set, and a key of the preset file its file and line.
  try {
    load_mav_case(kOpenLoop, {{"vehicle.wing.com", "[0 mm, 30 mm]"}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--set vehicle.wing.com=[0 mm, 30 mm]: vehicle.wing"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the planform's span"), std::string::npos);
  }
  try {
    load_mav_case(kOpenLoop, {{"vehicle.body.length", "1 mm"}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.body.head_to_com: longer than the body"),
              std::string::npos) << e.what();
  }
}

TEST_F(VehicleFile, AnInlineVehicleAndAVehicleFileEqualThePreset) {
  // The case with its vehicle section replaced by the preset file's text, inline and by file.
  std::ifstream in(std::string(FLAPSIM_SOURCE_DIR) + "/cases/vehicles/mav1.yaml");
  std::stringstream vt;
  vt << in.rdbuf();
  const std::string vehicle_file = write("mav1_copy.yaml", vt.str());
  std::ifstream cin(kOpenLoop);
  std::stringstream ct;
  ct << cin.rdbuf();
  std::string case_text = ct.str();
  const std::string preset_line = case_text.substr(case_text.find("  preset: MAV_I"));
  const std::string line = preset_line.substr(0, preset_line.find('\n'));
  std::string by_file = case_text, inline_def = case_text;
  by_file.replace(by_file.find(line), line.size(), "  file: mav1_copy.yaml");
  std::string indented;
  std::stringstream vs(vt.str());
  for (std::string l; std::getline(vs, l);)
    if (!l.empty() && l[0] != '#' && l.rfind("kind:", 0) != 0) indented += "  " + l + "\n";
  inline_def.replace(inline_def.find(line) , line.size() + 1, indented);
  const MavCase p = load_mav_case(kOpenLoop);
  for (const std::string& text : {by_file, inline_def}) {
    const MavCase c = load_mav_case(write("case.yaml", text));
    EXPECT_TRUE(c.warnings.empty());
    const auto& a = p.model.vehicle;
    const auto& b = c.model.vehicle;
    EXPECT_EQ(a.body.mass, b.body.mass);
    EXPECT_EQ(a.body.inertia, b.body.inertia);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(a.wings[i].inertia, b.wings[i].inertia);
      EXPECT_EQ(a.wings[i].root_b, b.wings[i].root_b);
      EXPECT_EQ(a.wings[i].com_i, b.wings[i].com_i);
      EXPECT_EQ(p.model.aero.wing_elements[i].size(), c.model.aero.wing_elements[i].size());
    }
  }
  // A vehicle by preset takes no other keys in the case.
  std::string mixed = case_text;
  mixed.replace(mixed.find(line), line.size(), line + "\n  body: {mass: 1 mg}");
  try {
    load_mav_case(write("mixed.yaml", mixed));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.body: a vehicle given by preset or file is changed with --set"),
              std::string::npos) << e.what();
  }
}

TEST_F(VehicleFile, APlanformInTheAeroSectionIsAnError) {
  try {
    load_mav_case(kOpenLoop, {{"aero.wing.planform.span", "15 mm"}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the planform belongs to the vehicle"), std::string::npos);
  }
}

}  // namespace
}  // namespace flapsim::config
