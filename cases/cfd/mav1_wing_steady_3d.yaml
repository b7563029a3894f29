# The MAV I wing (cases/wing/mav1_passive_p4.yaml: bio planform, 15.3 mm span, 4 mm chord) as a
# body-fitted 3D block in a Cartesian background, at 10 deg incidence in a steady 0.5 m/s air
# stream (Re = 98 on the mean chord 2.93 mm). A feature and robustness case, not a reproduction:
# the wing block is generated from the wing tier's own planform (`generate: {type: wing}`):
# 0.1 mm thick with rounded edges, prism layers on the faces, hexahedra on the rounded edge,
# pyramids where gmsh's tetrahedra begin (docs/theory/fvm.md, "Wing blocks"). The flow comes from
# +x (the leading edge's side in wing axes: x toward the LE, y along the span, z normal).
#   flapsim cfd cases/cfd/mav1_wing_steady_3d.yaml --out runs/mav1_wing_steady
name: mav1_wing_steady_3d
kind: flow
fluid: {density: 1.2 kg/m^3, kinematic_viscosity: 1.5e-5 m^2/s}
time: {scheme: steady}
solver:
  outer_iterations: 600
  tolerance: 1e-6
assembly: {method: search, interpolation: linear}
blocks:
  background:
    generate: {type: box, lo: [-16 mm, -10 mm, -10 mm], hi: [12 mm, 26 mm, 10 mm], cells: [28, 36, 20]}
    boundaries:
      xmax: {type: velocity-inlet, velocity: [-0.4924 m/s, 0, -0.0868 m/s]}  # 0.5 m/s at 10 deg
      zmin: {type: velocity-inlet, velocity: [-0.4924 m/s, 0, -0.0868 m/s]}
      zmax: {type: velocity-inlet, velocity: [-0.4924 m/s, 0, -0.0868 m/s]}
      xmin: {type: pressure-outlet}
      ymin: {type: slip}
      ymax: {type: slip}
  wing:
    generate:
      type: wing
      wing_case: ../wing/mav1_passive_p4.yaml   # the planform of the wing tier (one definition)
      thickness: 0.1 mm
      cells_per_chord: 6        # surface edge length: mean chord / 6
      margin: 4 mm              # the block's box beyond the wing
      far_size: 1 mm            # tetrahedra at the box: the background's cells
    transition_width: 2.5 mm    # two and a half background cells: no fringe cell takes a fringe donor
    boundaries:
      wall: {type: wall}
forces:
  patches: [wall]
  reference:
    velocity: 0.5 m/s
    area: 44.8 mm^2                      # the planform area
    drag_direction: [-0.9848, 0, -0.1736]  # along the stream
    lift_direction: [0.1736, 0, -0.9848]   # normal to it, away from the windward (+z) face
output: {every: 0}
