#pragma once
/// \file
/// Internal to mesher/surface (not part of its interface): the repair of what rounding the
/// exact union's new vertices to double can break, in exact arithmetic on the rounded
/// coordinates (CGAL's exact predicates on doubles), with no geometric change at all.
///
/// Why it is needed: the union's topology is exact, but a vertex of the exact union that lies
/// within half an ulp of another vertex, or of the line through two others, can round onto
/// it. The exact union of coinciding features has such vertices: the trailing edge of an
/// uncanted fin lying in the base plane along a base spoke (the "x"-tail missile of issue 23:
/// the fin's edge and the spoke differ by the rounding of cos 45 deg and sin 45 deg, so their
/// exact intersections lie 1e-17 apart), a fin plane through a body vertex. After rounding,
/// a triangle can have all three vertices on one line (zero area) or two at one point.
///
/// Two stages (surface_union): the exact repair first, which moves nothing; only if the result
/// still fails check_surface (a rounded vertex landed on the wrong side of a neighbour: a fold
/// reported as two intersecting triangles), the snapping repair below. A union that was valid
/// after rounding is thus never changed beyond exact degeneracies.
/// Which vertices may move: only the new ones (`rounded`), and only onto a neighbouring vertex
/// within round-off (snap_ulps = 8 ulps of the largest coordinate: the exact point was that
/// close, and half an ulp of rounding already moved it). Input vertices never move, and
/// nothing is done to a facet whose vertices are all input vertices unless it has zero area.
///
/// What is repaired, 3D (a closed, oriented triangulation; every operation keeps it closed,
/// manifold and oriented; the point set covered by the surface moves by at most the snap
/// distance, so the enclosed volume is the exact union's within round-off):
/// - an edge whose ends are one point, or whose new end lies within round-off of the other
///   end: the edge is collapsed (the new end merged into the other; the two triangles on the
///   edge disappear), if the link condition holds (the two ends have exactly the two opposite
///   vertices as common neighbours). This is snap rounding of that vertex onto its neighbour;
/// - a zero-area triangle with three distinct vertices, or a triangle with a new vertex
///   within round-off of the opposite (longest) edge: that edge is flipped, which splits the
///   neighbouring triangle at the middle vertex (the two new triangles cover the neighbour,
///   exactly when the triangle had zero area, and take its component), if the new edge does
///   not exist already. No point moves.
/// Repeated until no such facet is left or no operation applies (then the caller's
/// check_surface reports what is left).
/// 2D (closed loops): a segment whose ends are one point, or whose new end lies within
/// round-off of the other, is removed (its ends merged); a loop left with all its points on
/// one line, which rounding has flattened (its exact area is below round-off), is removed.
///
/// Cost: a few flops and one exact collinearity test per facet when nothing needs repair;
/// otherwise an edge map per pass, passes bounded.

#include "common/geometry/surface.hpp"
#include "mesher/surface/shells.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace cartwheel::surface_detail {

/// Round-off scale of the repair and the weld: features up to this many ulps of the largest
/// coordinate involved are below what rounding (half an ulp per coordinate) represents
/// faithfully.
constexpr double snap_ulps = 8.0;

/// What repair_rounding did.
struct RoundingRepair {
    std::size_t degenerate = 0; ///< degenerate facets found before the repair
    std::size_t collapses = 0;  ///< edges of coincident vertices collapsed (2D: segments removed)
    std::size_t snaps = 0;      ///< new vertices merged into a neighbour within round-off
    double largest_snap = 0.0;  ///< largest coordinate change of a snapped vertex
    std::size_t flips = 0;      ///< edges flipped to split a neighbour at a collinear vertex
    std::size_t loops_removed = 0; ///< 2D: loops flattened by rounding, removed
    std::size_t left = 0;          ///< degenerate facets the repair could not remove

    bool acted() const { return collapses + snaps + flips + loops_removed > 0; }
    /// "3 zero-area triangles: 2 edge flips, 1 collapse of coincident vertices".
    std::string describe(int dim) const;
};

inline std::string RoundingRepair::describe(int dim) const {
    std::string text = std::to_string(degenerate) +
                       (dim == 3 ? " zero-area triangle(s)" : " zero-length segment(s)");
    text += " and features below round-off: " + std::to_string(collapses) +
            " collapse(s) of coincident vertices, " + std::to_string(snaps) +
            " new vertex(es) snapped onto a neighbour (by at most " +
            fmt::format("{:.2g}", largest_snap) + ")";
    if (dim == 3) text += ", " + std::to_string(flips) + " edge flip(s) at collinear vertices";
    if (loops_removed > 0)
        text += ", " + std::to_string(loops_removed) + " loop(s) flattened to a line removed";
    if (left > 0) text += ", " + std::to_string(left) + " left unrepaired";
    return text;
}

/// Repairs `surface` (closed, oriented shells, as the union produces them) in place as
/// described in the file comment; `rounded[v]` is 1 for a new vertex (kept in step with the
/// vertices: resized to them, compacted with them). With `snap` false only what is exactly
/// degenerate is repaired (coincident vertices, zero-area triangles: no point moves); with
/// `snap` true also the features below round-off (snaps and near-collinear flips). Facets keep
/// their order except that removed ones are dropped; vertices no facet uses are removed. Call
/// inside a ScopedLibraryFpEnv (CGAL's filters).
template <int Dim>
RoundingRepair repair_rounding(Surface<Dim>& surface, std::vector<char>& rounded, bool snap);

/// The welds weld_shells found.
struct WeldReport {
    /// (vertex, target): the vertex is to take the target's coordinates; targets never move.
    std::vector<std::pair<std::int32_t, std::int32_t>> moves;
    double largest = 0.0; ///< largest coordinate change of a welded vertex
};

/// Before the Booleans of `group` (surface_union): the input vertices of two overlapping
/// shells of `group` (`neighbours`: the overlap graph, by shell) that lie within round-off of
/// each other (snap_ulps ulps of the group's largest coordinate, in every coordinate), to be
/// made one point. Vertices are taken in increasing index; each is welded onto the
/// lowest-indexed vertex of another, overlapping shell within that distance which is not
/// welded itself, so no vertex moves by more than the tolerance and the result does not depend
/// on the order of facets. Vertices at exactly the same point are not listed. Connectivity is
/// unchanged, so `shells` still describes the welded surface.
///
/// Why: two components meant to share points (a copy turned by an exact angle about a centre
/// that is not exactly representable, parts built from separately rounded formulas) have
/// vertices an ulp or so apart. Their exact union then has intersection points within
/// round-off of each other, which rounding scrambles, sometimes beyond what repair_rounding
/// can mend, and whether it can depends on the order CGAL emits the union in. With the points
/// made one, the two shells meet exactly at them (and facets on the same points are exactly
/// coplanar), which the exact Booleans handle without new vertices there.
/// A shell that only nearly touches another there (a gap of a few ulps at a vertex) would be
/// made to touch; that is as far as the weld goes.
template <int Dim> WeldReport weld_shells(const Surface<Dim>& surface, const ShellSet<Dim>& shells,
                                          const std::vector<std::int32_t>& group,
                                          const std::vector<std::vector<std::int32_t>>& neighbours);

} // namespace cartwheel::surface_detail
