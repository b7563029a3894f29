# MAV I in free flight, open loop (dissertation Sec. 3.8.1 and 3.8.3, cases (I); spec/cases.md R7,
# R9): symmetric flapping phi_hat = (pi/3) sin(2 pi 100 t), zero bias, body initially at rest with
# the wings at full flapping speed, wing pitch from 0. Wing QS set P5 (R9: accurate for all body
# states; P4 has ~50 % error in the maximum body pitch), body parameters P7 of Table 3.1.
# Reported (CFD and QS alike, 0-0.2 s): x_b, z_b within -0.15...0.05 m, body pitch -0.5...1.0 rad.
# Case (II) of R9 is `--set kinematics.flap.bias=0.1` (mav1_open_loop_bias.yaml).
name: mav1-open-loop
vehicle:
  preset: MAV_I               # cases/vehicles/mav1.yaml: Appendix B, hinge 1.5 uN*m/rad (Table 2.4)
fluid:
  medium: air
aero:
  model: qs
  wing:
    preset: P5
    elements: 20
  body:
    model: morison
    preset: P7                # Table 3.1: d_e 3 mm, C_b,d = C_b,a = 1, induced flow at 100 Hz
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
    bias: 0 deg
time:
  end: 0.2 s
  dt: 10 us
  integrator: rk4
