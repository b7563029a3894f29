#include "flapsim/calibrate/qs_history.hpp"

#include <cmath>
#include <stdexcept>

#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::calibrate {

std::vector<std::vector<double>> predict(const QsHistory& h, const aero::QsCoefficients& c) {
  const aero::QsModel model{c, h.density};
  std::vector<std::vector<double>> out(h.channels.size(), std::vector<double>(h.size()));
  for (std::size_t i = 0; i < h.size(); ++i) {
    const aero::QsLoads l = aero::qs_loads(h.elements, model, h.motion[i]);
    const aero::Vec3 m = l.moment_total();
    const Eigen::Vector3d f(l.force_total(), m.x(), m.y());
    for (std::size_t k = 0; k < h.channels.size(); ++k) out[k][i] = h.channels[k].weights[i].dot(f);
  }
  return out;
}

const std::vector<std::string>& wing_channel_names() {
  static const std::vector<std::string> names = {"lift", "drag", "hinge_moment", "normal_force", "flap_moment"};
  return names;
}

const std::vector<std::string>& section_channel_names() {
  static const std::vector<std::string> names = {"lift", "drag", "hinge_moment"};
  return names;
}

namespace {

void check_sizes(const std::vector<double>& t, std::size_t n, const std::map<std::string, std::vector<double>>& m) {
  if (n != t.size()) throw std::invalid_argument("history: motion and time samples differ in number");
  for (const auto& [name, v] : m)
    if (v.size() != t.size()) throw std::invalid_argument("history: channel '" + name + "' has the wrong length");
}

}  // namespace

QsHistory wing_history(std::string label, const wing::WingModel& model, const std::vector<double>& t,
                       const std::vector<control::AngleSample>& phi, const std::vector<control::AngleSample>& theta,
                       const std::map<std::string, std::vector<double>>& measured) {
  check_sizes(t, phi.size(), measured);
  if (theta.size() != t.size()) throw std::invalid_argument("wing history: pitch samples differ in number");
  QsHistory h;
  h.label = std::move(label);
  h.elements = model.elements;
  h.density = model.qs.density;
  h.t = t;
  for (std::size_t i = 0; i < t.size(); ++i)
    h.motion.push_back(wing::wing_motion(phi[i], theta[i].value, theta[i].rate, theta[i].accel));
  for (const auto& [name, values] : measured) {
    QsChannel c;
    c.name = name;
    c.measured = values;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double s = std::sin(theta[i].value), co = std::cos(theta[i].value);
      if (name == "lift") c.weights.emplace_back(s, 0.0, 0.0);  // f·e_x0 (spec §1.7)
      else if (name == "drag") c.weights.emplace_back(co, 0.0, 0.0);  // f·e_zs
      else if (name == "hinge_moment") c.weights.emplace_back(0.0, 0.0, 1.0);
      else if (name == "normal_force") c.weights.emplace_back(1.0, 0.0, 0.0);
      else if (name == "flap_moment") c.weights.emplace_back(0.0, 1.0, 0.0);
      else throw std::invalid_argument("wing history: unknown channel '" + name + "'");
    }
    c.unit = name == "hinge_moment" || name == "flap_moment" ? "N*m" : "N";
    h.channels.push_back(std::move(c));
  }
  return h;
}

QsHistory section_history(std::string label, const fsi::SectionQs& qs, const fsi::SectionModel& model,
                          const std::vector<double>& t, const std::vector<control::AngleSample>& theta,
                          const std::map<std::string, std::vector<double>>& measured) {
  check_sizes(t, theta.size(), measured);
  QsHistory h;
  h.label = std::move(label);
  h.elements = qs.strip;
  h.density = qs.model.density;
  h.t = t;
  std::vector<fsi::Vec3> normal;
  std::vector<fsi::LiftDragAxes> axes;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const fsi::SectionStripMotion s =
        fsi::section_strip_motion(qs, model, t[i], theta[i].value, theta[i].rate, theta[i].accel);
    h.motion.push_back(s.motion);
    normal.push_back(s.normal_0);
    axes.push_back(fsi::lift_drag_axes(model.stroke_direction, model.flap.evaluate(t[i]).rate));
  }
  for (const auto& [name, values] : measured) {
    QsChannel c;
    c.name = name;
    c.measured = values;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (name == "lift") c.weights.emplace_back(normal[i].dot(axes[i].lift), 0.0, 0.0);
      else if (name == "drag") c.weights.emplace_back(normal[i].dot(axes[i].drag), 0.0, 0.0);
      else if (name == "hinge_moment") c.weights.emplace_back(0.0, 0.0, 1.0);  // about y_w = +z_0
      else throw std::invalid_argument("section history: unknown channel '" + name + "'");
    }
    c.unit = name == "hinge_moment" ? "N*m/m" : "N/m";
    h.channels.push_back(std::move(c));
  }
  return h;
}

}  // namespace flapsim::calibrate
