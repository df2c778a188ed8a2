#pragma once
/// \file
/// Literal rows of a mesh difference stored as residuals against the geometry their keys
/// predict (the mesh difference's encoding; see mesh_difference.hpp).
///
/// Most rows a moved component makes literal are uncut cells and whole faces that only changed
/// keys (the refinement follows the component). Their geometry is that of their boxes, exactly
/// as the mesher computes it:
/// - a cell: the volume (hi - lo).prod() and centre 0.5 (lo + hi) of its leaf box;
/// - a face between cells (owner below neighbour along its axis): the Cartesian face of the
///   finer side's box (the owner's at equal levels), area the product of its extents and
///   centroid its centre; a domain face (neighbour code -1 - f): face f of the owner's box;
/// - a wall piece: its centroid lies in its cell, so the cell's centroid predicts its leading
///   bits; its area vector has no prediction.
/// Each value is stored as the XOR of its bits with the prediction's: zero where the
/// prediction is exact, leading zero bits where it is close (a cut cell's centroid near its
/// box centre), which the deflate of the literal sections removes. The encoding is lossless
/// whatever the prediction's quality, and XOR is its own inverse: the same calls encode and
/// decode, because a prediction reads only values the call does not change (keys, face cells
/// and axes, the cells' true centroids). A row whose key or cells are invalid (a corrupt
/// file) gets no prediction; the assembled mesh's checks then report it.

#include "common/mesh/cartesian_mesh.hpp"

namespace cartwheel {

/// Toggles the literal cells' volumes and centroids between values and residuals against
/// their own keys' boxes (`literal`'s grid).
template <int Dim> void toggle_cell_residuals(CartesianMesh<Dim>& literal);

/// Toggles the literal faces' areas and centroids and the literal walls' centroids between
/// values and residuals. Their cell indices refer to `cells`: the step mesh, or at least its
/// cell table (keys and true centroids) with `literal`'s grid.
template <int Dim>
void toggle_face_wall_residuals(CartesianMesh<Dim>& literal, const CartesianMesh<Dim>& cells);

} // namespace cartwheel
