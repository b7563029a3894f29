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
# Hidden visibility, so that the executable does not export this library's Eigen instantiations
# (ColPivHouseholderQR<MatrixXd>, PlainObjectBase<MatrixXd>::resize, ... of the Levenberg-Marquardt
# solver). libgmsh.so instantiates the same templates; exported, ours interpose gmsh's at run time,
# and where the two allocate differently (Eigen does under AddressSanitizer) gmsh frees memory our
# copy allocated (seen: a bad-free in GFace::computeMeanPlane through JacobiSVD<MatrixXd>).
set_target_properties(flapsim_calibrate PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
