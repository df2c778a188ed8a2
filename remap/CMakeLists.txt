# remap: operator construction (input validation so far) + the thin executable.
cartwheel_stage(NAME remap
  SOURCES
    remap_inputs.cpp)
