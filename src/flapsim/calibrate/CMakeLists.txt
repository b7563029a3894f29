# QS calibration (issue 12, item 7): the QS coefficient set fitted to force histories of wing
# runs, coupled CFD sections or measurements. Depends on the wing tier and the coupling (for the
# sections' motion); nothing depends on it but the CLI.
add_library(flapsim_calibrate
  qs_history.cpp
  qs_fit.cpp
  calibration_case.cpp
  io/calibrate_run.cpp
)
target_link_libraries(flapsim_calibrate PUBLIC flapsim flapsim_fsi PRIVATE flapsim_warnings)
