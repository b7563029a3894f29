# Hinge-stiffness study of Sec. 2.3.2 (Table 2.2; spec/cases.md R2): the benchmark wing of
# Table 2.1 at k_h = 1-4 uN*m/rad and 100 / 120 Hz. Reported (CFD-integrated): lowering k_h raises
# the pitch amplitude, delays the pitch and lowers the lift; best k_h = 4 uN*m/rad at both
# frequencies; 120 Hz is more sensitive. Table 2.2 is stored in tests/data/chang2019_table2_2.csv.
# Run the whole table with
#   flapsim sweep cases/wing/hinge_stiffness_study.yaml \
#     --vary hinge.stiffness="1 uN*m/rad,2 uN*m/rad,3 uN*m/rad,4 uN*m/rad" \
#     --vary kinematics.flap.frequency="100 Hz,120 Hz"
# Approximations as in whitney_wood_benchmark.yaml (sinusoidal flap, bio planform, P4), with
# RK4 and 1000 steps per cycle.
name: hinge-stiffness-study
wing:
  planform:
    shape: bio
    span: 15 mm
    max_chord: 4.0 mm
    le_offset: 0.8 mm
  inertia:
    Jx: 41.3 mg*mm^2
    Jy: 1.7 mg*mm^2
    Jz: 43.0 mg*mm^2
    Jxy: 3.5 mg*mm^2
hinge:
  stiffness: 3 uN*m/rad
aero:
  preset: P4
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
time:
  cycles: 10
