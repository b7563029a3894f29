# Self-check of the calibration: the QS loads of a P4 run of the MAV I wing (cases/wing/
# mav1_passive_p4.yaml, Sec. 2.3.4) fitted from P1's values give P4 back (to round-off; the test
# suite asserts 1e-6). CD0 starts at P4's 0.40 and is held, since only 2 CL1 + CD0 is observable.
#   flapsim wing cases/wing/mav1_passive_p4.yaml --out runs/mav1-passive-p4
#   flapsim calibrate cases/calibrate/mav1_p4_from_qs.yaml runs/mav1-passive-p4
name: mav1_p4_from_qs
kind: calibration
start:
  preset: P1
  CD0: 0.40
fit: [CL1, CL2, CD_max, C_rot, C_rd, C_add, x_rot, cop_offset, cop_slope]
output: {preset: P4-recovered}
