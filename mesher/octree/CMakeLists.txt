# mesher/octree: cell keys and Morton codes, the grid, the linear octree, refinement about
# the surface and regions, buffer layers, 2:1 balance (docs/mesher.md, step 3).
cartwheel_module(NAME mesher_octree
  SOURCES
    balance.cpp
    cell_key.cpp
    grid.cpp
    linear_octree.cpp
    overlap.cpp
    refine.cpp
    refine_detail.cpp
    refine_request.cpp
  PUBLIC_LIBS cartwheel::common)
