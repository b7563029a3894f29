// Restart files of the flow solver (cfd/io/checkpoint_file, flow_checkpoint): a simulation
// resumed from a checkpoint file, in a simulation built afresh from the case, repeats the steps
// of the run that wrote it; torn and foreign files are errors naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/io/flow_checkpoint.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {
namespace {

namespace fs = std::filesystem;
using mesh::Vec3;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("flapsim_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// Writes sim's restart data, reads it back into a simulation of the same case, and runs both on.
// Returns the largest velocity difference after `after` more steps of dt (a driven block, if
// any, rotating about z).
double resumed_difference(const FlowCase& c, std::vector<std::string> driven, int before, int after, double dt) {
  const auto step = [&](FlowSimulation& sim) {
    const double t = sim.time() + dt;
    if (driven.empty()) return void(sim.advance(t, dt));
    mesh::RigidPose pose;
    pose.rotation = Eigen::AngleAxisd(0.2 * std::sin(t / dt), Vec3::UnitZ()).toRotationMatrix();
    const BlockPose bp{sim.find_block(driven.front()), pose};
    sim.advance(t, dt, std::span<const BlockPose>(&bp, 1));
  };
  FlowSimulation a(c, driven);
  for (int k = 0; k < before; ++k) step(a);
  const fs::path file = temp_dir() / "checkpoint.h5";
  {
    CheckpointWriter w(file);
    write_restart(w, "flow", a.restart_data());
    w.commit();
  }
  FlowSimulation b(c, driven);
  b.resume(read_restart(CheckpointReader(file), "flow"));
  EXPECT_EQ(b.time(), a.time());
  EXPECT_EQ(b.state().step, a.state().step);
  for (int k = 0; k < after; ++k) step(a), step(b);
  double d = 0.0;
  for (std::size_t i = 0; i < a.state().velocity.size(); ++i)
    d = std::max(d, (a.state().velocity[i] - b.state().velocity[i]).norm());
  for (std::size_t i = 0; i < a.state().pressure.size(); ++i)
    d = std::max(d, std::abs(a.state().pressure[i] - b.state().pressure[i]));
  return d;
}

TEST(FlowCheckpoint, AMovingBlockResumesFromTheFileToTheLastBit) {
  // One block driven by a client (the coupled sections' set-up), BDF2 with both history levels.
  const FlowCase c = load_flow_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/ellipse_section_flow.yaml",
                                    {{"blocks.wing.generate.n_around", "32"}, {"blocks.wing.generate.n_radial", "12"},
                                     {"blocks.wing.generate.growth", "1.25"}, {"time.step", "0.5 s"}});
  EXPECT_EQ(resumed_difference(c, {"wing"}, 3, 3, 0.5), 0.0);
}

TEST(FlowCheckpoint, AMovingOversetBlockResumesFromTheFileToTheLastBit) {
  // The moving overset cylinder (Fig. 4.20), coarse: re-assembled afresh on resume.
  const FlowCase c = load_flow_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/cfd/moving_cylinder.yaml",
                                    {{"blocks.background.generate.cells", "[48, 24]"},
                                     {"blocks.cylinder.generate.n_around", "32"},
                                     {"blocks.cylinder.generate.n_radial", "8"},
                                     {"blocks.cylinder.generate.growth", "1.2"},
                                     {"blocks.cylinder.motion.translation.x.amplitude", "0.2 m"},
                                     {"blocks.cylinder.motion.translation.x.frequency", "0.05 Hz"},
                                     {"time.step", "0.5 s"}});
  EXPECT_EQ(resumed_difference(c, {}, 3, 3, 0.5), 0.0);
}

TEST(FlowCheckpoint, TornForeignAndMismatchedFilesAreErrorsNamingTheFile) {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "torn.h5") << "HDF";  // a file cut short
  try {
    CheckpointReader r(dir / "torn.h5");
    FAIL() << "a torn file was read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("torn.h5: not an HDF5 checkpoint"), std::string::npos) << e.what();
  }
  {
    CheckpointWriter w(dir / "other.h5");
    w.put("something", 1.0);
    w.commit();
  }
  try {
    read_restart(CheckpointReader(dir / "other.h5"), "flow");
    FAIL() << "a checkpoint without flow data was read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("other.h5: not a flapsim checkpoint of this kind: no 'flow/time'"),
              std::string::npos) << e.what();
  }
  // An uncommitted writer leaves nothing behind, the old file intact.
  { CheckpointWriter w(dir / "other.h5"); w.put("something", 2.0); }
  EXPECT_FALSE(fs::exists(dir / "other.h5.tmp"));
  EXPECT_EQ(CheckpointReader(dir / "other.h5").number("something"), 1.0);
  // Restart data of another mesh.
  const FlowCase small = load_flow_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/cfd/cavity_re100.yaml",
                                        {{"blocks.cavity.generate.cells", "[8, 8]"}});
  const FlowCase large = load_flow_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/cfd/cavity_re100.yaml",
                                        {{"blocks.cavity.generate.cells", "[10, 10]"}});
  FlowSimulation a(small), b(large);
  try {
    b.resume(a.restart_data());
    FAIL() << "restart data of another mesh were accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the restart data do not fit this case: block 'cavity' has 121 points, 81 saved"),
              std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flapsim::cfd::io
