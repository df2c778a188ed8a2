#pragma once
/// \file
/// 2:1 balance of a linear octree.
///
/// Rule (the design default): face neighbours differ by at most one level. Edge and vertex
/// neighbours are not balanced. Why that suffices here: the solver's fluxes and its
/// cell-centred least-squares gradients use face neighbours only, so what it needs of the
/// level jump is bounded by the face rule; an edge or vertex neighbour two levels apart
/// never enters a stencil. (With buffer_layers >= 1, refine.hpp, the refinement about the
/// surface is edge- and vertex-balanced near cut cells anyway.) If a later scheme reads
/// vertex neighbours (vertex-based reconstruction, node interpolation for output), this is
/// the place to add the rule.
///
/// Algorithm: ripple from the finest level down. At level L every parent P of a level-L leaf
/// needs each of its face neighbours at level L-1 to exist as a cell (be a leaf or refined);
/// a leaf coarser than L-1 containing such a neighbour is split along the path to it. New
/// leaves are at most level L-1, so one sweep L = finest ... 2 balances the whole tree. Each
/// level's requirement search runs in parallel (TBB), galloping from the leaf's own position.

#include "mesher/octree/linear_octree.hpp"

#include <cstdint>
#include <vector>

namespace cartwheel {

/// Refines `tree` (complete) until it is 2:1 face balanced; the result is the coarsest such
/// refinement. Returns, for every leaf of the result, the index in the input tree of the leaf
/// it lies in (itself when unchanged), so per-leaf data can be carried over.
template <int Dim> std::vector<std::uint32_t> balance_faces(LinearOctree<Dim>& tree);

/// True if every pair of face neighbours of `tree` differs by at most one level.
template <int Dim> bool is_face_balanced(const LinearOctree<Dim>& tree);

} // namespace cartwheel
