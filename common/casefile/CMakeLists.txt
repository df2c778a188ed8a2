# module casefile: see common/CMakeLists.txt (cartwheel_module)
cartwheel_module(NAME casefile
  SOURCES
    placeholder.cpp
  PUBLIC_LIBS cartwheel::core cartwheel::shapes cartwheel::motion)
