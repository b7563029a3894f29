# A circular cylinder oscillating with small amplitude in a viscous fluid at rest, against Stokes
# (1851) and Wang (1968): D = 20 mm, f = 1 Hz, nu = 4e-7 m^2/s, so beta = D^2 f / nu = 1000, and
# amplitude 0.5 mm (KC = 2 pi A / D = 0.157). The whole O-grid (to 40 radii, open at its outer
# circle) moves with the cylinder: x(t) = A (1 - cos 2 pi f t), starting from rest. Wang's
# expansion gives an added-mass coefficient C_a = 1.0714 and a damping k' = 0.0726 (force
# F = -rho pi a^2 (C_a du/dt + k' omega u)); tests/validation fits them to the last period.
#   flapsim cfd cases/cfd/oscillating_cylinder_stokes.yaml --out runs/oscillating_cylinder
name: oscillating_cylinder_stokes
kind: flow
fluid: {density: 1000 kg/m^3, kinematic_viscosity: 4e-7 m^2/s}
time: {scheme: bdf2, step: 10 ms, end: 3 s}
solver:
  # Every step converged (stops at the tolerance): with a fixed 6 a step C_a came out 3 % high.
  outer_iterations: 40
  first_step_outer_iterations: 60
  tolerance: 1e-6
blocks:
  cylinder:
    generate: {type: o-grid, radius: 10 mm, outer_radius: 400 mm, n_around: 64, n_radial: 73, growth: 1.08}
    motion:
      translation:
        x: {offset: 0.5 mm, amplitude: 0.5 mm, frequency: 1 Hz, phase: -90 deg}
    boundaries:
      wall: {type: wall}
      outer: {type: pressure-outlet}
forces:
  patches: [wall]
output: {every: 50}
