#pragma once
/// \file
/// Overlap tests of a cell box with a surface facet and with a refinement region. Both are
/// *conservative*: they never answer "apart" for a facet or region that touches the closed
/// box; they may answer "touch" for one that passes within a tiny (facet) or small (region)
/// distance of it. The cut-cell code treats a listed facet that misses the cell as
/// contributing nothing, so conservative lists cost time, never correctness.

#include "common/casefile/case.hpp"
#include "common/mesh/grid.hpp"

#include <array>

namespace cartwheel {

/// The vertices of one facet: a triangle in 3D, a segment in 2D.
template <int Dim> using FacetVertices = std::array<Vec<Dim>, Dim>;

/// True if the closed facet (triangle in 3D, segment in 2D) may touch the closed box.
///
/// A separating-axis test (3D: the 3 box normals, the triangle normal and the 9 cross
/// products of triangle edges with box axes; 2D: the 2 box normals and the segment normal),
/// evaluated with the box grown on every side by
///   tol = 1e-9 * (largest box edge) + 1e-12 * (largest |coordinate| of box centre and facet
///         vertices relative to it),
/// several orders of magnitude above the round-off of the projections, so a facet that
/// touches the box (even at one point, or lying in a face plane) is never reported apart.
/// A facet passing within `tol` of the box is reported touching. Degenerate facets (zero
/// area or length) are handled (the degenerate axes separate nothing).
template <int Dim> bool facet_touches_box(const FacetVertices<Dim>& facet, const Box<Dim>& box);

/// True if the refinement region may contain a point of the closed box (2D boxes are taken
/// in the z = 0 plane of the region's Vec3 geometry). Box regions: exact closed test.
/// Cylinders, cones, shells: the box's range of axial position s (exact: extreme at a
/// corner) must meet [0, 1]; its largest distance from the axis (exact: at a corner) must
/// reach the inner radius; and a lower bound on its smallest distance from the axis segment
/// over that s-range (convex minimisation by golden section, less its Lipschitz error bound)
/// must not exceed the largest outer radius over that s-range. Conservative: a box that
/// meets the region always passes; a box that does not may pass only if it lies within about
/// its own size of the region (at a cone's or shell's ends, or where the cone radius varies
/// across the box). A region with start == end contains nothing.
template <int Dim> bool region_touches_box(const RefineRegion& region, const Box<Dim>& box);

} // namespace cartwheel
