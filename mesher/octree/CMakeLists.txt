# mesher/octree: the linear octree, refinement about the surface and regions, buffer layers,
# 2:1 balance (docs/mesher.md, step 3). Cell keys, Morton codes and the grid geometry are in
# common/mesh (cell_key.hpp, grid.hpp): every stage locates cells with them.
cartwheel_module(NAME mesher_octree
  SOURCES
    balance.cpp
    linear_octree.cpp
    overlap.cpp
    refine.cpp
    refine_detail.cpp
    refine_request.cpp
  PUBLIC_LIBS cartwheel::common)
