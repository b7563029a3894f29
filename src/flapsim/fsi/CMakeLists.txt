# The fluid-structure coupling (ARCHITECTURE.md §6): the dynamics tiers driven by the flow
# solver's loads. Depends on both; neither depends on it.
add_library(flapsim_fsi
  pitching_section.cpp
  pitching_wing.cpp
  pitch_coupling.cpp
  section_qs.cpp
  fsi_case.cpp
  io/fsi_recorder.cpp
  io/section_recorder.cpp
  io/wing_recorder.cpp
  io/fsi_run.cpp
)
target_link_libraries(flapsim_fsi PUBLIC flapsim flapsim_cfd PRIVATE flapsim_warnings)
target_compile_options(flapsim_fsi PRIVATE -fno-math-errno)
