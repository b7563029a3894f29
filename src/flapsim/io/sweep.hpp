#pragma once
/// @file
/// Parameter sweeps of single-wing or vehicle cases: a Cartesian grid of `--set` overrides, run
/// in parallel threads, reduced to one table (the kind of the dissertation's Table 2.2 for wings,
/// the hinge-stiffness and added-mass studies of Sec. 3.8.6 for vehicles).

#include <map>
#include <string>
#include <vector>

namespace flapsim::io {

/// One varied key and its values, as written on the command line ("1 uN*m/rad").
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// Parses "key=v1,v2,..." (throws ConfigError on a malformed spec).
SweepAxis parse_sweep_axis(const std::string& spec);

/// What is swept: the case kind, read from `kind:` (or a `vehicle:` section for vehicles).
enum class SweepKind { kWing, kMav };
SweepKind sweep_kind(const std::string& case_file);

/// One grid point: its overrides, SI values of the varied keys, and its outcome.
struct SweepCell {
  std::map<std::string, std::string> overrides;  ///< base --set plus this cell's values
  std::vector<std::string> given;                ///< varied values as written
  std::vector<double> si;                        ///< varied values in SI
  std::map<std::string, double> results;         ///< the run's summary results
  std::string status = "ok";                     ///< "ok" or "failed"
  std::string message;
};

/// Expands the grid (last axis fastest), parses every cell up front (so that bad input fails
/// before any run), then runs the cells on `jobs` threads. Cells that diverge are marked failed;
/// the sweep goes on. `run_dir_root`, if not empty, receives one run directory per cell.
std::vector<SweepCell> run_sweep(const std::string& case_file,
                                 const std::map<std::string, std::string>& base_overrides,
                                 const std::vector<SweepAxis>& axes, int jobs,
                                 const std::string& run_dir_root = {});

/// SI unit of a varied key in the case schema ("N*m/rad"), "" if it is not a quantity; read
/// from the case with the axis's first value set (the file itself need not have the key).
std::string sweep_unit(const std::string& case_file, const SweepAxis& axis,
                       const std::map<std::string, std::string>& overrides);

/// Writes sweep.csv and sweep.md into `dir`.
void write_sweep_tables(const std::string& dir, const std::string& case_file,
                        const std::vector<SweepAxis>& axes, const std::vector<SweepCell>& cells,
                        const std::vector<std::string>& units);

}  // namespace flapsim::io
