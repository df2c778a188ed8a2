# unit tests of common/geometry (hand-written inputs in tests/data/geometry, real Cart3D files
# in the shared folder)
cartwheel_add_test(NAME test_geometry_io
  SOURCES
    test_tri_format.cpp
    test_other_formats.cpp
    test_shapes.cpp
  LABELS unit
  LIBRARIES cartwheel::geometry)

cartwheel_add_test(NAME test_geometry_checks
  SOURCES
    test_checks_3d.cpp
    test_checks_2d.cpp
    test_repair.cpp
    test_shapes.cpp
  LABELS unit
  LIBRARIES cartwheel::geometry)
