# Single wing under water at 13 Hz with the added-inertia amended model (dissertation Sec. 2.3.6,
# Eq. 2.25; spec/cases.md R6): phi = 0.4436 sin(2 pi 13 t), deionized water.
# Reported: without the amendment no run converges; with it the pitch settles to a periodic
# oscillation within about ±1 rad over 0-0.4 s; J_add ≈ 640 mg*mm^2 in water (≈ 0.8 in air).
# Try `--set aero.added_inertia=lagged` to see the explicit form diverge.
# Wing of Fig. 2.12a (MAV II-like): span 15.4 mm, max chord 5.7 mm, mean chord 3.4 mm (Table A.1);
# drawn only, so approximated by c(r) = c_max sin^1.23(pi r / R), whose mean chord is 3.40 mm.
# Inertia: Table A.2 (MAV II) at the root; QS set P11 (Table 3.2) with its hinge stiffness and d_h.
name: underwater-13hz
fluid:
  medium: water               # 1000 kg/m^3
wing:
  planform:
    shape: bio
    span: 15.4 mm
    max_chord: 5.7 mm
    exponent: 1.23
    le_offset: 0.64 mm        # d_h of Table 3.2
  inertia:
    Jx: 56.80 mg*mm^2         # 17.02 + 1.09 * 6.041^2
    Jy: 2.882 mg*mm^2         # Table A.2, about the root ("≈3" in the text)
    Jz: 59.68 mg*mm^2         # Jx + Jy (thin plate)
    Jxy: 5.84 mg*mm^2         # Table A.2 root value, spec sign
    mass: 1.09 mg
    com: [-0.837 mm, 6.041 mm]
hinge:
  stiffness: 2.44 uN*m/rad    # Table 3.2
aero:
  model: qs
  preset: P11                 # includes the sin(2 alpha)-corrected rotational force
  added_inertia: implicit     # Eq. (2.25)
kinematics:
  flap:
    type: sinusoid
    amplitude: 0.4436 rad
    frequency: 13 Hz
time:
  end: 0.4 s
  integrator: rk4
