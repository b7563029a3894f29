# MAV II in air at 100 Hz: the sensitivity studies of Sec. 3.8.6 (spec/cases.md R12), 0-0.25 s,
# Phi_0 = pi/3, pitch-limit parameters of Table 3.4, QS parameters "Tables 3.1 and 3.3" as printed
# (wing set presumably P11, body P12; spec: ambiguous). Reported (qualitative):
#  (a) added-mass correction alpha_a 0.63 vs 1.00: small effect in air:
#        flapsim sweep cases/mav/mav2_air_sensitivity.yaml --vary aero.wing.alpha_a=0.63,1.0
#  (b) with/without the ground model (3.60): initial response differs strongly, later x_b and
#      pitch trends similar: this file has the ground model; drop it with a copy without `ground:`
#  (c) hinge stiffness 1.8, 3.0, 4.0, 6.0 uN*m/rad without collision and ground models: one of them
#      climbs highest (the value is lost in print):
#        flapsim sweep cases/mav/mav2_air_sensitivity.yaml \
#          --vary vehicle.wing.hinge_stiffness="1.8 uN*m/rad,3 uN*m/rad,4 uN*m/rad,6 uN*m/rad"
#        (on a copy without hinge_limit and ground)
# Leg tips as in mav2_jump.yaml (not reported).
name: mav2-air-sensitivity
vehicle:
  preset: MAV_II
fluid:
  medium: air
aero:
  model: qs
  wing:
    preset: P11
    elements: 20
    alpha_v: 1.3
    alpha_a: 0.63
  body:
    model: morison
    diameter: 1.6 mm
    C_d: 2.0
    C_a: 2.5
hinge_limit:
  theta_limit: 0.55 rad
  k_c: 10 uN*m/rad
  c_c: 0.01 uN*m*s/rad
ground:
  leg_stiffness: 1.0 N/m
  legs: [[-5 mm, 0 mm, 3 mm], [-5 mm, 0 mm, -3 mm]]
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
time:
  end: 0.25 s
  integrator: rk4
