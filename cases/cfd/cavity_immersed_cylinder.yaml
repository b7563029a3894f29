# Lid-driven cavity with a fixed circular wall as an immersed boundary, Fig. 4.19 (d)
# (dissertation Sec. 4.4.3, spec/cfd.md "unified framework" (c)): the cavity of Fig. 4.19 (c)
# (1 m, lid 0.001 m/s, Fluent's default air, Re = 68.5, cylinder of diameter 0.2 m at the
# centre), but the cylinder is a meshed solid disc that only cuts a hole in the Cartesian
# background. The faces of the hole are no-slip walls (a staircase, non-conformal boundary);
# no body-fitted mesh is needed. Compare with cavity_overset_cylinder.yaml (Fig. 4.19 c).
#   flapsim cfd cases/cfd/cavity_immersed_cylinder.yaml --out runs/cavity_immersed
# then open runs/cavity_immersed/background.pvd in ParaView and hide status 0 (the solid).
name: cavity_immersed_cylinder
kind: flow
time: {scheme: steady}
solver:
  outer_iterations: 4000
  tolerance: 1e-6
blocks:
  background:
    generate: {type: box, lo: [0 m, 0 m], hi: [1 m, 1 m], cells: [100, 100]}
    boundaries:
      top: {type: wall, velocity: [0.001 m/s, 0 m/s]}
      bottom: {type: wall}
      left: {type: wall}
      right: {type: wall}
  cylinder:
    generate: {type: disc, centre: [0.5 m, 0.5 m], radius: 0.1 m, n_around: 96}
    immersed: true
forces:
  patches: [cylinder/outer]
  moment_point: [0.5 m, 0.5 m]
