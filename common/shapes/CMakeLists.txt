# module shapes: see common/CMakeLists.txt (cartwheel_module)
cartwheel_module(NAME shapes
  SOURCES
    placeholder.cpp
  PUBLIC_LIBS cartwheel::core)
