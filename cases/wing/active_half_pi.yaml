# Active (prescribed) pitching of the MAV I wing, QS vs CFD study of Sec. 2.3.3 (Table 2.3;
# spec/cases.md R3): f = 100 Hz, phi = (pi/3) sin(2 pi f t), theta = theta0 sin(2 pi f t + dtheta)
# with theta0 = 0.995 rad and dtheta = 0.5 pi. Reported: P1 and P2 agree; P3 (classic CoP) under-predicts the pitching moment.
# Compare the QS sets with --set aero.preset=P1|P2|P3.
# Sign: in the spec's convention the LE-leading pitch needs theta = -theta0 sin(...) (spec/cases.md
# §0), hence the negative amplitude. Planform and inertia as in mav1_passive_p4.yaml.
name: active-half-pi-p2
wing:
  planform:
    shape: bio
    span: 15.3 mm
    max_chord: 4.0 mm
    le_offset: 0.8 mm
  inertia:
    Jx: 73.77 mg*mm^2
    Jy: 1.365 mg*mm^2
    Jz: 75.135 mg*mm^2
    Jxy: 2.599 mg*mm^2
    mass: 1.192 mg
    com: [-0.2841 mm, 6.902 mm]
aero:
  preset: P2
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
  pitch:
    type: sinusoid
    amplitude: -0.995 rad
    frequency: 100 Hz
    phase: 90 deg
time:
  cycles: 4
averaging:
  skip_cycles: 0              # prescribed motion: periodic from the start
