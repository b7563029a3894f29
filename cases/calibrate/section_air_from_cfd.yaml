# The wing tier's QS coefficients fitted to the project's own CFD: the passively pitching air
# section of cases/fsi/passive_section_air.yaml (issue 12, item 7; Sec. 2.3.3-2.3.4 calibrated
# P1-P5 the same way against STAR-CCM+). Starts from P4, the MAV I wing's set, and fits the
# force-coefficient law, the rotational terms and the added mass to the section's lift, drag and
# hinge moment over its averaging window (the second cycle). CD0 is held: the QS normal force
# depends on CL1 and CD0 only through 2 CL1 + CD0 (docs/theory/calibration.md).
#   flapsim fsi cases/fsi/passive_section_air.yaml --out runs/passive_section_air
#   flapsim calibrate cases/calibrate/section_air_from_cfd.yaml runs/passive_section_air
#   flapsim plot runs/section_air_from_cfd        # data, start and fitted QS per channel
name: section_air_from_cfd
kind: calibration
start: {preset: P4}
fit: [CL1, CL2, CD_max, C_rot, C_rd, C_add]
output: {preset: P4-section-cfd}
