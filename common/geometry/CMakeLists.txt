# module geometry: surface file readers/writers, validity checks and repair. CGAL is private:
# no CGAL type appears in a header of this module (it is wrapped in the .cpp files).
cartwheel_module(NAME geometry
  SOURCES
    detail/text_scanner.cpp
    detail/facet_adjacency.cpp
    surface_cleanup.cpp
    tri_format.cpp
    tri_ascii.cpp
    tri_binary.cpp
    stl_format.cpp
    polygon_soup_formats.cpp
    surface_io.cpp
    checks.cpp
    checks_2d.cpp
    checks_3d.cpp
    repair.cpp
  PUBLIC_LIBS cartwheel::core
  PRIVATE_LIBS CGAL::CGAL)
