cartwheel_module(NAME mesher_surface
  SOURCES
    placeholder.cpp
  PUBLIC_LIBS cartwheel::common)
