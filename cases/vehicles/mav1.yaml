# MAV I, the 62-mg vehicle of the dissertation's Chapter 3 (Harvard RoboBee class).
# Body and wing geometry and inertia: Appendix B (Tables A.1-A.4, as read in spec/cases.md §3).
# Hinge stiffness: Table 2.4 (the P4/P5 calibration of Sec. 2.3.4).
# Not tabulated, chosen here: the planform (only drawn, Fig. A.1) is the insect-like chord law
# c(r) = c_max sin^0.6(pi r / R) with the tabulated span and maximum chord (mean chord 2.93 mm
# against the tabulated 2.9 mm), and LE-to-hinge distance d_h = 0.8 mm of Table 2.4 (Table A.1's
# l_h = 1.3 mm is a drawing dimension); the body cylinder's diameter is the Morison model's
# d_e = 3 mm of Table 3.1 (Appendix B gives no body diameter).
kind: vehicle
name: MAV_I
source: "Chang 2019, Appendix B Tables A.1-A.4; k_h Table 2.4; d_e Table 3.1"
body:
  mass: 60.0 mg                 # Table A.4
  inertia:                      # about the CoM, F_b (Table A.4)
    Jx: 215.553 mg*mm^2
    Jy: 4443.85 mg*mm^2
    Jz: 4443.85 mg*mm^2
  length: 27.3 mm               # l_b, Table A.3
  head_to_com: 14.5 mm          # l_c, Table A.3
  diameter: 3 mm                # d_e, Table 3.1
wing:                           # the right wing (wing 2); the left one is its mirror image
  planform:
    shape: bio
    span: 15.3 mm               # Table A.1
    max_chord: 4.0 mm           # Table A.1
    exponent: 0.6
    le_offset: 0.8 mm           # d_h, Table 2.4
  mass: 1.192 mg                # Table A.2
  com: [-0.2841 mm, 6.902 mm]   # Table A.1: 0.2841 mm behind the hinge, 6.902 mm outboard
  inertia:                      # Table A.2, about the wing CoM (right wing: J(1,2) = +0.261)
    about: com
    Jx: 16.989 mg*mm^2
    Jy: 1.268 mg*mm^2
    Jz: 18.254 mg*mm^2
    Jxy: 0.261 mg*mm^2
  root: [6.554 mm, 2.5 mm, 0 mm]  # Table A.3, from the body CoM
  hinge_stiffness: 1.5 uN*m/rad   # Table 2.4
