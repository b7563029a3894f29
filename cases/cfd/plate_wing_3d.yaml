# A rigid rectangular plate wing pitching in 3D on overset grids, Fig. 4.21 (b) (dissertation
# Sec. 4.4.5, spec/cfd.md §8 case 7): chord 1 m, span 2 m, thickness 0.1 m, carved out of a
# hexahedral block (generator `carved-box`, two cells across the plate) inside a Cartesian
# background, pitching 20 deg at 0.5 Hz about the z axis. (The gmsh `plate-wing` tetrahedra with
# a 0.04 m plate made SIMPLE diverge before the skewness limit and the non-orthogonal correctors
# of docs/theory/fvm.md, "Wing blocks and tetrahedra"; the case keeps its hexahedra.) The dissertation reports no flow values: a viscous fluid (rho = 1 kg/m^3, nu = 0.01 m^2/s,
# Re = 50 at the trailing edge) and a grid coarse enough for a 2-core machine are chosen.
#   flapsim cfd cases/cfd/plate_wing_3d.yaml --out runs/plate3d
name: plate_wing_3d
kind: flow
fluid: {density: 1 kg/m^3, kinematic_viscosity: 0.01 m^2/s}
time: {scheme: bdf2, step: 0.02 s, end: 1 s}
solver:
  outer_iterations: 8
  first_step_outer_iterations: 50
  tolerance: 1e-5
assembly: {method: search, interpolation: linear}
blocks:
  background:
    generate: {type: box, lo: [-3 m, -2 m, -3 m], hi: [3 m, 2 m, 3 m], cells: [30, 20, 30]}
    boundaries:
      xmin: {type: pressure-outlet}
      xmax: {type: pressure-outlet}
      ymin: {type: pressure-outlet}
      ymax: {type: pressure-outlet}
      zmin: {type: pressure-outlet}
      zmax: {type: pressure-outlet}
  wing:
    generate:
      type: carved-box
      lo: [-0.8 m, -0.4 m, -1.2 m]
      hi: [0.8 m, 0.4 m, 1.2 m]
      cells: [32, 16, 48]
      body_lo: [-0.5 m, -0.05 m, -1 m]
      body_hi: [0.5 m, 0.05 m, 1 m]
    transition_width: 0.1 m
    motion:
      rotation:
        angle: {amplitude: 20 deg, frequency: 0.5 Hz}
        axis: [0, 0, 1]
    boundaries:
      wall: {type: wall}
forces:
  patches: [wall]
  reference: {velocity: 0.55 m/s, area: 2 m^2}  # trailing-edge peak speed
output: {every: 10}
