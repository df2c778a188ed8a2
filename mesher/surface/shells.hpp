#pragma once
/// \file
/// Closed shells of a surface and their bounding boxes, shared by the union and the point
/// classifiers of mesher/surface.
///
/// A shell is a set of facets connected through shared sides: edges (pairs of vertex indices)
/// in 3D, vertices in 2D, as in check_surface (common/geometry/checks.hpp); shells are numbered
/// in the same order as its report (the order of their lowest facet). Connectivity is by
/// vertex index only, never by coordinates.

#include "common/geometry/surface.hpp"

#include <cstdint>
#include <vector>

namespace cartwheel {

/// The shells of a surface, with the axis-aligned box of each (geometry units).
template <int Dim> struct ShellSet {
    std::vector<std::int32_t> facet_shell;               ///< per facet: its shell (0-based)
    std::vector<std::vector<std::int32_t>> shell_facets; ///< per shell: its facets, increasing
    std::vector<Bounds<Dim>> shell_bounds;               ///< per shell: box of its vertices

    /// Number of shells.
    std::size_t size() const { return shell_facets.size(); }
};

/// Finds the shells of `surface`. Vertex indices must be valid. O(n log n) in the facets.
template <int Dim> ShellSet<Dim> find_shells(const Surface<Dim>& surface);

/// True if the closed boxes `a` and `b` share a point (touching counts).
template <int Dim> bool boxes_overlap(const Bounds<Dim>& a, const Bounds<Dim>& b);

/// The facets `facets` of `surface` as a surface of their own: the vertices they use, in
/// increasing order of their index in `surface` (so coordinates are copied bit for bit), the
/// facets in the order given, the same `components` table.
template <int Dim>
Surface<Dim> extract_facets(const Surface<Dim>& surface, const std::vector<std::int32_t>& facets);

} // namespace cartwheel
