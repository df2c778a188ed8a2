# module geometry: see common/CMakeLists.txt (cartwheel_module)
cartwheel_module(NAME geometry
  SOURCES
    placeholder.cpp
  PUBLIC_LIBS cartwheel::core
  PRIVATE_LIBS CGAL::CGAL)
