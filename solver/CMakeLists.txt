# solver: the flow solver (input validation so far) + the thin executable.
cartwheel_stage(NAME solver
  SOURCES
    solver_inputs.cpp)
