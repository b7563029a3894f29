# MAV I in free flight, open loop (dissertation Sec. 3.8.1 and 3.8.3, cases (I); spec/cases.md R7,
# R9): symmetric flapping phi_hat = (pi/3) sin(2 pi 100 t), zero bias, body initially at rest with
# the wings at full flapping speed, wing pitch from 0. Wing QS set P5 (R9: accurate for all body
# states; P4 has ~50 % error in the maximum body pitch), body parameters P7 of Table 3.1.
# Reported (CFD and QS alike, 0-0.2 s): x_b, z_b within -0.15...0.05 m, body pitch -0.5...1.0 rad.
# This file is case (II) of R9: stroke bias 0.1 rad.
# Planform: not tabulated; c(r) = 4 mm sin^0.6(pi r / 15.3 mm) as in cases/wing/mav1_passive_p4.yaml.
name: mav1-open-loop-bias
vehicle:
  preset: MAV_I               # Appendix B, hinge 1.5 uN*m/rad (Table 2.4)
fluid:
  medium: air
aero:
  model: qs
  wing:
    preset: P5
    planform:
      shape: bio
      span: 15.3 mm
      max_chord: 4.0 mm
      exponent: 0.6
      le_offset: 0.8 mm       # d_h of Table 2.4
    elements: 20
  body:
    model: morison
    diameter: 3 mm            # d_e, Table 3.1
    C_d: 1.0
    C_a: 1.0
    induced_flow:             # P7 (Table 3.1)
      r_c: 1.25 mm
      c_loc: 1.8
      theta_c: 0.995 rad
      phase_lag: 45 deg       # 2 pi f dt_phi = 0.25 pi
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
    bias: 0.1 rad
time:
  end: 0.2 s
  dt: 10 us
  integrator: rk4
