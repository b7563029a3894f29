# The flow around a 2D elliptic wing section (chord 20 mm, thickness 10 mm) in water at rest,
# for the coupled section cases of this folder: one body-fitted O-grid to ten semi-chords that
# moves rigidly with the section (the coupling drives it: no motion here), open at its outer
# circle (pressure outlet: fluid at rest far away). Time step and end come from the coupled case.
name: ellipse_section_flow
kind: flow
fluid: {density: 1000 kg/m^3, kinematic_viscosity: 1e-6 m^2/s}   # water at 20 °C
time: {scheme: bdf2, step: 0.01 s, end: 1 s}
solver:
  # Every step converged: the outer iterations stop at the tolerance. With a fixed 6-8 a step
  # the hinge moment was off by 20 % (docs/theory/fsi.md).
  outer_iterations: 40
  first_step_outer_iterations: 60
  tolerance: 1e-5
blocks:
  wing:
    generate:
      type: ellipse-o-grid
      semi_axes: [10 mm, 5 mm]
      outer_radius: 100 mm
      n_around: 64
      n_radial: 32
      growth: 1.1
    boundaries:
      wall: {type: wall}
      outer: {type: pressure-outlet}
