#pragma once
/// \file
/// The solver's multigrid hierarchy, built from the mesher's CartesianMesh: level 0 is the fine
/// mesh with its faces as area vectors; each coarser level agglomerates the one below through
/// the mesher's `parent` map. A coarse face between cells P and Q gathers every fine face
/// joining a child of P to a child of Q (area vectors summed, centroids area-weighted), a
/// coarse boundary face every fine one of the same box side, a coarse wall every fine wall
/// piece of the same component; so each coarse cell closes exactly when its children do.

#include "common/mesh/cartesian_mesh.hpp"
#include "solver/mesh/flow_level.hpp"

#include <vector>

namespace cartwheel {

/// Coarse levels with more than this fraction of the cells of the level below are not used.
inline constexpr double max_coarsening_ratio = 0.7;

/// Builds up to `max_levels` levels (0: every level the mesh stores; at least the fine one),
/// stopping before a level that keeps more than max_coarsening_ratio of the cells below it.
/// With `merge_fraction` > 0 the fine level's control volumes merge the cut cells smaller than
/// that fraction of their leaf box into a neighbour (small_cell_merging.hpp); a merged volume
/// takes its representative's coarse cell, and a coarse cell left without children is
/// dropped. A coarse cell that would join the two sides of a thin wall (one of its cells has
/// a wall piece facing +e_k, another one facing -e_k: a pitched trailing edge's sides,
/// connected around its tip inside a coarse box) is not formed; its cells stay apart
/// (docs/solver.md, "Thin walls on the coarse levels").
template <int Dim> std::vector<FlowLevel<Dim>>
make_flow_levels(const CartesianMesh<Dim>& mesh, int max_levels = 0, double merge_fraction = 0.0);

/// Frees the face, boundary-face and wall centroids of `level`, which only a second-order
/// reconstruction reads: the multigrid's coarse levels are solved at first order (Multigrid).
/// About 20 B per fine cell of a 3D mesh.
template <int Dim> void release_reconstruction_points(FlowLevel<Dim>& level);

/// Largest |sum of outward area vectors| over the cells of `level`, divided by the cell's
/// total face area: the closure defect (0 up to round-off on a valid mesh).
template <int Dim> double worst_closure(const FlowLevel<Dim>& level);

} // namespace cartwheel
