# MAV I open loop with the time-averaged model (dissertation Sec. 3.4.2, Eq. 3.41, Fig. 3.3c):
# the 6-DOF body of the massless-wing model under QS loads averaged over each flapping period,
# with an inner loop that integrates the wing pitch on the frozen body. The dissertation gives no
# results for it here (they are in its Ref. [66]); its stated purpose is to test whether the
# small-wing-inertia assumption holds. Compare with the full model and the instantaneous
# massless-wing models on the same flight:
#   flapsim mav cases/mav/mav1_time_averaged.yaml --set dynamics.model=full
#   flapsim mav cases/mav/mav1_time_averaged.yaml --set dynamics.model=massless-wing \
#       --set dynamics.wing_update=2          # Models 1, 2, 3 of Eqs. 3.27, 3.39, 3.40
# (docs/theory/mav.md lists what these comparisons show for MAV I).
# Vehicle, wing and body QS data as in mav1_open_loop.yaml.
name: mav1-time-averaged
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
    amplitude: 60 deg
    frequency: 100 Hz
dynamics:
  model: time-averaged
  wing_update: 2              # inner loop: the wing row (3.39) on the frozen body
  outer_periods: 1            # outer step: one flapping period
  inner_steps: 100            # inner steps per outer step
  inner_integrator: rk4
time:
  end: 0.2 s
  dt: 10 us                   # used when dynamics.model is switched to full or massless-wing
