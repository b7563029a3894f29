#include "flapsim/aero/blade_elements.hpp"

#include <cassert>
#include <cmath>

namespace flapsim::aero {
namespace {

// ∫ ξ^k |ξ| dξ from a to b: antiderivative ξ^(k+1)|ξ|/(k+2).
double abs_moment(int k, double a, double b) {
  const auto F = [k](double x) { return std::pow(x, k + 1) * std::abs(x) / (k + 2); };
  return F(b) - F(a);
}

}  // namespace

BladeElements make_blade_elements(const Planform& planform, int n) {
  assert(n > 0);
  BladeElements e;
  const double a = planform.root_station(), b = planform.span();
  const double h = (b - a) / n;
  auto& s = e.sums;
  for (int i = 0; i < n; ++i) {
    const double r = a + (i + 0.5) * h;
    const Section sec = planform.section(r);
    const double c = sec.chord(), dh = -sec.xi_le, xd = 0.5 * (sec.xi_le + sec.xi_te);
    e.r.push_back(r);
    e.dr.push_back(h);
    e.chord.push_back(c);
    e.d_h.push_back(dh);
    e.x_d.push_back(xd);
    e.i1.push_back(abs_moment(1, sec.xi_le, sec.xi_te));
    e.i2.push_back(abs_moment(2, sec.xi_le, sec.xi_te));
    const double r2 = r * r, c2 = c * c;
    s.c_r2 += c * r2 * h;
    s.c_r3 += c * r2 * r * h;
    s.c2_r2 += c2 * r2 * h;
    s.dh_c_r2 += dh * c * r2 * h;
    s.r_c2 += r * c2 * h;
    s.r2_c2 += r2 * c2 * h;
    s.r_c3 += r * c2 * c * h;
    s.dh_r_c2 += dh * r * c2 * h;
    s.i1 += e.i1.back() * h;
    s.r_i1 += r * e.i1.back() * h;
    s.i2 += e.i2.back() * h;
    s.c2 += c2 * h;
    s.xd_c2 += xd * c2 * h;
    s.r_xd_c2 += r * xd * c2 * h;
    s.xd2_c2 += xd * xd * c2 * h;
  }
  return e;
}

}  // namespace flapsim::aero
