# Unsteady flow around a cylinder, benchmark 2D-2 of Schaefer & Turek (1996) (Re = 100, periodic
# vortex shedding; published intervals in tests/data/schaefer_turek_1996_2d2.csv): the channel and
# mesh of schaefer_turek_2d1.yaml with u_max = 1.5 m/s (U_mean = 1 m/s). BDF2 at 2.5 ms, every
# step's outer iterations to the tolerance (with a fixed 6 the amplitudes converge only about first
# order in the step: docs/theory/fvm.md). Shedding starts from the round-off asymmetry of the mesh
# and is periodic after about 5 s. About 20 minutes on one core; scripts/schaefer_turek_2d2.py
# runs it and reads St, c_D,max and c_L,max off forces.csv.
#   flapsim cfd cases/cfd/schaefer_turek_2d2.yaml --out runs/st2d2
name: schaefer_turek_2d2
kind: flow
fluid: {density: 1 kg/m^3, kinematic_viscosity: 1e-3 m^2/s}
time: {scheme: bdf2, step: 2.5 ms, end: 8 s}
solver:
  outer_iterations: 100
  first_step_outer_iterations: 300
  tolerance: 1e-6
  gradient: least-squares
blocks:
  channel:
    generate: {type: channel-cylinder, n_around: 128, n_radial: 24, growth: 1.08}
    boundaries:
      inlet:
        type: velocity-inlet
        velocity: {profile: parabolic, max: 1.5 m/s, from: [0 m, 0 m], to: [0 m, 0.41 m]}
      outlet: {type: pressure-outlet}
      walls: {type: wall}
      cylinder: {type: wall}
forces:
  patches: [cylinder]
  moment_point: [0.2 m, 0.2 m]
  reference: {velocity: 1 m/s, length: 0.1 m}
probes:
  front: [0.15 m, 0.2 m]
  rear: [0.25 m, 0.2 m]
output: {every: 0}
