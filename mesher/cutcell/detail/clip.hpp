#pragma once
/// \file
/// Symbolic clipping of one facet by the perturbed cell box (cut_cell.hpp conventions).
///
/// Every vertex of a clipped facet carries a label naming what it is, so that its side of any
/// box plane is decided by an exact predicate and its coordinates are computed canonically:
/// - vertex:  a surface vertex inside the box;
/// - edge:    surface edge (v0 < v1) crossing box plane `plane0` (computed from v0 toward v1);
/// - facet:   the facet crossing the box line where planes `plane0` and `plane1` meet (3D),
///            computed from the facet's plane equation.
/// A box corner is never on a facet under the perturbation, so no other kind exists.
/// Plane ids are face indices 2 * axis + side.

#include "common/geometry/surface.hpp"
#include "mesher/cutcell/detail/predicates.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace cartwheel::cutcell_detail {

enum class LabelKind : std::uint8_t { vertex, edge, facet };

/// What a clipped vertex is (see the file comment).
struct Label {
    LabelKind kind = LabelKind::vertex;
    std::uint8_t plane0 = 0;
    std::uint8_t plane1 = 0;
    std::int32_t v0 = -1;
    std::int32_t v1 = -1;
};

/// What a clipped polygon's edge lies on: a surface edge (v0 < v1) or a box plane.
struct Support {
    bool on_plane = false;
    std::uint8_t plane = 0;
    std::int32_t v0 = -1;
    std::int32_t v1 = -1;
};

/// A triangle clipped by 6 planes has at most 9 vertices.
inline constexpr int max_clip_vertices = 12;

/// One facet clipped to the box: a convex polygon (3D, counter-clockwise about the facet's
/// outward normal) or a segment (2D, in the facet's direction). supports[i] is the support of
/// the edge from vertex i to vertex i + 1 (3D only).
template <int Dim> struct ClippedFacet {
    std::int32_t facet = -1;
    int count = 0;
    FacetPoints<Dim> corners{}; ///< the facet's own vertices, in its order
    std::array<Label, max_clip_vertices> labels{};
    std::array<Vec<Dim>, max_clip_vertices> points{};
    std::array<Support, max_clip_vertices> supports{};
};

inline int plane_axis(int plane) { return plane >> 1; }
inline int plane_side(int plane) { return plane & 1; }
template <int Dim> double plane_value(const Bounds<Dim>& box, int plane) {
    return plane_side(plane) ? box.hi[plane_axis(plane)] : box.lo[plane_axis(plane)];
}

/// Is a surface vertex inside the (perturbed) half-space of box plane `plane`?
template <int Dim> bool vertex_inside(const Bounds<Dim>& box, const Vec<Dim>& x, int plane) {
    const int a = plane_axis(plane);
    return plane_side(plane) ? x[a] <= box.hi[a] : x[a] > box.lo[a];
}

/// Canonical point of surface edge (s, t) (s the lower vertex index) on plane x_a = c, clamped
/// to the box against round-off.
template <int Dim>
Vec<Dim> edge_point(const Vec<Dim>& s, const Vec<Dim>& t, int a, double c, const Bounds<Dim>& box) {
    const double r = (c - s[a]) / (t[a] - s[a]);
    Vec<Dim> x;
    for (int i = 0; i < Dim; ++i)
        x[i] = i == a ? c : std::clamp(s[i] + r * (t[i] - s[i]), box.lo[i], box.hi[i]);
    return x;
}

/// Clips facet `facet` by the perturbed box; returns false if it does not meet the box.
/// Throws std::invalid_argument for a zero-area facet that meets the box.
template <int Dim> bool clip_facet(const Bounds<Dim>& box, const Surface<Dim>& surface,
                                   std::int32_t facet, ClippedFacet<Dim>& out);

/// Box lines: the Dim * 2^(Dim-1) grid lines along which the cell's edges run (3D: the 12
/// edges; 2D: the 4 sides). Line id = k * 2^(Dim-1) + bits of the sides of the other axes
/// (ascending axis order).
template <int Dim> inline constexpr int box_line_count = Dim*(1 << (Dim - 1));

/// Line along axis k through the corner whose other-axis sides are `corner` bits.
template <int Dim> int box_line_id(int k, std::uint32_t corner) {
    int bits = 0, n = 0;
    for (int a = 0; a < Dim; ++a)
        if (a != k) bits |= static_cast<int>((corner >> a) & 1u) << n++;
    return k * (1 << (Dim - 1)) + bits;
}
/// Direction axis of a box line.
template <int Dim> int box_line_axis(int line) { return line / (1 << (Dim - 1)); }
/// Corner at the line's lower end (bit k clear).
template <int Dim> std::uint32_t box_line_corner(int line) {
    const int k = box_line_axis<Dim>(line);
    int bits = line % (1 << (Dim - 1)), n = 0;
    std::uint32_t corner = 0;
    for (int a = 0; a < Dim; ++a)
        if (a != k) corner |= static_cast<std::uint32_t>((bits >> n++) & 1) << a;
    return corner;
}
/// A point of the line (its lower corner).
template <int Dim> Vec<Dim> box_corner(const Bounds<Dim>& box, std::uint32_t corner) {
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) x[a] = (corner >> a) & 1u ? box.hi[a] : box.lo[a];
    return x;
}

} // namespace cartwheel::cutcell_detail
