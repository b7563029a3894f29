# Two executables (cli_app.hpp): `flapsim` with the dynamics tiers, and `flapsim-cfd` with the
# CFD tier as well, which `flapsim` executes for mesh, cfd, fsi and calibrate. The shared part is
# compiled once.
add_library(flapsim_cli_common OBJECT cli_app.cpp cli_common.cpp cmd_wing.cpp cmd_mav.cpp
  cmd_sweep.cpp cmd_plot.cpp cmd_optimize.cpp)
target_compile_definitions(flapsim_cli_common PRIVATE FLAPSIM_PYTHON="${FLAPSIM_PYTHON}"
  FLAPSIM_PLOT_SCRIPT="${FLAPSIM_PLOT_SCRIPT}")
target_link_libraries(flapsim_cli_common PUBLIC flapsim CLI11::CLI11 spdlog::spdlog
  PRIVATE flapsim_warnings)

add_executable(flapsim_cli main.cpp)
set_target_properties(flapsim_cli PROPERTIES OUTPUT_NAME flapsim
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(flapsim_cli PRIVATE flapsim_cli_common flapsim_warnings)

add_executable(flapsim_cfd_cli main_cfd.cpp cfd_tier_commands.cpp cmd_mesh.cpp cmd_cfd.cpp
  cmd_fsi.cpp cmd_calibrate.cpp)
set_target_properties(flapsim_cfd_cli PROPERTIES OUTPUT_NAME flapsim-cfd
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(flapsim_cfd_cli PRIVATE flapsim_cli_common flapsim_cfd flapsim_fsi
  flapsim_calibrate flapsim_warnings)
# `flapsim` is useless for the CFD tier without flapsim-cfd beside it: building one builds both.
add_dependencies(flapsim_cli flapsim_cfd_cli)
