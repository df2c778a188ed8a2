cartwheel_add_test(NAME test_core
  SOURCES test_toml_table.cpp test_container.cpp test_atomic_output.cpp test_vtk_output.cpp
          test_surface.cpp test_progress.cpp test_cartesian_mesh.cpp test_cell_key.cpp
  LABELS unit
  LIBRARIES cartwheel::core ${VTK_LIBRARIES})
target_link_libraries(test_core PRIVATE util) # openpty, for the progress test's terminal
# Step meshes as differences from a base mesh: builds real meshes with the mesher library.
cartwheel_add_test(NAME test_mesh_difference SOURCES test_mesh_difference.cpp
  LABELS unit verification
  LIBRARIES cartwheel::mesher)
add_test(NAME test_mesh_difference_slow
         COMMAND test_mesh_difference --gtest_filter=MeshDifferenceSlow.*
                 --gtest_also_run_disabled_tests
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(test_mesh_difference_slow PROPERTIES LABELS "slow;verification" TIMEOUT 1800)
