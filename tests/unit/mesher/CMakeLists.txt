# unit tests of the mesher: its stage library here, its pieces in the subfolders
cartwheel_add_test(NAME test_mesher SOURCES test_agglomerate.cpp LABELS unit
                   LIBRARIES cartwheel::mesher)
cartwheel_add_test(NAME test_build_mesh SOURCES test_build_mesh.cpp LABELS unit verification
                   LIBRARIES cartwheel::mesher ${VTK_LIBRARIES})
add_subdirectory(octree)
add_subdirectory(cutcell)
add_subdirectory(surface)
