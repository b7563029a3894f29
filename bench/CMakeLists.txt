add_executable(flapsim_bench_wing bench_wing.cpp)
target_link_libraries(flapsim_bench_wing PRIVATE flapsim flapsim_warnings benchmark::benchmark)
target_compile_definitions(flapsim_bench_wing PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(mujoco REQUIRED CONFIG)
add_executable(flapsim_bench_mav bench_mav.cpp)
target_include_directories(flapsim_bench_mav PRIVATE ${PROJECT_SOURCE_DIR}/tests/mav)
target_link_libraries(flapsim_bench_mav PRIVATE flapsim flapsim_warnings benchmark::benchmark mujoco::mujoco)
target_compile_definitions(flapsim_bench_mav PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Overset assembly at the size of Table 4.3 (issue 4).
add_executable(flapsim_bench_overset bench_overset.cpp)
target_link_libraries(flapsim_bench_overset PRIVATE flapsim_cfd flapsim_warnings benchmark::benchmark)

# Pressure-correction solves (linear solvers of the CFD tier): BoomerAMG against BiCGStab with
# ILU(0) and Jacobi. The model matrices are the tests' (tests/cfd/linear/model_matrices.hpp).
add_executable(flapsim_bench_linear bench_linear.cpp)
target_include_directories(flapsim_bench_linear PRIVATE ${PROJECT_SOURCE_DIR}/tests/cfd/linear)
target_link_libraries(flapsim_bench_linear PRIVATE flapsim_cfd flapsim_warnings benchmark::benchmark)

# Flow solver (issue 5): the cavity per step and cell (for bench/openfoam_cavity.sh) and one
# moving overset step split into motion + assembly and flow.
add_executable(flapsim_bench_cfd bench_cfd.cpp)
target_link_libraries(flapsim_bench_cfd PRIVATE flapsim_cfd flapsim_warnings benchmark::benchmark)
target_compile_definitions(flapsim_bench_cfd PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Coupled wing section (issue 12): per coupled step, the coupling's own share.
add_executable(flapsim_bench_fsi bench_fsi.cpp)
target_link_libraries(flapsim_bench_fsi PRIVATE flapsim_fsi flapsim_warnings benchmark::benchmark)
target_compile_definitions(flapsim_bench_fsi PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
