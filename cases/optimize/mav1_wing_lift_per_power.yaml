# Design study: the hinge stiffness and stroke amplitude that maximise lift per drive power of the
# MAV I wing at 100 Hz (QS set P4, passive pitch; cases/wing/mav1_passive_p4.yaml), while the wing
# still lifts at least 55 mg (a little under its 63-73 mg at the dissertation's 60 deg, Sec. 2.3.4)
# and pitches less than 80 deg. Not a study of the dissertation: the example of issue 13
# ("hinge stiffness and stroke amplitude that maximise lift per power at 100 Hz").
# Lift per power falls with the stroke amplitude (lift ~ A^2, power ~ A^3 at fixed pitch), so the
# lift constraint is active at the optimum; the stiffness sets the pitch that the amplitude needs.
#   flapsim optimize cases/optimize/mav1_wing_lift_per_power.yaml
name: mav1-wing-lift-per-power
case: ../wing/mav1_passive_p4.yaml
set:                          # the case, shortened: 4 cycles, the last 2 averaged
  time.cycles: 4
  averaging.skip_cycles: 2
variables:
  hinge.stiffness: {min: 0.8 uN*m/rad, max: 4 uN*m/rad, start: 1.5 uN*m/rad}
  kinematics.flap.amplitude: {min: 40 deg, max: 75 deg, start: 60 deg}
objective:
  maximize: mean_lift[N]
  per: mean_power[W]
constraints:
  mean_lift[mg]: {min: 55 mg}
  pitch_amplitude[rad]: {max: 80 deg}
algorithm: cobyla
max_evaluations: 60
