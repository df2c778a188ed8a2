# unit tests of the mesher's pieces (one subfolder each)
add_subdirectory(octree)
add_subdirectory(cutcell)
add_subdirectory(surface)
