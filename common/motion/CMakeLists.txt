# module motion: see common/CMakeLists.txt (cartwheel_module)
cartwheel_module(NAME motion
  SOURCES
    placeholder.cpp
  PUBLIC_LIBS cartwheel::core)
