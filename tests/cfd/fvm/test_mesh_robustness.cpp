// The solver on what gmsh makes around thin bodies (tetrahedra, pyramids, prism layers):
// SIMPLE converges with the default skewness limit and non-orthogonal corrector where the
// dissertation's unlimited scheme diverges, the limits bound what they claim, the correctors
// leave the converged solution alone, and a zero non-orthogonal limit is the uncorrected scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/fvm/flow_model.hpp"
#include "flapsim/cfd/fvm/fv_geometry.hpp"
#include "flapsim/cfd/generate/box.hpp"
#include "flapsim/cfd/generate/plate_wing.hpp"
#include "flapsim/core/error.hpp"


namespace flapsim::cfd {
namespace {

namespace fs = std::filesystem;
using mesh::Index;
using mesh::Vec3;

// A case file in a fresh temporary folder.
std::string write_case(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("flapsim_robustness_" + name);
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file.string();
}

// Steady flow at 11 deg past the 1 x 0.04 x 2 plate of the overset tests, in gmsh's tetrahedra
// (plate-wing), the outer box an inlet: the mesh on which SIMPLE diverged (docs/theory/fvm.md).
std::string plate_case() {
  return write_case("plate", R"(name: plate_tets
kind: flow
fluid: {density: 1 kg/m^3, kinematic_viscosity: 0.01 m^2/s}
time: {scheme: steady}
solver: {outer_iterations: 300, tolerance: 2e-5}  # the Barth-Jespersen limiter stalls near 1e-6
blocks:
  wing:
    generate: {type: plate-wing, chord: 1 m, span: 2 m, thickness: 0.04 m, box_lo: [-1.5 m, -1 m, -1.75 m],
               box_hi: [1.5 m, 1 m, 1.75 m], wall_size: 0.1 m, far_size: 0.25 m}
    boundaries:
      wall: {type: wall}
      outer: {type: velocity-inlet, velocity: [0.5 m/s, 0.1 m/s, 0]}
forces: {patches: [wall]}
)");
}

// The lid-driven cube at Re 100 in 6 tetrahedra per hexahedron.
std::string tet_cavity_case() {
  return write_case("cavity", R"(name: tet_cavity
kind: flow
fluid: {density: 1 kg/m^3, kinematic_viscosity: 0.01 m^2/s}
time: {scheme: steady}
solver: {outer_iterations: 2000, tolerance: 1e-9}
blocks:
  box:
    generate: {type: box, lo: [0, 0, 0], hi: [1 m, 1 m, 1 m], cells: [8, 8, 8], simplex: true}
    boundaries:
      xmin: {type: wall}
      xmax: {type: wall}
      ymin: {type: wall}
      ymax: {type: wall, velocity: [1 m/s, 0, 0]}
      zmin: {type: wall}
      zmax: {type: wall}
)");
}

// Largest per-cell gain sum_f A |r_e'e| (|1 - lambda| + |lambda|) / V of the lagged (4.17)
// gradient iteration.
double worst_gain(const mesh::Mesh& m, const fvm::FvGeometry& g) {
  std::vector<double> gain(static_cast<std::size_t>(m.n_cells()), 0.0);
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    const double lam = g.lambda[f];
    const double w = g.area[f] * g.r_e_prime_e[f].norm() * (std::abs(1 - lam) + std::abs(lam));
    gain[m.face_owner(f)] += w;
    gain[m.face_neighbour(f)] += w;
  }
  double worst = 0;
  for (Index c = 0; c < m.n_cells(); ++c) worst = std::max(worst, gain[c] / m.cell_volume(c));
  return worst;
}

TEST(SkewnessLimit, BoundsTheLaggedGradientGainOnTetrahedraAndLeavesHexahedraAlone) {
  generate::PlateWingParams p;
  p.wall_size = 0.1;
  p.far_size = 0.25;
  const mesh::Mesh tets = mesh::Mesh::from_elements(generate::plate_wing(p));
  const fvm::FvGeometry free = fvm::FvGeometry::build(tets);
  const double limit = fvm::Discretisation{}.skewness_limit;  // the default
  const fvm::FvGeometry limited = fvm::FvGeometry::build(tets, limit);
  std::printf("gmsh tetrahedra: lagged-gradient gain %.2f unlimited, %.2f limited (%d faces)\n",
              worst_gain(tets, free), worst_gain(tets, limited), limited.skewness_limited_faces);
  EXPECT_GT(worst_gain(tets, free), limit);  // the unlimited iteration can grow
  EXPECT_LE(worst_gain(tets, limited), limit * (1 + 1e-12));
  EXPECT_GT(limited.skewness_limited_faces, 0);
  EXPECT_GT(free.worst_non_orthogonality, 40 * M_PI / 180);
  const mesh::Mesh hexes =
      mesh::Mesh::from_elements(generate::box_3d(Vec3::Zero(), Vec3::Ones(), 4, 5, 6, false));
  const fvm::FvGeometry h = fvm::FvGeometry::build(hexes, limit);
  EXPECT_EQ(h.skewness_limited_faces, 0);
  EXPECT_LT(h.worst_non_orthogonality, 1e-6);
}

TEST(FlowSolver3D, SteadyFlowPastAThinPlateConvergesOnGmshTetrahedraWithTheDefaultLimits) {
  const FlowCase c = load_flow_case(plate_case(), {});
  FlowSimulation sim(c);
  const fvm::IterationReport r = sim.solve_steady();
  EXPECT_TRUE(r.converged) << "continuity " << r.continuity_residual;
  const Loads l = sim.loads("wing/wall", Vec3::Zero());
  const Vec3 u(0.5, 0.1, 0.0);
  EXPECT_GT(l.total().dot(u), 0.0);                    // drag along the stream
  EXPECT_LT(std::abs(l.total().z()), 1e-2 * l.total().norm());  // symmetric about z = 0
}

TEST(FlowSolver3D, TheUnlimitedSkewnessCorrectionsOfTheDissertationDivergeThere) {
  const FlowCase c = load_flow_case(plate_case(), {{"solver.skewness_limit", "off"}});
  FlowSimulation sim(c);
  EXPECT_THROW(sim.solve_steady(), SimulationError);
}

TEST(NonOrthogonalCorrectors, LeaveTheConvergedSolutionUnchanged) {
  std::vector<Vec3> u[2];
  for (int k = 0; k < 2; ++k) {
    const FlowCase c =
        load_flow_case(tet_cavity_case(), {{"solver.non_orthogonal_correctors", std::to_string(k + 1)}});
    FlowSimulation sim(c);
    EXPECT_TRUE(sim.solve_steady().converged);
    u[k] = sim.state().velocity;
  }
  double worst = 0;
  for (std::size_t i = 0; i < u[0].size(); ++i) worst = std::max(worst, (u[0][i] - u[1][i]).norm());
  EXPECT_LT(worst, 1e-6);  // lid speed 1 m/s
}

TEST(NonOrthogonalLimit, ZeroIsTheUncorrectedScheme) {
  std::vector<Vec3> u[2];
  const std::map<std::string, std::string> settings[2] = {
      {{"solver.non_orthogonal_limit", "0"}, {"solver.outer_iterations", "40"}},
      {{"solver.non_orthogonal_correction", "false"}, {"solver.outer_iterations", "40"}}};
  for (int k = 0; k < 2; ++k) {
    FlowSimulation sim(load_flow_case(tet_cavity_case(), settings[k]));
    sim.solve_steady();
    u[k] = sim.state().velocity;
  }
  for (std::size_t i = 0; i < u[0].size(); ++i) ASSERT_EQ(u[0][i], u[1][i]);
}

}  // namespace
}  // namespace flapsim::cfd
