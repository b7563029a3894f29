# MAV I wing, passive pitching with the calibrated QS set P4 (dissertation Sec. 2.3.4, Table 2.4).
# Reproduces R4 of spec/cases.md: phi = (pi/3) sin(2 pi f t) at 100 Hz; reported mean lift over
# periods 3-10: CFD 63.5 mg, QS 64.1 mg.
# Planform: only drawn in the dissertation (Fig. A.1), so approximated by the insect-like chord
# law c(r) = c_max sin^0.6(pi r / R) with the tabulated span 15.3 mm and maximum chord 4.0 mm
# (mean chord 2.93 mm vs the tabulated 2.9 mm, Table A.1).
# Inertia: Table A.2 moved to the wing root with the parallel-axis theorem (spec/cases.md §3);
# J_xy sign in the spec's convention (+ for a right wing, CoM behind the pitch axis).
name: mav1-passive-p4
fluid:
  medium: air                 # 1.2 kg/m^3
wing:
  planform:
    shape: bio
    span: 15.3 mm
    max_chord: 4.0 mm
    exponent: 0.6
    le_offset: 0.8 mm         # d_h of Table 2.4 ("l_h")
  elements: 50
  inertia:
    Jx: 73.77 mg*mm^2         # 16.989 + 1.192 * 6.902^2
    Jy: 1.365 mg*mm^2         # Table A.2, about the root
    Jz: 75.135 mg*mm^2        # Jx + Jy (thin plate; Table A.2 gives 75.14)
    Jxy: 2.599 mg*mm^2        # Table A.2, root value, spec sign
    mass: 1.192 mg
    com: [-0.2841 mm, 6.902 mm]
hinge:
  stiffness: 1.5 uN*m/rad     # Table 2.4
aero:
  model: qs
  preset: P4
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
time:
  cycles: 10
  dt: 0.01 ms
  integrator: rk4
averaging:
  skip_cycles: 2              # periods 3-10, as in Sec. 2.3.4
