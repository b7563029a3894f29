# A made-up vehicle with nothing symmetric, for checking that any definition reaches the
# equations of motion (MujocoReference.* builds the same vehicle in MuJoCo): products of inertia
# on the body, two different wings (one given about its CoM with all products, one a thin plate
# of another planform), roots off the x_b-y_b plane, different hinge stiffnesses, and root frames
# tilted differently on each side (stroke plane inclined toward the head on the left, hinge
# raised out of the x_b-y_b plane on the right).
kind: vehicle
name: asymmetric
body:
  mass: 55 mg
  inertia: {Jx: 300 mg*mm^2, Jy: 4000 mg*mm^2, Jz: 4200 mg*mm^2, Jxy: 50 mg*mm^2,
            Jxz: -80 mg*mm^2, Jyz: 30 mg*mm^2}
  length: 24 mm
  head_to_com: 13 mm
  diameter: 3 mm
wings:
  left:
    planform: {shape: rectangle, span: 12 mm, max_chord: 3.5 mm, le_offset: 1 mm}
    mass: 1.0 mg
    com: [-0.5 mm, 6 mm, 0.05 mm]
    inertia: {about: com, Jx: 12 mg*mm^2, Jy: 1.0 mg*mm^2, Jz: 12.9 mg*mm^2, Jxy: 0.3 mg*mm^2,
              Jxz: 0.02 mg*mm^2, Jyz: -0.01 mg*mm^2}
    root: [6 mm, -2.2 mm, 0.3 mm]
    root_axes: {stroke: [0.94, 0, 0.342], hinge: [0, -1, 0]}   # stroke axis 20 deg from x_b
    hinge_stiffness: 1.2 uN*m/rad
  right:
    planform: {shape: bio, span: 15 mm, max_chord: 4 mm, exponent: 0.8, le_offset: 0.9 mm}
    mass: 1.4 mg
    inertia: {thin_plate: true}
    root: [5.5 mm, 2.6 mm, -0.2 mm]
    root_axes: {stroke: [1, 0, 0], hinge: [0, 0.966, -0.259]}   # hinge 15 deg out of x_b-y_b
    hinge_stiffness: 2.0 uN*m/rad
