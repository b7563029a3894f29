# The MAV I wing pitching passively in air, driven by the CFD moment about its hinge: Eq. (2.7)
# with the fluid's moment from the flow solver in place of the QS loads (the weakly coupled FSI
# of Fig. 2.3 a, Sec. 2.3.4). The wing (planform, inertia, hinge k_h = 1.5 uN*m/rad and the flap
# phi = 60 deg sin(2 pi 100 Hz t)) is cases/wing/mav1_passive_p4.yaml, whose QS set P4 is
# evaluated along the CFD run's own motion beside the CFD loads. The dissertation's CFD of this
# wing gives 63.5 mg mean lift over periods 3-10 (QS 64.1 mg); one cycle from rest, as shipped,
# is the start-up transient (one cycle: about 28 min on one core here; the first two cycles give
# 60.2 and 67.9 mg against QS 68.2 and 75.5 mg along the same motion, docs/theory/fsi.md). It starts at
# the stroke reversal t = T/4 (phi_dot = 0): from t = 0 the wing would start impulsively at full
# stroke speed, and the pressure impulses of those first steps, extrapolated by the staggered
# scheme, made the hinge moment alternate in sign at 10x its QS value (docs/theory/fsi.md).
#   flapsim fsi cases/fsi/mav1_wing_passive_3d.yaml --out runs/mav1_wing_passive_3d
#   flapsim plot runs/mav1_wing_passive_3d
name: mav1_wing_passive_3d
kind: fsi
wing:
  case: ../wing/mav1_passive_p4.yaml
  root: [0 mm, 0 mm, 0 mm]    # the wing block's rotation point (the generator's origin)
  stroke_axis: [1, 0, 0]      # the flap rotates about the vertical x0
  hinge_axis: [0, 1, 0]       # the span: the pitch axis
flow: {case: mav1_wing_3d_flow.yaml, block: wing, patches: [wall]}
coupling: {scheme: staggered}  # air: the wing's inertia exceeds the fluid's added inertia (Sec. 2.3.6)
time: {start: 2.5 ms, cycles: 1, steps_per_cycle: 200}   # T/4: the first stroke reversal
averaging: {skip_cycles: 0}
output: {every: 20}
