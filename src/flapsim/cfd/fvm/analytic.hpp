#pragma once
/// @file
/// Exact solutions of the incompressible Navier-Stokes equations that the flow solver is verified
/// against: plane Poiseuille flow, a manufactured steady vortex array with its source term, and
/// the decaying Taylor-Green vortices.
#include "flapsim/cfd/fvm/flow_model.hpp"

namespace flapsim::cfd::fvm::analytic {

using mesh::Vec3;

/// Plane Poiseuille flow between walls y = 0 and y = h: u = u_max 4 y (h - y) / h^2, v = 0, and
/// the pressure gradient that drives it, dp/dx = -8 mu u_max / h^2.
struct Poiseuille {
  double u_max = 1.0;
  double height = 1.0;
  double viscosity = 1.0;
  Vec3 velocity(const Vec3& x) const;
  double pressure_gradient() const;
  /// Shear force per unit length of one wall on the fluid's side [N/m^2 * m]: mu 4 u_max / h.
  double wall_shear_stress() const;
};

/// Steady manufactured solution on any 2D domain: u = (sin(pi x) cos(pi y), -cos(pi x) sin(pi y))
/// (divergence-free), p = p0 cos(pi x) cos(pi y), with the body force that makes it exact:
/// f = rho (u . grad) u + grad p - mu lap u.
struct ManufacturedVortex {
  double density = 1.0;
  double viscosity = 0.05;
  double p0 = 0.5;
  Vec3 velocity(const Vec3& x) const;
  double pressure(const Vec3& x) const;
  Vec3 body_force(const Vec3& x) const;
};

/// Decaying Taylor-Green vortices (Taylor & Green 1937), an unsteady exact solution:
/// u = (sin x cos y, -cos x sin y) e^{-2 nu t}, p = p_ref + rho/4 (cos 2x + cos 2y) e^{-4 nu t},
/// nu = viscosity / density (lengths in metres, one vortex per pi x pi square).
struct TaylorGreen {
  double density = 1.0;
  double viscosity = 0.01;
  Vec3 velocity(const Vec3& x, double t) const;
  double pressure(const Vec3& x, double t) const;
};

/// Force on a circular cylinder oscillating with small amplitude (KC << 1) in a viscous fluid at
/// rest, per unit length: F = -rho pi a^2 (C_a du/dt + k' omega u), u the cylinder's velocity.
/// Stokes (1851): C_a + i k' = 1 + 4 K_1(s) / (s K_0(s)) with s = a sqrt(i omega / nu)
/// (linearised Navier-Stokes, exact as KC -> 0).
struct OscillatingCylinder {
  double added_mass = 1.0;  ///< C_a (1: potential flow)
  double damping = 0.0;     ///< k'
};
/// Wang (1968)'s expansion in beta = D^2 f / nu (Sarpkaya's frequency parameter) for beta >> 1:
/// C_a = 1 + 4 (pi beta)^-1/2 + (pi beta)^-3/2, k' = 4 (pi beta)^-1/2 + 4 (pi beta)^-1
/// - (pi beta)^-3/2 (his C_M - 1 and, via k' = 8 KC C_D / (3 pi^3), his C_D).
OscillatingCylinder oscillating_cylinder_wang(double beta);
/// Stokes' Bessel form evaluated with the large-argument series of K_0 and K_1 (Abramowitz &
/// Stegun 9.7.2, `terms` terms): an independent check of the expansion, valid for beta >~ 10.
OscillatingCylinder oscillating_cylinder_stokes(double beta, int terms = 8);

}  // namespace flapsim::cfd::fvm::analytic
