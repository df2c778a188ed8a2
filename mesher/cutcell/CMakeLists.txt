cartwheel_module(NAME mesher_cutcell
  SOURCES
    placeholder.cpp
  PUBLIC_LIBS cartwheel::common)
