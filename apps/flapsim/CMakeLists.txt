add_executable(flapsim_cli main.cpp cli_common.cpp cmd_wing.cpp cmd_mav.cpp cmd_sweep.cpp cmd_plot.cpp cmd_mesh.cpp cmd_cfd.cpp cmd_fsi.cpp cmd_calibrate.cpp cmd_optimize.cpp)
set_target_properties(flapsim_cli PROPERTIES OUTPUT_NAME flapsim
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(flapsim_cli PRIVATE FLAPSIM_PYTHON="${FLAPSIM_PYTHON}"
  FLAPSIM_PLOT_SCRIPT="${FLAPSIM_PLOT_SCRIPT}")
target_link_libraries(flapsim_cli PRIVATE flapsim flapsim_cfd flapsim_fsi flapsim_calibrate flapsim_warnings CLI11::CLI11 spdlog::spdlog)
