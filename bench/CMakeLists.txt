add_executable(flapsim_bench_wing bench_wing.cpp)
target_link_libraries(flapsim_bench_wing PRIVATE flapsim flapsim_warnings benchmark::benchmark)
target_compile_definitions(flapsim_bench_wing PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
