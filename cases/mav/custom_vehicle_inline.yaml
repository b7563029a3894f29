# A vehicle that is not in the dissertation, defined inline from its parts (issue 13: "design any
# vehicle"): a 100-mg body (a uniform cylinder, 25 mm x 3 mm: its inertia below is that of the
# cylinder, J_x = m r^2/2, J_y = J_z = m (3 r^2 + L^2)/12) with two elliptic wings of uniform
# thin plate (span 18 mm, maximum chord 5 mm, 1.5 mg each; their CoM and inertia follow from
# the planform), on 3 uN*m/rad hinges, flapping 60 deg at 120 Hz. QS set P5 for the wings and
# the Morison body without induced flow (no body set was calibrated for it).
# Try: flapsim sweep cases/mav/custom_vehicle_inline.yaml --vary vehicle.wing.hinge_stiffness=2uN*m/rad,3uN*m/rad,4uN*m/rad
# (on an inline vehicle, --set vehicle.KEY is an ordinary key of this file).
name: custom-vehicle-inline
vehicle:
  name: custom-100mg
  body:
    mass: 100 mg
    inertia: {Jx: 112.5 mg*mm^2, Jy: 5264.6 mg*mm^2, Jz: 5264.6 mg*mm^2}
    length: 25 mm
    head_to_com: 12.5 mm
    diameter: 3 mm
  wing:                       # the right wing; the left one is its mirror image
    planform: {shape: ellipse, span: 18 mm, max_chord: 5 mm, le_offset: 0.8 mm}  # d_h of P5
    mass: 1.5 mg
    inertia: {thin_plate: true}
    root: [5 mm, 2 mm, 0 mm]
    hinge_stiffness: 3 uN*m/rad
fluid:
  medium: air
aero:
  model: qs
  wing:
    preset: P5
    elements: 20
  body:
    model: morison
    C_d: 1.0
    C_a: 1.0
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 120 Hz
time:
  end: 0.1 s
  dt: 10 us
  integrator: rk4
