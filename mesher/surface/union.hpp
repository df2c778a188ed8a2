#pragma once
/// \file
/// Step 2 of the mesher (docs/mesher.md): the wetted surface of the union of a case's closed
/// shells. Canard and tail roots buried in the body, or any two components that overlap,
/// become one closed, non-self-intersecting surface; after this step only the surface that
/// bounds the fluid exists.
///
/// Conventions (surface.hpp): outward orientation, components by index. Every output facet
/// lies on one input facet and carries that facet's component index; the `components` table
/// is copied unchanged.
///
/// What happens to each shell:
/// - shells that overlap no other shell (boxes apart, or CGAL finds neither a surface
///   intersection nor containment) are copied bit for bit (same coordinates, same facet
///   order and orientation; vertices renumbered only if the input had unused ones);
/// - each group of transitively overlapping shells (touching counts: a shared face area, an
///   edge, a point) is replaced by the boundary of the union of their volumes: CGAL Polygon
///   Mesh Processing corefinement in 3D, CGAL's 2D regularised Boolean set operations
///   (Polygon_set_2, exact kernel) in 2D. A shell inside another vanishes; coincident faces of
///   opposite orientation (a fin's root face on a flat body facet) vanish; an enclosed void of
///   the union (fluid sealed off from the far field, a boundary of negative volume) is dropped,
///   since no fluid cell can reach it.
/// - where shells touch along an edge or at a point, the union is not a manifold; it is split
///   there so that every edge has two facets: one copy of the contact edge or point per fluid
///   wedge, each joining the facets that bound that wedge (3D: an exact construction in
///   union_3d.cpp where CGAL's union refuses; 2D: CGAL's loops pass a contact point twice). The
///   copies have the same coordinates; the cut cells, which join walls and traces by vertex
///   index, then keep the fluid on the two sides of a contact apart. Such a union touches
///   itself only at those coincident vertices (checked: SurfaceCheckOptions).
/// Output order: the unchanged shells' facets in input order, then each merged group, in 3D
/// in an order that depends on its geometry only (vertices by coordinates, facets by vertices:
/// CGAL's own order depends on heap addresses, so the same input gives the same output in every
/// build and run).
///
/// Welding: before the Booleans of a group, input vertices of two overlapping shells that lie
/// within round-off of each other (8 ulps of the group's largest coordinate) are made one
/// point (weld_shells, rounding_repair.hpp; logged), so the union meets them exactly instead
/// of making new vertices within round-off of them.
///
/// Exactness: all topological decisions are exact (CGAL's exact predicates, and exact
/// constructions of the intersection points while the split facets are retriangulated). The
/// new vertices on the intersection curves are then rounded to double, which moves them by
/// at most half an ulp. Where features of the exact union are smaller than that (coincident
/// fin and body planes: uncanted tails whose trailing edges lie along base spokes), rounding
/// leaves zero-area triangles or folds; rounding_repair.hpp repairs them, exactly first
/// (collapses of coincident vertices, flips of zero-area triangles: nothing moves) and, only
/// if the group still fails check_surface, by snapping new vertices within 8 ulps onto their
/// neighbours. What was repaired is logged. Every merged group is re-checked with
/// check_surface and an InputError is thrown if it is still invalid. Input vertices keep their
/// exact coordinates, except welded ones, which take those of the vertex they are welded onto.

#include "common/geometry/surface.hpp"

namespace cartwheel {

/// The closed, non-self-intersecting wetted surface of the union of all closed shells of
/// `surface` (Dim 2 or 3), as described in the file comment. Precondition: `surface` passes
/// check_surface (closed, consistently outward-oriented shells; overlaps only between shells
/// with no component in common). Throws InputError if an input shell self-intersects near the
/// intersection curve, or if rounding left an invalid surface the repair could not mend; the
/// message names the components and what the repair did. Logs (spdlog::info) what was
/// merged and how long it took. Safe to call with floating-point traps enabled (they are masked
/// inside CGAL). Does not modify `surface`.
template <int Dim> Surface<Dim> surface_union(const Surface<Dim>& surface);

} // namespace cartwheel
