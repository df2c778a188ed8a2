# mesher/surface: union of overlapping components (CGAL) and inside/outside queries (Embree in
# 3D, exact parity in 2D). CGAL and Embree are private: no type of theirs in a header here.
cartwheel_module(NAME mesher_surface
  SOURCES
    shells.cpp
    union.cpp
    union_2d.cpp
    union_3d.cpp
    rounding_repair_2d.cpp
    rounding_repair_3d.cpp
    rounding_weld.cpp
    inside_2d.cpp
    inside_3d.cpp
  PUBLIC_LIBS cartwheel::common
  PRIVATE_LIBS CGAL::CGAL embree)
