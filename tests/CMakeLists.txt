find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# One executable per module; tests/validation/ checks physics against published data.
function(flapsim_test_module name)
  add_executable(flapsim_${name}_tests ${ARGN})
  target_link_libraries(flapsim_${name}_tests PRIVATE flapsim flapsim_warnings GTest::gtest_main)
  target_compile_definitions(flapsim_${name}_tests PRIVATE
    FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLAPSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(flapsim_${name}_tests TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${name})
endfunction()

flapsim_test_module(core core/test_units.cpp)
flapsim_test_module(config config/test_wing_case.cpp config/test_shipped_cases.cpp
  config/test_vehicle_file.cpp)
flapsim_test_module(control control/test_profile.cpp)
flapsim_test_module(aero aero/test_planform.cpp aero/test_qs_wing.cpp)
flapsim_test_module(integrate integrate/test_convergence.cpp integrate/test_driver.cpp)
flapsim_test_module(wing wing/test_pitch_dynamics.cpp wing/test_sweep.cpp)
flapsim_test_module(io io/test_recorder.cpp io/test_optimize.cpp)
flapsim_test_module(validation validation/test_wing_validation.cpp)

add_subdirectory(cli)

# Whole vehicle: checked against MuJoCo (the independent multibody engine of issue 3).
find_package(mujoco REQUIRED CONFIG)
flapsim_test_module(mav mav/test_multibody.cpp mav/test_flight.cpp mav/test_reduced_models.cpp
  mav/test_vehicle_modes.cpp)
target_link_libraries(flapsim_mav_tests PRIVATE mujoco::mujoco)

# CFD tier (issue 4): meshes and geometry, mesh files and generators, overset assembly.
function(flapsim_cfd_test_module name)
  flapsim_test_module(${name} ${ARGN})
  target_link_libraries(flapsim_${name}_tests PRIVATE flapsim_cfd)
endfunction()
flapsim_cfd_test_module(cfd_mesh cfd/mesh/test_mesh_geometry.cpp cfd/mesh/test_renumbering.cpp
  cfd/mesh/test_motion.cpp cfd/test_block_motion.cpp)
flapsim_cfd_test_module(cfd_io_lib cfd/io/test_gmsh.cpp cfd/io/test_cgns.cpp)
# test_cgns.cpp writes a structured zone through the CGNS library itself.
target_link_libraries(flapsim_cfd_io_lib_tests PRIVATE ${CGNS_LIBRARY})
flapsim_cfd_test_module(cfd_generate cfd/generate/test_generators.cpp
  cfd/generate/test_wing_block.cpp)
flapsim_cfd_test_module(cfd_io_text cfd/io/test_fluent.cpp cfd/io/test_plot3d.cpp
  cfd/io/test_vtk_legacy.cpp cfd/io/test_vtu.cpp cfd/io/test_tecplot.cpp cfd/io/test_flow_checkpoint.cpp)
flapsim_cfd_test_module(cfd_overset cfd/overset/test_donor_search.cpp
  cfd/overset/test_hole_cutting.cpp cfd/overset/test_assembly.cpp)
# CFD tier (issue 5): the incompressible flow solver against exact solutions.
flapsim_cfd_test_module(cfd_fvm cfd/fvm/test_flow_solver.cpp cfd/fvm/test_overset_flow.cpp cfd/fvm/test_immersed_boundary.cpp
  cfd/fvm/test_flow_cases.cpp cfd/fvm/test_flow_simulation.cpp cfd/fvm/test_mesh_robustness.cpp)
# Fluid-structure coupling (issue 12): the pitching section driven by the flow.
flapsim_cfd_test_module(fsi fsi/test_pitching_section.cpp fsi/test_pitching_wing.cpp fsi/test_section_coupling.cpp
                        fsi/test_section_qs.cpp)
target_link_libraries(flapsim_fsi_tests PRIVATE flapsim_fsi)
# The 3D wing driven by the flow: minutes of 3D flow, with the long validation runs.
if(FLAPSIM_BUILD_CFD_VALIDATION)
  add_executable(flapsim_fsi_wing_tests fsi/test_wing_coupling.cpp)
  target_link_libraries(flapsim_fsi_wing_tests PRIVATE flapsim_fsi flapsim_warnings GTest::gtest_main)
  target_compile_definitions(flapsim_fsi_wing_tests PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(flapsim_fsi_wing_tests TEST_PREFIX "fsi_wing." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "cfd_validation;validation" TIMEOUT 900)
endif()
# QS calibration (issue 12): fits that recover known coefficients, refuse what cannot be fitted.
flapsim_cfd_test_module(calibrate calibrate/test_qs_fit.cpp calibrate/test_calibration_case.cpp)
target_link_libraries(flapsim_calibrate_tests PRIVATE flapsim_calibrate)
# Linear solvers (own Krylov + ILU(0)/Jacobi, hypre BoomerAMG) against Eigen's sparse LU.
flapsim_cfd_test_module(cfd_linear cfd/linear/test_linear_solvers.cpp cfd/linear/test_multigrid.cpp)
# Parallel runs (issue 14): partitions on one rank; the halo exchange and the distributed linear
# solvers under mpirun with two ranks (one ctest test: every rank runs every case).
flapsim_cfd_test_module(cfd_parallel cfd/parallel/test_partition.cpp)
add_executable(flapsim_cfd_two_ranks_tests cfd/parallel/test_two_ranks.cpp)
target_link_libraries(flapsim_cfd_two_ranks_tests PRIVATE flapsim flapsim_cfd flapsim_warnings GTest::gtest_main)
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec REQUIRED)
add_test(NAME cfd_parallel.two_ranks
  COMMAND ${MPIEXEC_PROGRAM} --oversubscribe --allow-run-as-root -np 2 $<TARGET_FILE:flapsim_cfd_two_ranks_tests>)
set_tests_properties(cfd_parallel.two_ranks PROPERTIES LABELS cfd_parallel PROCESSORS 2 TIMEOUT 120
  # Sanitizer builds: see tests/lsan.supp (Open MPI's event-loop thread under mpirun).
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0:fast_unwind_on_malloc=0")
# Flow solver against published benchmarks (Ghia et al. 1982, Schaefer & Turek 1996): the long runs.
if(FLAPSIM_BUILD_CFD_VALIDATION)
  add_executable(flapsim_cfd_validation_tests validation/test_flow_validation.cpp)
  target_link_libraries(flapsim_cfd_validation_tests PRIVATE flapsim flapsim_cfd flapsim_warnings GTest::gtest_main)
  target_compile_definitions(flapsim_cfd_validation_tests PRIVATE
    FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLAPSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(flapsim_cfd_validation_tests TEST_PREFIX "cfd_validation." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "cfd_validation;validation" TIMEOUT 900)
endif()
