#pragma once
/// \file
/// The geometric predicates of the checks, one implementation per dimension (CGAL inside
/// checks_2d.cpp and checks_3d.cpp; no CGAL type here). Internal to the geometry module.

#include "common/geometry/detail/facet_adjacency.hpp"
#include "common/geometry/surface.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace cartwheel::detail {

using FacetPair = std::pair<std::int32_t, std::int32_t>;

/// True if facet `facet` has zero area (3D: its points are collinear, by CGAL's exact
/// predicate) or zero length (2D: its end points are equal). Coordinates must be finite.
template <int Dim> bool has_zero_measure(const Surface<Dim>& surface, std::int32_t facet);

/// For each group of facets, every pair (a < b, 0-based) of the group that intersects other
/// than in the vertices and edges they share (exact predicates). Facets of different groups
/// are not tested against each other. Preconditions (earlier checks): finite coordinates, no
/// degenerate facet, every side used twice with opposite directions, each group a union of
/// shells. Order of the pairs is unspecified.
template <int Dim>
std::vector<FacetPair> intersecting_pairs(const Surface<Dim>& surface,
                                          const SideAdjacency& adjacency,
                                          const std::vector<std::vector<std::int32_t>>& groups);

/// True if facets `pair` meet only in points where each has a vertex and the two vertices
/// have the same coordinates (the same index or not): the two facets, with such vertices made
/// one, intersect only in the vertices and edges they then share (exact).
template <int Dim>
bool touch_only_at_coincident_vertices(const Surface<Dim>& surface, const FacetPair& pair);

template <> bool has_zero_measure<2>(const Surface<2>& surface, std::int32_t facet);
template <> bool has_zero_measure<3>(const Surface<3>& surface, std::int32_t facet);
template <> bool touch_only_at_coincident_vertices<2>(const Surface<2>&, const FacetPair&);
template <> bool touch_only_at_coincident_vertices<3>(const Surface<3>&, const FacetPair&);
template <>
std::vector<FacetPair> intersecting_pairs<2>(const Surface<2>&, const SideAdjacency&,
                                             const std::vector<std::vector<std::int32_t>>&);
template <>
std::vector<FacetPair> intersecting_pairs<3>(const Surface<3>&, const SideAdjacency&,
                                             const std::vector<std::vector<std::int32_t>>&);

} // namespace cartwheel::detail
