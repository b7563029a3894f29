# Overset assembly of the moving rigid cylinder of Fig. 4.20 (a, b) (dissertation Sec. 4.4.4,
# spec/cfd.md §8 case 5): a cylinder of d = 0.1 m moving with u = 0.0025 cos(0.0126 t) m/s, i.e.
# x = (0.0025 / 0.0126) sin(0.0126 t) = 0.198 sin(2 pi 0.002005 t) m, in a fixed background;
# frames at 0, 50, 100 and 150 s as in the figure. The domain is not reported: a 1.6 m x 0.8 m
# box is chosen. The body-fitted block is an O-grid to 0.25 m radius (the Ch. 2 overlap style).
#   flapsim mesh assemble cases/cfd/overset_moving_cylinder.yaml --out runs/cylinder
# then open runs/cylinder/background.pvd and cylinder.pvd in ParaView, colour by "status"
# (0 hidden, 1 active, 2 fringe).
name: overset_moving_cylinder
kind: overset
assembly:
  method: search            # search (Table 4.2) | box-pruned | distance
  interpolation: linear     # linear | inverse-distance
time: {start: 0 s, end: 150 s, step: 50 s}
blocks:
  background:
    generate: {type: box, lo: [-0.8 m, -0.4 m], hi: [0.8 m, 0.4 m], cells: [320, 160]}
  cylinder:
    generate:
      type: o-grid
      radius: 0.05 m
      outer_radius: 0.25 m
      n_around: 128
      n_radial: 40
      growth: 1.04
    parent: background
    transition_width: 0.03 m
    motion:
      translation:
        x: {amplitude: 0.198 m, frequency: 0.002005 Hz}
