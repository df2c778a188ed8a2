# remap: the interpolation operator I_n^{n+1} between two step meshes (docs/remap.md).
#   operator/  the operator type, its file (container kind remap_operator) and apply_remap()
#   weights/   the remap weights: leaf matching, pool weights, swept cells
cartwheel_stage(NAME remap
  SOURCES
    operator/remap_operator.cpp
    weights/matching.cpp
    weights/swept_cells.cpp
    weights/build_operator.cpp
    remap_inputs.cpp
    remap_command.cpp)
