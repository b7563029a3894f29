# The MAV I wing (cases/wing/mav1_passive_p4.yaml) flapping in air in 3D with the wing tier's
# kinematics, prescribed: stroke phi = 60 deg sin(2 pi 100 Hz t) about the vertical axis through
# the root, and a pitch theta = -45 deg cos(2 pi 100 Hz t) about the span (phase -90 deg): the
# leading edge leads in each half-stroke, as the passive pitch of this wing does, with about its
# amplitude (the QS tier with P4, Sec. 2.3.4; the wing tier's convention, spec/dynamics.md §1.2,
# with F0 = the case's axes: phi about x, then theta about the carried y). The wing
# block comes from the wing case's planform (generate: {type: wing}); the background is wide
# enough for the whole stroke. A feature case (the passive wing driven by the CFD moment is the
# next step, issue 12): it shows the mesh and solver on a flapping wing at Re ~ 2000 (tip speed
# about 10 m/s on the 2.93 mm mean chord).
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
      pitch: {type: sinusoid, amplitude: 45 deg, frequency: 100 Hz, phase: -90 deg}
    boundaries:
      wall: {type: wall}
forces:
  patches: [wall]
  reference: {velocity: 7.4 m/s, area: 44.8 mm^2}   # the speed at r2 = 0.55 R at mid-stroke
output: {every: 20}
