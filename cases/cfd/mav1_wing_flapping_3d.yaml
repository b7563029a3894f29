# The MAV I wing (cases/wing/mav1_passive_p4.yaml) flapping in air in 3D with prescribed
# kinematics: the active study of Sec. 2.3.3 with dtheta = 0.5 pi (spec/cases.md R3;
# cases/wing/active_half_pi.yaml is its QS side): stroke phi = 60 deg sin(2 pi 100 Hz t) about the
# vertical axis through the root, pitch theta = -0.995 rad cos(2 pi 100 Hz t) about the span (the
# leading edge leads in each half-stroke; the wing tier's convention, spec/dynamics.md §1.2, with
# F0 the case's axes: phi about x, then theta about the carried y). The dissertation's CFD of
# this motion plots a lift of 0-2 mN. The wing block comes from the wing case's planform
# (generate: {type: wing}); the background is wide enough for the whole stroke. Re ~ 2000 (tip
# speed about 10 m/s on the 2.93 mm mean chord). The passive wing driven by the CFD moment is the
# next step (issue 12).
# Frames: the case's axes are the wing axes at phi = theta = 0 (x toward the leading edge,
# which points up: the stroke axis; y along the span; z the stroke direction at mid-stroke).
#   flapsim cfd cases/cfd/mav1_wing_flapping_3d.yaml --out runs/mav1_wing_flapping
name: mav1_wing_flapping_3d
kind: flow
fluid: {density: 1.2 kg/m^3, kinematic_viscosity: 1.5e-5 m^2/s}   # air at 20 deg C
time: {scheme: bdf2, step: 50 us, end: 10 ms}                       # one cycle, 200 steps
solver:
  outer_iterations: 30
  first_step_outer_iterations: 100
  tolerance: 1e-5
assembly: {method: search, interpolation: linear}
blocks:
  background:
    generate: {type: box, lo: [-12 mm, -8 mm, -24 mm], hi: [10 mm, 24 mm, 24 mm], cells: [22, 32, 48]}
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
    motion:
      type: flapping
      root: [0 mm, 0 mm, 0 mm]
      stroke_axis: [1, 0, 0]      # vertical: the leading edge's direction at theta = 0
      hinge_axis: [0, 1, 0]       # the span (the pitch axis of the planform)
      flap: {type: sinusoid, amplitude: 60 deg, frequency: 100 Hz}
      pitch: {type: sinusoid, amplitude: 0.995 rad, frequency: 100 Hz, phase: -90 deg}
    boundaries:
      wall: {type: wall}
forces:
  patches: [wall]
  reference: {velocity: 7.4 m/s, area: 44.8 mm^2}   # the speed at r2 = 0.55 R at mid-stroke
output: {every: 20}
