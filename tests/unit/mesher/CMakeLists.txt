# unit tests of the mesher: its stage library here, its pieces in the subfolders
cartwheel_add_test(NAME test_mesher SOURCES test_agglomerate.cpp test_case_geometry.cpp
                   test_coplanar_walls.cpp LABELS unit
                   LIBRARIES cartwheel::mesher)
cartwheel_add_test(NAME test_step_plan SOURCES test_step_plan.cpp LABELS unit
                   LIBRARIES cartwheel::mesher)
cartwheel_add_test(NAME test_build_mesh SOURCES test_build_mesh.cpp LABELS unit verification
                   LIBRARIES cartwheel::mesher ${VTK_LIBRARIES})
# The full-size checks of the same binary (DISABLED_ in a normal run).
add_test(NAME test_build_mesh_full
         COMMAND test_build_mesh --gtest_filter=BuildMeshFull.* --gtest_also_run_disabled_tests
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(test_build_mesh_full PROPERTIES LABELS "slow;verification" TIMEOUT 1800)
add_subdirectory(octree)
add_subdirectory(cutcell)
add_subdirectory(surface)
# Robustness campaign of the surface union (issue 23): seeded random arrangements, each meshed
# and checked; the CI share here, ten times as many behind the slow label.
cartwheel_add_test(NAME test_union_campaign SOURCES test_union_campaign.cpp LABELS unit
                   LIBRARIES cartwheel::mesher)
add_test(NAME test_union_campaign_slow
         COMMAND test_union_campaign --gtest_filter=CampaignSlow.* --gtest_also_run_disabled_tests
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(test_union_campaign_slow PROPERTIES LABELS slow TIMEOUT 7200)
