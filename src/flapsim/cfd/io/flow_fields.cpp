#include "flapsim/cfd/io/flow_fields.hpp"

#include <fmt/format.h>

namespace flapsim::cfd::io {

using mesh::Index;

FlowFieldWriter::FlowFieldWriter(const std::filesystem::path& dir, const FlowSimulation& sim, bool write_files)
    : dir_(dir), sim_(sim), write_files_(write_files) {
  if (!write_files_) return;
  for (const auto& b : sim.flow_case().blocks) pvd_.emplace_back(dir / fmt::format("{}.pvd", b.name));
}

void FlowFieldWriter::write(long index, double series_value) {
  if (!write_files_) {
    ++written_;
    series_.emplace_back(index, series_value);
    return;
  }
  const fvm::FlowState& state = sim_.state();
  const std::vector<mesh::Vec3> vorticity = sim_.solver().vorticity(state);
  const auto& cp = sim_.solver().overset();
  for (int b = 0; b < sim_.n_blocks(); ++b) {
    const mesh::Mesh& bm = sim_.block_mesh(b);
    const Index off = sim_.blocks_union().cell_offsets[static_cast<std::size_t>(b)];
    CellField u{"velocity", 3, {}}, p{"pressure", 1, {}}, w{"vorticity", 3, {}}, st{"status", 1, {}};
    const auto n = static_cast<std::size_t>(bm.n_cells());
    u.values.reserve(3 * n), p.values.reserve(n), w.values.reserve(3 * n), st.values.reserve(n);
    for (Index cell = 0; cell < bm.n_cells(); ++cell) {
      const Index g = off + cell;
      for (int k = 0; k < 3; ++k) u.values.push_back(state.velocity[g][k]);
      p.values.push_back(state.pressure[g]);
      for (int k = 0; k < 3; ++k) w.values.push_back(vorticity[g][k]);
      st.values.push_back(cp.empty() ? 1.0 : static_cast<double>(cp.status[g]));
    }
    const std::string name = file_name(b, index);
    const CellField fields[] = {std::move(u), std::move(p), std::move(w), std::move(st)};
    write_vtu(dir_ / name, bm, fields);
    pvd_[static_cast<std::size_t>(b)].add(series_value, name);
  }
  ++written_;
  series_.emplace_back(index, series_value);
}

std::string FlowFieldWriter::file_name(int block, long index) const {
  return fmt::format("fields/{}_{:06d}.vtu", sim_.flow_case().blocks[static_cast<std::size_t>(block)].name, index);
}

void FlowFieldWriter::resume(const std::vector<std::pair<long, double>>& series) {
  for (const auto& [index, value] : series) {
    if (write_files_)
      for (int b = 0; b < sim_.n_blocks(); ++b) pvd_[static_cast<std::size_t>(b)].add(value, file_name(b, index));
    ++written_;
    series_.emplace_back(index, value);
  }
}

}  // namespace flapsim::cfd::io
