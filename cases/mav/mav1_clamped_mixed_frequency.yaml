# MAV I held on a load balance (clamped), the left wing flapping at 100 Hz and the right at 50 Hz:
# the mixed-frequency body-fixed study of Sec. 3.8.2 (spec/cases.md R8 b; Fig. 3.11 c), which
# measured the body force from the wing-induced flow. Body QS set P9 (Table 3.1, 100 Hz with
# pitch amplitude pi: the set the dissertation pairs with P8 for this case).
# Differs from the dissertation: there the wings' pitch was prescribed (theta_0 = 0.995); here it
# is passive on the 1.5 uN*m/rad hinge, as in every vehicle-tier case. Reported there: body-force
# histories of about +-0.05-0.5 mN. The clamp columns of timeseries.csv are the balance reading
# (the force and moment the mount applies on the body), summary.json has their means.
name: mav1-clamped-mixed-frequency
vehicle:
  preset: MAV_I               # cases/vehicles/mav1.yaml
clamped: true
fluid:
  medium: air
aero:
  model: qs
  wing:
    preset: P5
    elements: 20
  body:
    model: morison
    preset: P9
kinematics:
  left:
    flap: {type: sinusoid, amplitude: 60 deg, frequency: 100 Hz}
  right:
    flap: {type: sinusoid, amplitude: 60 deg, frequency: 50 Hz}
time:
  cycles: 4                   # of the common 50 Hz period: 80 ms
  dt: 10 us
  integrator: rk4
