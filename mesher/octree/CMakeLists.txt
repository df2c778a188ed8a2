cartwheel_module(NAME mesher_octree
  SOURCES
    placeholder.cpp
  PUBLIC_LIBS cartwheel::common)
