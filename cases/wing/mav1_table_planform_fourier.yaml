# Feature example: a tabulated planform and a Fourier-series flapping profile.
# The MAV I wing of mav1_passive_p4.yaml with its planform given as a table (data/mav1_planform.csv:
# the same chord law sampled at 61 stations, so the lift of a sinusoidal stroke matches that case
# to a fraction of a percent) and a near-triangular stroke: the first three odd harmonics of a
# 60-degree triangle wave (b_k = 8 A / (k pi)^2 with alternating signs), which keeps the flapping
# speed nearly constant over each half-stroke, as many insect and RoboBee strokes do.
name: mav1-table-planform-fourier
wing:
  planform:
    shape: table
    file: data/mav1_planform.csv  # r, chord, LE offset from the pitch axis (relative to this file)
  inertia:
    Jx: 73.77 mg*mm^2
    Jy: 1.365 mg*mm^2
    Jz: 75.135 mg*mm^2
    Jxy: 2.599 mg*mm^2
    mass: 1.192 mg
    com: [-0.2841 mm, 6.902 mm]
hinge:
  stiffness: 1.5 uN*m/rad
aero:
  preset: P4
kinematics:
  flap:
    type: fourier
    frequency: 100 Hz
    sin: [48.634 deg, 0 deg, -5.4038 deg, 0 deg, 1.9454 deg]
time:
  cycles: 10
