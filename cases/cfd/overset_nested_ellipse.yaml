# Two nested overset layers (Fig. 4.7b, the full-vehicle topology of Sec. 3.5): a 2D elliptic
# wing section (chord 0.1 m, thickness 0.02 m) in its body-fitted O-grid, inside a transition
# block, inside the background. The wing translates and pitches as in Fig. 4.21 (a) (prescribed
# horizontal velocity and pitch rate; the dissertation reports no values: 0.02 m/s and a
# 30 deg, 1 Hz pitch are chosen), assembled every 0.1 s for 1 s.
#   flapsim mesh assemble cases/cfd/overset_nested_ellipse.yaml --out runs/nested
name: overset_nested_ellipse
kind: overset
time: {start: 0 s, end: 1 s, step: 0.1 s}
blocks:
  background:
    generate: {type: box, lo: [-0.6 m, -0.4 m], hi: [0.6 m, 0.4 m], cells: [120, 80]}
  transition:
    generate: {type: box, lo: [-0.2 m, -0.15 m], hi: [0.2 m, 0.15 m], cells: [120, 90],
               boundary_patch: outer}
    outer_patch: outer
    parent: background
    transition_width: 0.02 m
  wing:
    generate:
      type: ellipse-o-grid
      semi_axes: [0.05 m, 0.01 m]
      outer_radius: 0.09 m
      n_around: 160
      n_radial: 32
      growth: 1.06
    parent: transition
    transition_width: 0.008 m
    motion:
      translation:
        x: {rate: 0.02 m/s}
      rotation:
        angle: {amplitude: 30 deg, frequency: 1 Hz}
