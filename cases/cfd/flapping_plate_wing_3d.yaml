# A rigid rectangular plate wing flapping and pitching in 3D on overset grids, with the wing
# tier's profiles (motion type `flapping`, cfd/block_motion): the plate of plate_wing_3d.yaml
# (chord 1 m along x, span 2 m along z, thickness 0.1 m, carved out of a hexahedral block inside
# a Cartesian background) strokes +-20 deg about the x axis through its root (z = -1.2 m) and
# pitches +-20 deg about its span, a quarter period ahead, at 0.5 Hz: a flapping wing's
# kinematics (Sec. 2.2) at a viscous Reynolds number (rho = 1 kg/m^3, nu = 0.01 m^2/s; Re about 200
# at the tip's 2.6 m/s peak). A feature case, not a reproduction: the dissertation's flapping
# wings are not in this form.
#   flapsim cfd cases/cfd/flapping_plate_wing_3d.yaml --out runs/flapping_plate3d
name: flapping_plate_wing_3d
kind: flow
fluid: {density: 1 kg/m^3, kinematic_viscosity: 0.01 m^2/s}
time: {scheme: bdf2, step: 0.02 s, end: 1 s}
solver:
  outer_iterations: 30         # every step to the tolerance (docs/theory/fsi.md: fixed small counts
  first_step_outer_iterations: 50   # leave unsteady forces off)
  tolerance: 1e-5
assembly: {method: search, interpolation: linear}
blocks:
  background:
    generate: {type: box, lo: [-3 m, -2 m, -3 m], hi: [3 m, 2 m, 3 m], cells: [30, 20, 30]}
    boundaries:
      xmin: {type: pressure-outlet}
      xmax: {type: pressure-outlet}
      ymin: {type: pressure-outlet}
      ymax: {type: pressure-outlet}
      zmin: {type: pressure-outlet}
      zmax: {type: pressure-outlet}
  wing:
    generate:
      type: carved-box
      lo: [-0.8 m, -0.4 m, -1.2 m]
      hi: [0.8 m, 0.4 m, 1.2 m]
      cells: [32, 16, 48]
      body_lo: [-0.5 m, -0.05 m, -1 m]
      body_hi: [0.5 m, 0.05 m, 1 m]
    transition_width: 0.1 m
    motion:                    # flapping about the root (the block's end z = -1.2 m)
      type: flapping
      root: [0 m, 0 m, -1.2 m]
      stroke_axis: [1, 0, 0]   # the stroke sweeps the span (z) through the y direction
      hinge_axis: [0, 0, 1]    # pitch about the span
      flap: {type: sinusoid, amplitude: 20 deg, frequency: 0.5 Hz}
      pitch: {type: sinusoid, amplitude: 20 deg, frequency: 0.5 Hz, phase: 90 deg}
    boundaries:
      wall: {type: wall}
forces:
  patches: [wall]
  reference: {velocity: 2 m/s, area: 2 m^2}  # about the peak speed at 3/4 span
output: {every: 10}
