# Bad input for the CLI and config tests: negative span
name: bad-case
fluid:
  medium: air
wing:
  planform:
    shape: bio
    span: -15.3 mm
    max_chord: 4.0 mm
    le_offset: 0.8 mm
  elements: 20
  inertia:
    Jx: 73.77 mg*mm^2
    Jy: 1.365 mg*mm^2
    Jz: 75.135 mg*mm^2
    Jxy: 2.599 mg*mm^2
hinge:
  stiffness: 1.5 uN*m/rad
aero:
  model: qs
  preset: P4
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
time:
  cycles: 3
  dt: 0.01 ms
  integrator: rk4
