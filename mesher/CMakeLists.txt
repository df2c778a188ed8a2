# mesher: see docs/mesher.md. One static library per piece (octree, cut cells, surface
# preparation), the stage library (case geometry, assembly, output) and the thin executable.
add_subdirectory(octree)
add_subdirectory(cutcell)
add_subdirectory(surface)

cartwheel_stage(NAME mesher
  SOURCES
    agglomerate.cpp
    build_mesh.cpp
    coplanar_walls.cpp
    cut_cell_store.cpp
    case_geometry.cpp
    geometry_commands.cpp
    mesh_command.cpp
    step_output.cpp
    step_plan.cpp
  LIBS cartwheel::mesher_octree cartwheel::mesher_cutcell cartwheel::mesher_surface)
