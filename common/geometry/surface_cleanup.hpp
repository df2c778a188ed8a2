#pragma once
/// \file
/// Exact, topology-only clean-ups of a surface, shared by the STL reader (welding is part of
/// reading STL) and by repair_surface.

#include "common/geometry/surface.hpp"

#include <cstddef>

namespace cartwheel {

/// Merges vertices whose coordinates are exactly equal (bit for bit, except that -0.0 equals
/// +0.0); a vertex with a NaN coordinate is never merged. The first occurrence is kept, the
/// survivors keep their relative order, facets are renumbered. Vertices no facet uses are kept.
/// Returns the number of vertices removed. Cost: O(n log n) in the vertex count.
template <int Dim> std::size_t merge_duplicate_vertices(Surface<Dim>& surface);

/// Removes facets that repeat an earlier facet of the same component with the same vertices
/// in the same cyclic order (same orientation). A repeated facet in another component, or with
/// the opposite orientation, is kept: which one is meant is not a safe guess. Returns the
/// number of facets removed; the others keep their order.
template <int Dim> std::size_t drop_duplicate_facets(Surface<Dim>& surface);

} // namespace cartwheel
