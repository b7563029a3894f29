# A passively pitching 2D wing section of the MAV I scale in hover, its pitch driven by the flow's
# hinge moment (issue 12; the section-level counterpart of cases/wing/mav1_passive_p4.yaml).
# The section stands for the span station r = 10 mm: its hinge translates along x by r phi(t)
# with the wing tier's flapping profile (60 deg, 100 Hz: 10.5 mm, 3.5 chords each way). Chord
# 3 mm, hinge at the leading end, a uniform plate's mass properties (mass per span 3.3e-5 kg/m:
# 0.5 mg over 15 mm; I = m c^2 / 3 about the hinge), hinge stiffness per span 3e-4 N/rad.
#   flapsim fsi cases/fsi/passive_section_air.yaml --out runs/passive_section_air
#   flapsim plot runs/passive_section_air     # section.png: CFD and QS along the same motion
name: passive_section_air
kind: fsi
flow: {case: section_air_flow.yaml, block: wing, patches: [wall]}
section:
  mass: 3.3e-5 kg/m
  inertia: 9.9e-11 kg*m       # m c^2 / 3 about the hinge
  com: [0 m, -1.5 mm]         # the chord's centre, below the hinge
  hinge: [0 m, 1.5 mm]        # the top of the chord
  stiffness: 3e-4 N/rad
kinematics:
  stroke: {radius: 10 mm, direction: [1, 0]}
  flap: {type: sinusoid, amplitude: 60 deg, frequency: 100 Hz, phase: 90 deg}   # starts at the reversal
coupling: {scheme: staggered}
qs:                           # the wing tier's QS loads along this run's motion, side by side
  preset: P4                  # the MAV I wing's set (Sec. 2.3.4)
  chord: 3 mm
  hinge_from_le: 0 mm         # the hinge is the leading end
  leading_edge: [0, 1]        # hinge -> leading edge, as meshed
time: {cycles: 2, steps_per_cycle: 400}
averaging: {skip_cycles: 1}
output: {every: 20}
