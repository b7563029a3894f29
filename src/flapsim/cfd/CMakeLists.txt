# OgFSI, the CFD tier (spec/cfd.md): meshes, mesh files, generators, overset assembly.
# A library of its own so that the dynamics tiers do not link gmsh, CGNS and HDF5.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(CGNS_INCLUDE_DIR cgnslib.h REQUIRED)
find_library(CGNS_LIBRARY cgns REQUIRED)

add_library(flapsim_cfd
  mesh/cell_type.cpp
  mesh/element_block.cpp
  mesh/mesh.cpp
  mesh/structured.cpp
  mesh/renumbering.cpp
  mesh/motion.cpp
  overset/donor_search.cpp
  overset/stencil.cpp
  overset/hole_cutting.cpp
  overset/assembly.cpp
  io/gmsh_session.cpp
  io/gmsh_reader.cpp
  io/cgns_io.cpp
  generate/box.cpp
  generate/o_grid.cpp
  generate/plate_wing.cpp
  io/fluent_reader.cpp
  io/plot3d_reader.cpp
  io/vtk_cells.cpp
  io/vtk_legacy.cpp
  io/vtu.cpp
  io/tecplot_writer.cpp
  io/mesh_file.cpp
  overset_case.cpp
  io/assembly_run.cpp
)
target_link_libraries(flapsim_cfd
  PUBLIC flapsim
  PRIVATE flapsim_warnings ${GMSH_LIBRARY} ${CGNS_LIBRARY})
target_include_directories(flapsim_cfd PRIVATE ${GMSH_INCLUDE_DIR} ${CGNS_INCLUDE_DIR})
target_compile_options(flapsim_cfd PRIVATE -fno-math-errno)
