# unit tests of mesher/surface (union, inside tests). cgal_reference.cpp holds the independent
# CGAL computations the results are checked against (intersection volumes and areas, exact
# point sides); CGAL is linked for it only. The mesher is linked for the contact tests, which
# mesh their unions (tests/unit/mesher/contact_shapes.hpp).
cartwheel_add_test(NAME test_mesher_surface
  SOURCES
    cgal_reference.cpp
    test_union_3d.cpp
    test_union_2d.cpp
    test_inside.cpp
    test_rounding_repair.cpp
  LABELS unit
  LIBRARIES cartwheel::mesher cartwheel::mesher_surface cartwheel::shapes CGAL::CGAL TBB::tbb)
