# The flow of cases/fsi/mav1_wing_passive_3d.yaml: the MAV I wing block (generated from the wing
# case's planform) in a background box wide enough for the whole 120-degree stroke at the
# passive wing's pitch, in air (the prescribed case's box, 6 mm deeper below the root: at
# t = 7.5 ms, pitched 70 deg, the wing block's corner left it, and the run stopped there). The
# wing block has no motion of its own: the coupled case places it at every step from the flap
# angle and the pitch the hinge moment drives. Same mesh and solver settings as the prescribed
# flapping case cases/cfd/mav1_wing_flapping_3d.yaml (91 170 cells).
# Frames: the case's axes are the wing axes as meshed (x toward the leading edge, which points
# up: the stroke axis; y along the span, the pitch axis; z the stroke direction at mid-stroke).
name: mav1_wing_3d_flow
kind: flow
fluid: {density: 1.2 kg/m^3, kinematic_viscosity: 1.5e-5 m^2/s}   # air at 20 deg C
time: {scheme: bdf2, step: 50 us, end: 10 ms}                       # replaced by the coupled case
solver:
  outer_iterations: 30
  first_step_outer_iterations: 100
  tolerance: 1e-5
assembly: {method: search, interpolation: linear}
blocks:
  background:
    generate: {type: box, lo: [-12 mm, -14 mm, -24 mm], hi: [10 mm, 24 mm, 24 mm], cells: [22, 38, 48]}
    boundaries:
      xmin: {type: pressure-outlet}
      xmax: {type: pressure-outlet}
      ymin: {type: pressure-outlet}
      ymax: {type: pressure-outlet}
      zmin: {type: pressure-outlet}
      zmax: {type: pressure-outlet}
  wing:
    generate:
      type: wing
      wing_case: ../wing/mav1_passive_p4.yaml
      thickness: 0.1 mm
      cells_per_chord: 6
      margin: 4 mm
      far_size: 1 mm              # the background's cells
    transition_width: 2.5 mm
    boundaries:
      wall: {type: wall}
forces:
  patches: [wall]
  reference: {velocity: 7.4 m/s, area: 44.8 mm^2}   # the speed at r2 = 0.55 R at mid-stroke
output: {every: 20}
