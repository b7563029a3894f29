# MAV II, the 71-mg vehicle of the dissertation's underwater tests and jumps (Sec. 3.8.4-3.8.6).
# Body and wing geometry and inertia: Appendix B (Tables A.1-A.4, as read in spec/cases.md §3).
# Hinge stiffness and d_h: Table 3.2 (the P11 calibration).
# Not tabulated, chosen here: the planform (only drawn) is c(r) = c_max sin^1.23(pi r / R) with
# the tabulated span and maximum chord (mean chord 3.40 mm as tabulated); the body cylinder's
# diameter is the Morison model's d_e = 1.6 mm of Table 3.3 (P12; Appendix B gives none).
kind: vehicle
name: MAV_II
source: "Chang 2019, Appendix B Tables A.1-A.4; k_h and d_h Table 3.2; d_e Table 3.3"
body:
  mass: 69.0 mg                 # Table A.4
  inertia:                      # about the CoM, F_b (Table A.4)
    Jx: 67.0 mg*mm^2
    Jy: 1272.3 mg*mm^2
    Jz: 1286.3 mg*mm^2
    Jxz: 21.3 mg*mm^2
  length: 14.0 mm               # l_b, Table A.3
  head_to_com: 9 mm             # l_c, Table A.3
  diameter: 1.6 mm              # d_e, Table 3.3
wing:                           # the right wing (wing 2); the left one is its mirror image
  planform:
    shape: bio
    span: 15.4 mm               # Table A.1
    max_chord: 5.7 mm           # Table A.1
    exponent: 1.23
    le_offset: 0.64 mm          # d_h, Table 3.2
  mass: 1.09 mg                 # Table A.2
  com: [-0.837 mm, 6.041 mm]    # Table A.1
  inertia:                      # Table A.2, about the wing CoM (right wing: J(1,2) = +0.31)
    about: com
    Jx: 17.02 mg*mm^2
    Jy: 2.16 mg*mm^2
    Jz: 19.13 mg*mm^2
    Jxy: 0.31 mg*mm^2
  root: [8.15 mm, 1.235 mm, -0.1 mm]  # Table A.3, from the body CoM
  hinge_stiffness: 2.44 uN*m/rad      # Table 3.2
