#pragma once
/// \file
/// The wall pieces of a control volume that lie in one plane, merged into one piece
/// (docs/mesher.md, step 6). A cut cell holds one wall piece per surface facet it meets, and a
/// cell facing a sliver one per face piece against it; a flat face of a component (a canard's
/// double wedge, a wedge ramp, a cylinder's facet strip, a body face on a grid plane) is many
/// coplanar facets, hence several coplanar pieces per control volume. Their union is one
/// planar polygon of the same control volume and component: its area vector is the sum of
/// theirs and its centroid their area-weighted mean, so closure and the surface's area and
/// first moment are unchanged (to rounding), and so is the pressure force of any linear
/// pressure field over it. Merging shrinks the mesh, the solver's wall loop and, most, the
/// differences of moving components (RM-1 quickstart: 903,503 pieces -> 509,187; the largest
/// step difference 13.1 -> 7.6 MB).
///
/// Coplanar means: the same control volume (region) and component, unit normals within
/// `coplanar_tolerance` of each other and the planes within `coplanar_tolerance` times the
/// cell's size apart, measured against the first piece of the group (the facets of a flat face
/// agree to rounding, about 1e-14; distinct faces of real geometry differ by far more). A piece
/// of zero area (the cut of a facet that only touches the cell along an edge or at a corner)
/// carries no flux and is dropped.

#include "common/mesh/cartesian_mesh.hpp"
#include "common/mesh/grid.hpp"
#include "mesher/cut_cell_store.hpp"

#include <span>
#include <vector>

namespace cartwheel {

/// Angle (radians) and plane distance (in cell sizes) under which two wall pieces are one plane.
inline constexpr double coplanar_tolerance = 1e-10;

/// Appends to `out` the pieces of `walls` (one cell's, any order) with the coplanar ones of one
/// region and component merged, in the order of each group's first piece, and those of zero
/// area dropped. `cell_size` scales
/// the plane distance.
template <int Dim> void merge_coplanar_walls(std::span<const StoredWall<Dim>> walls,
                                             double cell_size, std::vector<StoredWall<Dim>>& out);

/// Merges the coplanar wall pieces of every control volume of `mesh` (built on `grid`). The
/// walls end up in control-volume order, each volume's in the order of its groups' first
/// pieces.
template <int Dim> void merge_coplanar_walls(CartesianMesh<Dim>& mesh, const Grid<Dim>& grid);

} // namespace cartwheel
