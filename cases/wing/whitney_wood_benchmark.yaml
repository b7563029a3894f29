# Benchmark passive wing of Whitney & Wood (2010) as used in the dissertation (Sec. 2.3.1,
# Table 2.1; spec/cases.md R1): span 15 mm, 100 Hz, k_h = 2.352 uN*m/rad, incomplete modified
# Euler with dt = 0.1 ms. Reported cycle-averaged vertical force: measured 71.6 mg, simulated 69.1 mg.
# Approximations (the data are not available here):
# - flapping: the measured non-sinusoidal profile is replaced by a 60-degree sinusoid whose phase
#   gives the tabulated phi(0) = -16.17 deg (sin(-0.2729) = -16.17/60); phi_dot(0) > 0, so
#   theta(0) = -54.85 deg in the spec's sign convention (spec/cases.md §0);
# - planform: Eristalis-like, approximated by c(r) = 4 mm sin^0.6(pi r / R) with the pitch axis
#   0.8 mm behind the LE (the passive-wing d_h of Table 2.4);
# - inertia: Table 2.1 with Jx and Jz swapped so that Jz = Jx + Jy holds (spec: ambiguous; Jx
#   enters only the driving torque), and J_xy = +3.5 (spec sign);
# - QS coefficients: P4 (Table 2.4), calibrated on a passive wing.
name: whitney-wood-benchmark
wing:
  planform:
    shape: bio
    span: 15 mm
    max_chord: 4.0 mm
    le_offset: 0.8 mm
  inertia:
    Jx: 41.3 mg*mm^2
    Jy: 1.7 mg*mm^2
    Jz: 43.0 mg*mm^2
    Jxy: 3.5 mg*mm^2
hinge:
  stiffness: 2.352 uN*m/rad
aero:
  preset: P4
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
    phase: -0.2729 rad
initial:
  theta: -54.85 deg
  theta_dot: 0
time:
  cycles: 10
  dt: 0.1 ms
  integrator: modified-euler   # Eq. (2.11), as in the dissertation
