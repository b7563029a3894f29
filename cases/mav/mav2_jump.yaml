# MAV II jumping from the ground in air at 110 Hz (dissertation Sec. 3.8.5; spec/cases.md R11,
# qualitative): symmetric flapping, zero bias (the "baseline" jump: a short jump, then a fall with
# large pitch from about 0.46 s; the configuration is pitch-unstable). Leg-ground bounce (3.60) with
# k_leg = 1 N/m (Table 3.4). Not reported, chosen here: amplitude pi/3; two leg tips at the tail
# end of the body (x_b = -(l_b - l_c) = -5 mm), 3 mm in front of and behind the axis; wing QS set
# P11 with its corrections (the in-air set is not stated, spec/cases.md R12), no induced flow.
# Try --set kinematics.flap.bias=0.05 for the "small bias" jump.
name: mav2-jump
vehicle:
  preset: MAV_II
fluid:
  medium: air
aero:
  model: qs
  wing:
    preset: P11
    elements: 20
  body:
    model: morison
    preset: P12               # Table 3.3: d_e 1.6 mm, C_b,d 2.0, C_b,a 2.5
corrections: P13              # Table 3.4: alpha_v 1.3, alpha_a 0.63, pitch limit 0.55 rad with
                              # k_c 10 uN*m/rad and c_c 0.01 uN*m*s/rad, k_leg 1 N/m
ground:
  legs: [[-5 mm, 0 mm, 3 mm], [-5 mm, 0 mm, -3 mm]]
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 110 Hz
    bias: 0 rad
time:
  end: 0.5 s
  integrator: rk4
