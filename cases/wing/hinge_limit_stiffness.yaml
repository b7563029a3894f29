# Pitch-angle limit by the enlarged stiffness-damping of Sec. 2.3.5 (Eq. 2.23; spec/cases.md R5):
# theta_limit = pi/6 (as for the geometric limiter, R5) with k_c = 10 uN*m/rad and
# c_c = 0.01 uN*m*s/rad (the correction values of Table 3.4; its theta_limit 0.55 rad is for
# MAV II in water). Reported:
# curves similar to the geometric limiter, without its acceleration spikes.
# The dissertation does not restate the wing and flapping of this study; its time axis matches the
# underwater study (Sec. 2.3.6), so this case uses that wing and profile (see underwater_13hz.yaml).
name: hinge-limit-stiffness
fluid:
  medium: water
wing:
  planform:
    shape: bio
    span: 15.4 mm
    max_chord: 5.7 mm
    exponent: 1.23
    le_offset: 0.64 mm
  inertia:
    Jx: 56.80 mg*mm^2
    Jy: 2.882 mg*mm^2
    Jz: 59.68 mg*mm^2
    Jxy: 5.84 mg*mm^2
hinge:
  stiffness: 2.44 uN*m/rad
  limit:
    model: stiffness
    theta_limit: 30 deg
    k_c: 10 uN*m/rad
    c_c: 0.01 uN*m*s/rad
aero:
  preset: P11
kinematics:
  flap:
    type: sinusoid
    amplitude: 0.4436 rad
    frequency: 13 Hz
time:
  end: 0.4 s
  integrator: rk4
