#pragma once
/// @file
/// A measured force history as the QS model sees it: the wing's rigid motion at each sample and
/// the measured loads, each channel a known linear functional of the QS normal force and moments.
/// This is what calibration fits against; where the history came from (a wing run, a coupled
/// CFD section, a measured CSV) only decides how it is built.
///
/// Frames: the QS wing frame F_w of aero/qs_wing.hpp (x toward the LE, y the pitch axis, z the
/// normal). A channel's value at sample i is w_i · (F_n, M_x, M_y): the normal force along z_w
/// and the moments about the root (M_x about the wing's x axis, M_y the hinge moment).

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/control/profile.hpp"
#include "flapsim/fsi/section_qs.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::calibrate {

/// One measured load channel of a history.
struct QsChannel {
  std::string name;  ///< lift, drag, hinge_moment, normal_force, flap_moment
  std::string unit;  ///< N, N/m, N*m, N*m/m
  std::vector<double> measured;
  std::vector<Eigen::Vector3d> weights;  ///< per sample: value = w · (F_n, M_x, M_y)
};

/// Motion and measured loads of one history.
struct QsHistory {
  std::string label;  ///< where it came from, for messages and output
  aero::BladeElements elements;
  double density = 0.0;  ///< [kg/m^3]
  std::vector<double> t;  ///< [s]
  std::vector<aero::WingMotion> motion;
  std::vector<QsChannel> channels;

  std::size_t size() const { return t.size(); }
};

/// The QS prediction of every channel of `h` for coefficients `c`: out[channel][sample].
std::vector<std::vector<double>> predict(const QsHistory& h, const aero::QsCoefficients& c);

/// Names of the channels a single wing's history can hold, and a coupled section's.
const std::vector<std::string>& wing_channel_names();
const std::vector<std::string>& section_channel_names();

/// A single wing's history (the wing tier's frames and definitions: lift f·e_x0, drag f·e_zs,
/// hinge moment about the pitch axis, flap moment about the wing's x axis through the root).
/// `measured` maps channel names of wing_channel_names() to values at the samples.
QsHistory wing_history(std::string label, const wing::WingModel& model, const std::vector<double>& t,
                       const std::vector<control::AngleSample>& phi, const std::vector<control::AngleSample>& theta,
                       const std::map<std::string, std::vector<double>>& measured);

/// A 2D section's history per unit span (lift and drag in the directions of fsi::lift_drag_axes,
/// hinge moment about the pitch axis): the strip of `qs` moving with the section of `model`.
QsHistory section_history(std::string label, const fsi::SectionQs& qs, const fsi::SectionModel& model,
                          const std::vector<double>& t, const std::vector<control::AngleSample>& theta,
                          const std::map<std::string, std::vector<double>>& measured);

}  // namespace flapsim::calibrate
