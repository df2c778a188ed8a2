# tests of mesher/cutcell
cartwheel_add_test(NAME test_cutcell
  SOURCES
    test_cutcell_3d.cpp
    test_cutcell_2d.cpp
    test_sub_faces.cpp
  LABELS unit verification
  LIBRARIES cartwheel::mesher_cutcell cartwheel::shapes)
