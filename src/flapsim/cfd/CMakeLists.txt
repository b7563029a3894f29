# OgFSI, the CFD tier (spec/cfd.md): meshes, mesh files, generators, overset assembly.
# A library of its own so that the dynamics tiers do not link gmsh, CGNS and HDF5.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(CGNS_INCLUDE_DIR cgnslib.h REQUIRED)
find_library(CGNS_LIBRARY cgns REQUIRED)
# Linear solvers: hypre BoomerAMG (no CMake config or .pc in Debian's libhypre-dev). hypre's
# headers include mpi.h, so MPI comes too. Only the CXX component: the project enables no C
# compiler, and FindMPI refuses the C component then; MPI_CXX_SKIP_MPICXX keeps Open MPI's
# deprecated C++ bindings out of mpi.h. Both stay PRIVATE: no public header includes them.
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
# Partitions of parallel runs (no CMake config or .pc in Debian's libmetis-dev; 32-bit idx_t).
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
enable_language(C)  # FindHDF5 try-compiles a C program
find_package(HDF5 REQUIRED COMPONENTS C)  # restart files (io/checkpoint_file)

add_library(flapsim_cfd
  mesh/cell_type.cpp
  mesh/element_block.cpp
  mesh/mesh.cpp
  mesh/structured.cpp
  mesh/renumbering.cpp
  mesh/motion.cpp
  mesh/mesh_union.cpp
  overset/donor_search.cpp
  overset/stencil.cpp
  overset/hole_cutting.cpp
  overset/assembly.cpp
  io/gmsh_session.cpp
  io/gmsh_reader.cpp
  io/cgns_io.cpp
  generate/box.cpp
  generate/o_grid.cpp
  generate/disc.cpp
  generate/plate_wing.cpp
  generate/wing_surface.cpp
  generate/prism_layers.cpp
  generate/wing_block.cpp
  generate/channel_cylinder.cpp
  generate/distorted_channel.cpp
  io/fluent_reader.cpp
  io/plot3d_reader.cpp
  io/vtk_cells.cpp
  io/vtk_legacy.cpp
  io/vtu.cpp
  io/tecplot_writer.cpp
  io/mesh_file.cpp
  block_motion.cpp
  overset_case.cpp
  io/assembly_run.cpp
  linear/linear_solver.cpp
  linear/solve_start.cpp
  linear/ilu0.cpp
  linear/krylov.cpp
  linear/agglomeration.cpp
  linear/multigrid.cpp
  linear/mpi_environment.cpp
  linear/hypre_amg.cpp
  linear/distributed_krylov.cpp
  parallel/communicator.cpp
  parallel/row_distribution.cpp
  parallel/partition.cpp
  parallel/halo_exchange.cpp
  fvm/expression.cpp
  fvm/boundary_condition.cpp
  fvm/fv_geometry.cpp
  fvm/fv_matrix.cpp
  fvm/gradient.cpp
  fvm/flow_solver.cpp
  fvm/forces.cpp
  fvm/analytic.cpp
  fvm/overset_coupling.cpp
  flow_case.cpp
  flow_simulation.cpp
  io/flow_fields.cpp
  io/flow_run.cpp
  io/checkpoint_file.cpp
  io/flow_checkpoint.cpp
)
# Inlet and wall-velocity expressions of x, y, z, t in case files.
find_package(muparser REQUIRED CONFIG)
target_link_libraries(flapsim_cfd PRIVATE muparser::muparser)
target_link_libraries(flapsim_cfd
  PUBLIC flapsim
  PRIVATE flapsim_warnings ${GMSH_LIBRARY} ${CGNS_LIBRARY} ${HYPRE_LIBRARY} ${METIS_LIBRARY} MPI::MPI_CXX HDF5::HDF5)
target_include_directories(flapsim_cfd PRIVATE ${GMSH_INCLUDE_DIR} ${CGNS_INCLUDE_DIR}
  ${HYPRE_INCLUDE_DIR} ${METIS_INCLUDE_DIR})
target_compile_options(flapsim_cfd PRIVATE -fno-math-errno)
