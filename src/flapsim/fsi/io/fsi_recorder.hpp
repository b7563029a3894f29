#pragma once
/// @file
/// The CSV files of a coupled run, written as it goes, and the cycle averages of what they hold:
/// timeseries.csv (the body's motion, the fluid's loads, hinge and drive, coupling
/// sub-iterations), forces.csv (per patch: pressure and viscous force and the moment about the
/// pitch axis) and residuals.csv (the flow per step). One recorder per kind of body: the 2D
/// section (per unit span) and the 3D wing (the wing tier's columns, the QS loads along the
/// run's own motion beside them).
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/cfd/io/checkpoint_file.hpp"
#include "flapsim/fsi/fsi_case.hpp"
#include "flapsim/io/csv_recorder.hpp"

namespace flapsim::fsi::io {

/// What the cycle averages need of every recorded step (the qs_ vectors: QS side by side only).
struct CycleHistory {
  std::vector<double> t, lift, drag, power, theta, moment;
  std::vector<double> qs_lift, qs_drag, qs_moment;
};

class FsiRecorder {
 public:
  virtual ~FsiRecorder() = default;
  FsiRecorder(const FsiRecorder&) = delete;
  FsiRecorder& operator=(const FsiRecorder&) = delete;
  /// Appends the step's rows to timeseries.csv and forces.csv.
  virtual void record(const CoupledStep& s, const cfd::FlowSimulation& sim) = 0;
  /// The cycle averages over the recorded steps (and QS against CFD), for summary.json.
  virtual nlohmann::json results() const = 0;
  /// Appends the step's flow convergence to residuals.csv.
  void residual(long step, const CoupledStep& s);
  void flush();
  /// Flushes the files and writes where they stand, and the cycle history, under "recorder/".
  void save(cfd::io::CheckpointWriter& out);

 protected:
  /// `resume`: a restart file to continue the files and the history from (null: a new run).
  FsiRecorder(const std::string& dir, int dimension, const std::vector<std::string>& series_columns,
              const std::vector<std::string>& force_columns, const cfd::io::CheckpointReader* resume);
  flapsim::io::CsvRecorder series_, forces_;
  CycleHistory history_;
  double work_ = 0.0;  ///< drive work so far [J] (3D wing)

 private:
  int dimension_;
  flapsim::io::CsvRecorder residuals_;
};

/// The recorder of a section case (`section:`); `resume` as for FsiRecorder.
std::unique_ptr<FsiRecorder> make_section_recorder(const std::string& dir, const FsiCase& c,
                                                   const cfd::io::CheckpointReader* resume = nullptr);
/// The recorder of a 3D wing case (`wing:`) for the body the run couples.
std::unique_ptr<FsiRecorder> make_wing_recorder(const std::string& dir, const FsiCase& c, const WingBody& body,
                                                const cfd::io::CheckpointReader* resume = nullptr);

/// Units of the result keys ("N/m" for a section, "N" for a wing).
struct CycleUnits {
  std::string force, power, moment;
};
/// Cycle averages over the whole cycles after the case's skip_cycles (lift, drag, power, pitch
/// amplitude and mean), QS against CFD, and the pitch's own frequency about `rest_angle` (free
/// decay: from its zero crossings).
nlohmann::json cycle_results(const CycleHistory& h, const FsiCase& c, double rest_angle, bool qs, const CycleUnits& u);

/// Trapezoidal mean of y over the samples with t >= t0 (NaN if none).
double window_mean(const std::vector<double>& t, const std::vector<double>& y, double t0);

}  // namespace flapsim::fsi::io
