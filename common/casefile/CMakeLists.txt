# module casefile: see common/CMakeLists.txt (cartwheel_module)
# The case file (TOML) read strictly into the plain structs of case.hpp; users' reference:
# docs/case-file.md.
cartwheel_module(NAME casefile
  SOURCES
    case.cpp
    load_case.cpp
    read_common.cpp
    read_geometry.cpp
    read_motion.cpp
    read_physics.cpp
    read_solver.cpp
    read_time_output.cpp
  PUBLIC_LIBS cartwheel::core cartwheel::shapes cartwheel::motion)
