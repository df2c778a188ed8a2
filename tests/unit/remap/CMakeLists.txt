# Unit and verification tests of remap (each links cartwheel::remap; meshes built in memory by
# the mesher library). test_remap_file also runs the remap executable.
cartwheel_add_test(NAME test_remap SOURCES test_remap_weights.cpp test_remap_file.cpp
                   LABELS unit verification
                   LIBRARIES cartwheel::remap cartwheel::mesher TIMEOUT 300)
add_dependencies(test_remap remap)
