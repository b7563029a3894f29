#include "flapsim/cfd/fvm/analytic.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace flapsim::cfd::fvm::analytic {

namespace {
constexpr double pi = std::numbers::pi;
}

Vec3 Poiseuille::velocity(const Vec3& x) const {
  return Vec3(u_max * 4.0 * x.y() * (height - x.y()) / (height * height), 0.0, 0.0);
}
double Poiseuille::pressure_gradient() const { return -8.0 * viscosity * u_max / (height * height); }
double Poiseuille::wall_shear_stress() const { return viscosity * 4.0 * u_max / height; }

Vec3 ManufacturedVortex::velocity(const Vec3& x) const {
  return Vec3(std::sin(pi * x.x()) * std::cos(pi * x.y()), -std::cos(pi * x.x()) * std::sin(pi * x.y()), 0.0);
}
double ManufacturedVortex::pressure(const Vec3& x) const {
  return p0 * std::cos(pi * x.x()) * std::cos(pi * x.y());
}
Vec3 ManufacturedVortex::body_force(const Vec3& x) const {
  // (u . grad) u = (pi/2) (sin 2 pi x, sin 2 pi y); lap u = -2 pi^2 u.
  const Vec3 u = velocity(x);
  const Vec3 convection(0.5 * pi * std::sin(2.0 * pi * x.x()), 0.5 * pi * std::sin(2.0 * pi * x.y()), 0.0);
  const Vec3 grad_p(-p0 * pi * std::sin(pi * x.x()) * std::cos(pi * x.y()),
                    -p0 * pi * std::cos(pi * x.x()) * std::sin(pi * x.y()), 0.0);
  return density * convection + grad_p + viscosity * 2.0 * pi * pi * u;
}

Vec3 TaylorGreen::velocity(const Vec3& x, double t) const {
  const double decay = std::exp(-2.0 * viscosity / density * t);
  return decay * Vec3(std::sin(x.x()) * std::cos(x.y()), -std::cos(x.x()) * std::sin(x.y()), 0.0);
}
double TaylorGreen::pressure(const Vec3& x, double t) const {
  const double decay = std::exp(-4.0 * viscosity / density * t);
  return 0.25 * density * (std::cos(2.0 * x.x()) + std::cos(2.0 * x.y())) * decay;
}

OscillatingCylinder oscillating_cylinder_wang(double beta) {
  const double q = 1.0 / std::sqrt(std::numbers::pi * beta);  // (pi beta)^-1/2
  return {1.0 + 4.0 * q + q * q * q, 4.0 * q + 4.0 * q * q - q * q * q};
}

OscillatingCylinder oscillating_cylinder_stokes(double beta, int terms) {
  // s = a sqrt(omega / nu) e^{i pi/4}; with beta = D^2 f / nu, a^2 omega / nu = pi beta / 2.
  const std::complex<double> s = std::sqrt(std::numbers::pi * beta / 2.0) * std::polar(1.0, std::numbers::pi / 4.0);
  // K_nu(z) ~ sqrt(pi / 2z) e^{-z} sum_k a_k(nu) / z^k, a_k = prod_{j=1..k} (4 nu^2 - (2j-1)^2) / (j 8);
  // the common prefactor cancels in K_1 / K_0.
  auto series = [&](double nu) {
    std::complex<double> sum = 1.0, term = 1.0;
    for (int k = 1; k < terms; ++k) {
      term *= (4.0 * nu * nu - (2.0 * k - 1.0) * (2.0 * k - 1.0)) / (8.0 * k) / s;
      sum += term;
    }
    return sum;
  };
  const std::complex<double> g = 1.0 + 4.0 * series(1.0) / (s * series(0.0));
  // F = -rho pi a^2 i omega U g: Re g multiplies du/dt, -Im g multiplies omega u.
  return {g.real(), -g.imag()};
}

}  // namespace flapsim::cfd::fvm::analytic
