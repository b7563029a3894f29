#include "flapsim/cfd/io/flow_checkpoint.hpp"

#include <cmath>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {

namespace {

using mesh::Vec3;

std::span<const double> flat(const std::vector<Vec3>& v) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  return {v.empty() ? nullptr : v.front().data(), 3 * v.size()};
}

std::vector<Vec3> vectors(const CheckpointReader& in, const std::string& name) {
  const std::vector<double> d = in.doubles(name);
  if (d.size() % 3 != 0) throw IoError(fmt::format("{}: '{}' is not a list of 3-vectors", in.path().string(), name));
  std::vector<Vec3> v(d.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return v;
}

// translation, rotation (column-major), pivot
std::vector<double> pose_values(const mesh::RigidPose& p) {
  std::vector<double> v(p.translation.data(), p.translation.data() + 3);
  v.insert(v.end(), p.rotation.data(), p.rotation.data() + 9);
  v.insert(v.end(), p.pivot.data(), p.pivot.data() + 3);
  return v;
}

mesh::RigidPose pose_of(const CheckpointReader& in, const std::string& name) {
  const auto d = in.doubles(name);
  if (d.size() != 15) throw IoError(fmt::format("{}: '{}' is malformed", in.path().string(), name));
  mesh::RigidPose p;
  p.translation = Vec3(d[0], d[1], d[2]);
  p.rotation = Eigen::Map<const mesh::Mat3>(d.data() + 3);
  p.pivot = Vec3(d[12], d[13], d[14]);
  return p;
}

}  // namespace

void write_restart(CheckpointWriter& out, const std::string& g, const FlowSimulation::Restart& r) {
  const fvm::FlowState& s = r.state;
  out.put(g + "/time", s.time);
  const std::int64_t ints[2] = {s.step, s.levels};
  out.put(g + "/step_levels", std::span<const std::int64_t>(ints, 2));
  out.put(g + "/velocity", flat(s.velocity));
  out.put(g + "/pressure", s.pressure);
  out.put(g + "/flux", s.flux);
  out.put(g + "/boundary_velocity", flat(s.boundary_velocity));
  out.put(g + "/boundary_pressure", s.boundary_pressure);
  out.put(g + "/volume", s.volume);
  out.put(g + "/face_correction", s.face_correction);
  for (int k = 0; k < 2; ++k) {
    out.put(fmt::format("{}/velocity_old{}", g, k), flat(s.velocity_old[k]));
    out.put(fmt::format("{}/volume_old{}", g, k), s.volume_old[k]);
    out.put(fmt::format("{}/face_correction_old{}", g, k), s.face_correction_old[k]);
  }
  out.put(g + "/swept_old", s.swept_old);
  const fvm::FlowSolver::Memory& m = r.memory;
  for (int k = 0; k < 3; ++k) out.put(fmt::format("{}/memory/grad_u{}", g, k), flat(m.grad_u[k]));
  out.put(g + "/memory/grad_p", flat(m.grad_p));
  out.put(g + "/memory/grad_pc", flat(m.grad_pc));
  out.put(g + "/memory/relaxation", m.relaxation_memory);
  out.put(g + "/memory/iface_velocity_flux", m.iface_velocity_flux);
  out.put(g + "/memory/pc", std::span<const double>(m.pc.data(), static_cast<std::size_t>(m.pc.size())));
  out.put(g + "/memory/x", std::span<const double>(m.x.data(), static_cast<std::size_t>(m.x.size())));
  const std::int64_t n_blocks = static_cast<std::int64_t>(r.block_points.size());
  out.put(g + "/blocks", std::span<const std::int64_t>(&n_blocks, 1));
  for (std::size_t b = 0; b < r.block_points.size(); ++b) {
    out.put(fmt::format("{}/block{}/points", g, b), flat(r.block_points[b]));
    out.put(fmt::format("{}/block{}/pose", g, b), pose_values(r.poses[b]));
  }
  out.put(g + "/immersed_velocity", flat(r.immersed_velocity));
  const std::int64_t n_grid = static_cast<std::int64_t>(r.grid_placements.size());
  out.put(g + "/overset_blocks", std::span<const std::int64_t>(&n_grid, 1));
  for (std::size_t b = 0; b < r.grid_placements.size(); ++b) {
    const auto& p = r.grid_placements[b];
    const std::string k = fmt::format("{}/overset{}/", g, b);
    out.put(k + "pose", pose_values(p.pose));
    out.put(k + "face_centroids", flat(p.face_centroids));
    out.put(k + "face_area_vectors", flat(p.face_area_vectors));
    out.put(k + "cell_centroids", flat(p.cell_centroids));
  }
}

