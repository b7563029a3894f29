#pragma once
/// @file
/// Flow fields of a FlowSimulation written per block as .vtu files (velocity, pressure,
/// vorticity, overset status) with one ParaView .pvd series per block.
#include <filesystem>
#include <vector>

#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/io/vtu.hpp"

namespace flapsim::cfd::io {

class FlowFieldWriter {
 public:
  /// Writes an empty `<block>.pvd` per block into `dir` (fields go to `dir/fields/`).
  /// `write_files` false (the ranks of a parallel run other than the first): the series is kept
  /// and nothing is written.
  FlowFieldWriter(const std::filesystem::path& dir, const FlowSimulation& sim, bool write_files = true);
  /// Writes the current fields as `fields/<block>_<index>.vtu` and adds them to the series at
  /// `series_value` (the time; steady runs: the iteration, so that ParaView does not stack them).
  void write(long index, double series_value);
  long written() const { return written_; }
  /// The (index, series value) of every write so far, for a restart file.
  const std::vector<std::pair<long, double>>& series() const { return series_; }
  /// Continues the series of a run being resumed: its earlier writes (their files are there)
  /// enter the .pvd files again, nothing is written to fields/.
  void resume(const std::vector<std::pair<long, double>>& series);

 private:
  std::filesystem::path dir_;
  const FlowSimulation& sim_;
  bool write_files_;
  std::vector<PvdWriter> pvd_;
  long written_ = 0;
  std::vector<std::pair<long, double>> series_;
  std::string file_name(int block, long index) const;
};

}  // namespace flapsim::cfd::io
