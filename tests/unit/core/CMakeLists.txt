cartwheel_add_test(NAME test_core
  SOURCES test_toml_table.cpp test_container.cpp test_atomic_output.cpp test_vtk_output.cpp
          test_surface.cpp test_progress.cpp test_cartesian_mesh.cpp test_cell_key.cpp
  LABELS unit
  LIBRARIES cartwheel::core ${VTK_LIBRARIES})
target_link_libraries(test_core PRIVATE util) # openpty, for the progress test's terminal