FlowSimulation::Restart read_restart(const CheckpointReader& in, const std::string& g) {
  FlowSimulation::Restart r;
  fvm::FlowState& s = r.state;
  s.time = in.number(g + "/time");
  const auto ints = in.integers(g + "/step_levels");
  if (ints.size() != 2 || ints[1] < 0 || ints[1] > 2)
    throw IoError(fmt::format("{}: '{}/step_levels' is malformed", in.path().string(), g));
  s.step = ints[0];
  s.levels = static_cast<int>(ints[1]);
  s.velocity = vectors(in, g + "/velocity");
  s.pressure = in.doubles(g + "/pressure");
  s.flux = in.doubles(g + "/flux");
  s.boundary_velocity = vectors(in, g + "/boundary_velocity");
  s.boundary_pressure = in.doubles(g + "/boundary_pressure");
  s.volume = in.doubles(g + "/volume");
  s.face_correction = in.doubles(g + "/face_correction");
  for (int k = 0; k < 2; ++k) {
    s.velocity_old[k] = vectors(in, fmt::format("{}/velocity_old{}", g, k));
    s.volume_old[k] = in.doubles(fmt::format("{}/volume_old{}", g, k));
    s.face_correction_old[k] = in.doubles(fmt::format("{}/face_correction_old{}", g, k));
  }
  s.swept_old = in.doubles(g + "/swept_old");
  fvm::FlowSolver::Memory& m = r.memory;
  for (int k = 0; k < 3; ++k) m.grad_u[k] = vectors(in, fmt::format("{}/memory/grad_u{}", g, k));
  m.grad_p = vectors(in, g + "/memory/grad_p");
  m.grad_pc = vectors(in, g + "/memory/grad_pc");
  m.relaxation_memory = in.doubles(g + "/memory/relaxation");
  m.iface_velocity_flux = in.doubles(g + "/memory/iface_velocity_flux");
  const auto pc = in.doubles(g + "/memory/pc"), x = in.doubles(g + "/memory/x");
  m.pc = Eigen::Map<const Eigen::VectorXd>(pc.data(), static_cast<Eigen::Index>(pc.size()));
  m.x = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  const auto n_blocks = in.integers(g + "/blocks");
  if (n_blocks.size() != 1 || n_blocks[0] < 1 || n_blocks[0] > 100000)
    throw IoError(fmt::format("{}: '{}/blocks' is malformed", in.path().string(), g));
  for (std::int64_t b = 0; b < n_blocks[0]; ++b) {
    r.block_points.push_back(vectors(in, fmt::format("{}/block{}/points", g, b)));
    r.poses.push_back(pose_of(in, fmt::format("{}/block{}/pose", g, b)));
  }
  r.immersed_velocity = vectors(in, g + "/immersed_velocity");
  const auto n_grid = in.integers(g + "/overset_blocks");
  if (n_grid.size() != 1 || n_grid[0] < 0 || n_grid[0] > 100000)
    throw IoError(fmt::format("{}: '{}/overset_blocks' is malformed", in.path().string(), g));
  for (std::int64_t b = 0; b < n_grid[0]; ++b) {
    const std::string k = fmt::format("{}/overset{}/", g, b);
    overset::OversetGrid::RigidPlacement p;
    p.pose = pose_of(in, k + "pose");
    p.face_centroids = vectors(in, k + "face_centroids");
    p.face_area_vectors = vectors(in, k + "face_area_vectors");
    p.cell_centroids = vectors(in, k + "cell_centroids");
    r.grid_placements.push_back(std::move(p));
  }
  return r;
}

void write_run_identity(CheckpointWriter& out, const std::string& case_name, double time_step,
                        const FlowFieldWriter& fields) {
  out.put_text("run/case_name", case_name);
  out.put("run/time_step", time_step);
  std::vector<double> index, value;
  for (const auto& [i, v] : fields.series()) index.push_back(static_cast<double>(i)), value.push_back(v);
  out.put("run/field_index", index);
  out.put("run/field_value", value);
}

void resume_run_identity(const CheckpointReader& in, const std::string& case_name, double time_step,
                         FlowFieldWriter& fields) {
  const std::string name = in.text("run/case_name");
  if (name != case_name)
    throw ConfigError(fmt::format("{}: the checkpoint is of case '{}', not '{}'", in.path().string(), name, case_name));
  if (const double dt = in.number("run/time_step"); dt != time_step)
    throw ConfigError(fmt::format("{}: the checkpoint's time step is {} s, the case's {} s: a restart keeps the step",
                                  in.path().string(), dt, time_step));
  const auto index = in.doubles("run/field_index"), value = in.doubles("run/field_value");
  if (index.size() != value.size())
    throw IoError(fmt::format("{}: the field series is malformed", in.path().string()));
  std::vector<std::pair<long, double>> series;
  for (std::size_t i = 0; i < index.size(); ++i) series.emplace_back(std::lround(index[i]), value[i]);
  fields.resume(series);
}

}  // namespace flapsim::cfd::io
