# The flow around a 2D elliptic wing section of the MAV I scale (chord 3 mm, thickness 0.45 mm)
# hanging from its hinge at the top of the chord, in air at rest: one body-fitted O-grid to 15
# chords that moves rigidly with the section (the coupling drives it), open at its outer circle.
# Time step and end come from the coupled case.
name: section_air_flow
kind: flow
fluid: {density: 1.2 kg/m^3, kinematic_viscosity: 1.5e-5 m^2/s}   # air at 20 °C
time: {scheme: bdf2, step: 25 us, end: 10 ms}
solver:
  # Every step converged: the outer iterations stop at the tolerance. With a fixed 6-8 a step
  # the hinge moment was off by 20 % (docs/theory/fsi.md).
  outer_iterations: 40
  first_step_outer_iterations: 60
  tolerance: 1e-5
  # Tuned for these small steps (docs/performance.md): 0.9/0.5 instead of 0.7/0.3 takes 13
  # outer iterations a step instead of 20, and one AMG hierarchy per 10 pressure solves instead
  # of 2 (the rigidly moving block's matrix barely changes): 2.1x faster, and no further from a
  # run converged to 1e-7 (mean lift +0.55 % against +0.81 %, pitch amplitude -0.13 % against +0.51 %).
  relaxation: {velocity: 0.9, pressure: 0.5}
  pressure_solver: {method: bicgstab, preconditioner: amg, tolerance: 1e-3, max_iterations: 200, setup_reuse: 10}
blocks:
  wing:
    generate:
      type: ellipse-o-grid
      semi_axes: [1.5 mm, 0.225 mm]
      angle: 90 deg            # chord vertical: the wing hangs below its hinge
      outer_radius: 45 mm
      n_around: 96
      n_radial: 40
      growth: 1.12
    boundaries:
      wall: {type: wall}
      outer: {type: pressure-outlet}
