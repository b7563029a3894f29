# 3D overset assembly of a thin rectangular plate wing (Fig. 4.16, "3-D wing plate"; the wing of
# Fig. 4.21 b): a tetrahedral body-fitted block made by gmsh around a 1 x 0.04 x 2 m plate,
# pitching 20 deg at 0.5 Hz about its span axis inside a hexahedral background. Coarse enough to
# run in seconds on a laptop; refine wall_size / far_size and the background cells for real work.
#   flapsim mesh assemble cases/cfd/overset_plate_wing.yaml --out runs/plate
name: overset_plate_wing
kind: overset
time: {start: 0 s, end: 1 s, step: 0.25 s}
blocks:
  background:
    generate: {type: box, lo: [-4 m, -3 m, -4 m], hi: [4 m, 3 m, 4 m], cells: [48, 36, 48]}
  wing:
    generate:
      type: plate-wing
      chord: 1 m
      span: 2 m
      thickness: 0.04 m
      box_lo: [-1.5 m, -1 m, -1.75 m]
      box_hi: [1.5 m, 1 m, 1.75 m]
      wall_size: 0.1 m
      far_size: 0.2 m
    parent: background
    transition_width: 0.2 m
    motion:
      rotation:
        angle: {amplitude: 20 deg, frequency: 0.5 Hz}
        axis: [0, 0, 1]
