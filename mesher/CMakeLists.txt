# mesher: case geometry (and, next, the cut-cell mesh builder) + the thin executable.
cartwheel_stage(NAME mesher
  SOURCES
    case_geometry.cpp
    geometry_commands.cpp)
