# MAV II under water, test 2 of Sec. 3.8.4 (Fig. 3.15; b_0 = 0 here; spec/cases.md R10): deionized water, 13 Hz,
# symmetric wings, phi_hat = 0.3 sin(2 pi 13 t) + beta_0(t) with the drifting bias of Eqs. (3.57),
# (3.58): beta_0 = a_0 t + b_0 until t_c, then constant; a_0 = -1.0 rad/s, b_0 = -0.05 rad
# (signs not legible in the dissertation: chosen negative). Wing P11, body P12, corrections P13,
# induced flow off, strongly coupled added mass (3.54). Reported over 0-2.5 s: a linear rise of
# x_b, a parabolic horizontal drift, cycle-averaged pitch right; x_b, z_b within 0-0.16 m,
# pitch -0.5...1.0 rad. Test 2 (Fig. 3.15) only changes b_0 to 0: mav2_underwater_test2.yaml.
# Choices where the dissertation is silent: t_c = 0.1 s (not reported); the displaced volume
# for buoyancy defaults to the body cylinder pi/4 d_e^2 l_b (not reported); the leg-ground model
# of P13 is not included in this case (the vehicle starts clear of the tank floor).
name: mav2-underwater-test2
vehicle:
  preset: MAV_II              # cases/vehicles/mav2.yaml: Appendix B, hinge 2.44 uN*m/rad (Table 3.2)
fluid:
  medium: water
aero:
  model: qs
  wing:
    preset: P11               # Table 3.2, with the sin(2 alpha)-corrected rotational force
    elements: 20
  body:
    model: morison
    preset: P12               # Table 3.3: d_e 1.6 mm, C_b,d 2.0, C_b,a 2.5
  buoyancy: {}                # displaced volume: pi/4 d_e^2 l_b
  added_mass: strong
corrections: P13              # Table 3.4: alpha_v 1.3, alpha_a 0.63, pitch limit 0.55 rad with
                              # k_c 10 uN*m/rad and c_c 0.01 uN*m*s/rad, k_leg 1 N/m
kinematics:
  flap:
    type: sinusoid
    amplitude: 0.3 rad
    frequency: 13 Hz
    bias: 0 rad
    drift_rate: -1.0 rad/s
    drift_end: 0.1 s
time:
  end: 2.5 s
  integrator: rk4
