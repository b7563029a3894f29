# MAV I with the P-only body-pitch controller of Sec. 3.8.1 (spec/cases.md R7): the stroke bias
# b_i = beta_0 + K_b,p(5) (theta_b - theta_b,ref) with |K_b,p(5)| = 5 rad/rad, reference theta_b = 0,
# both wings alike. The sign is not legible in the dissertation; the stabilising sign in this
# spec's conventions is the one below (with +5 the pitch diverges faster than open loop).
# Reported: closed loop confines the body pitch and strongly reduces the horizontal drift
# compared with the open loop (mav1_open_loop.yaml). Sampling period not reported: 1 ms (10 steps).
name: mav1-pitch-control
vehicle:
  preset: MAV_I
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
    amplitude: 60 deg         # Phi_0
    frequency: 100 Hz
    bias: 0 deg               # beta_0
control:
  sampling_period: 1 ms
  reference: [0, 0, 0, 0, 0, 0]   # [x_b, y_b, z_b, yaw, pitch, roll] (SI)
  bias_gains:
    wing1: {P: [0, 0, 0, 0, -5, 0]}
    wing2: {P: [0, 0, 0, 0, -5, 0]}
time:
  end: 0.2 s
  dt: 10 us
  integrator: rk4
