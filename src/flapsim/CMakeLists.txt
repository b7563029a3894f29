add_library(flapsim
  aero/analytic.cpp
  aero/blade_elements.cpp
  aero/planform.cpp
  aero/qs_coefficients.cpp
  aero/qs_wing.cpp
  config/mav_case.cpp
  config/sections.cpp
  config/node.cpp
  config/qs_preset_file.cpp
  config/wing_case.cpp
  control/flap_controller.cpp
  control/profile.cpp
  core/units.cpp
  integrate/schemes.cpp
  io/csv_recorder.cpp
  io/csv_table.cpp
  mav/flight_aero.cpp
  mav/flight.cpp
  mav/massless_wing.cpp
  mav/time_averaged.cpp
  mav/mav_model.cpp
  mav/multibody.cpp
  io/mav_run.cpp
  io/run_directory.cpp
  io/wing_run.cpp
  wing/analytic.cpp
  wing/pitch_dynamics.cpp
  wing/simulate.cpp
  io/sweep.cpp
  wing/wing_sample.cpp
)
target_include_directories(flapsim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(flapsim PRIVATE ${UDUNITS2_INCLUDE_DIR})
target_compile_definitions(flapsim PRIVATE FLAPSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(flapsim
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt Boost::headers
  PRIVATE flapsim_warnings GSL::gsl ${UDUNITS2_LIBRARY} Threads::Threads)
# -fno-math-errno: nothing in flapsim reads errno, and without it GCC can neither share sin/cos
# of the same angle between the rotations of a kinematics evaluation nor vectorise sqrt.
target_compile_options(flapsim PRIVATE -fno-math-errno)
# The blade-element loop (aero/qs_wing.cpp) calls glibc's libmvec vector atan2 from an `omp simd`
# loop: -fopenmp-simd honours the pragma only (no OpenMP runtime).
set_source_files_properties(aero/qs_wing.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
target_link_libraries(flapsim PUBLIC mvec)
add_subdirectory(cfd)
add_subdirectory(fsi)
add_subdirectory(calibrate)
