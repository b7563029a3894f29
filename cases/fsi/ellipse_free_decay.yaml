# Free decay of a spring-hinged elliptic section in water at rest (issue 12's check of the
# coupled pitch against analysis). Hinge at the centre of an ellipse with semi-axes a = 10 mm and
# b = 5 mm; the potential-flow added inertia about the centre is pi rho (a^2 - b^2)^2 / 8 =
# 2.209e-6 kg*m per metre of span (Lamb 1932, §72), equal to the section's own inertia here, so
# the frequency sqrt(k / (I + I_add)) / 2 pi = 20.0 Hz is the in-vacuo 28.3 Hz divided by sqrt 2.
# Stokes' parameter beta = c^2 f / nu = 8000 and a 3 deg amplitude (KC = 0.16): viscosity adds
# about 1 % to the inertia (at 2 Hz, beta = 800, the frequency is 6 % lower: docs/theory/fsi.md).
# The added inertia equals the section's: the staggered scheme is at its stability limit, so the
# case couples strongly.
#   flapsim fsi cases/fsi/ellipse_free_decay.yaml --out runs/ellipse_free_decay
name: ellipse_free_decay
kind: fsi
flow: {case: ellipse_section_flow.yaml, block: wing, patches: [wall]}
section:
  inertia: 2.209e-6 kg*m      # about the hinge, per metre of span
  stiffness: 6.976e-2 N/rad   # per metre of span: 20.0 Hz with the added inertia
  hinge: [0 m, 0 m]
kinematics:
  initial: {theta: 3 deg}
coupling: {scheme: strong, tolerance: 1e-7}
time: {step: 1.25 ms, end: 75 ms}   # 40 steps a period, 1.5 periods
output: {every: 10}
