// The 2D geometric predicates of check_surface: exact segment tests (CGAL) on the candidate
// pairs that CGAL's box intersection finds.
#include "common/geometry/detail/facet_geometry.hpp"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

namespace cartwheel::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::int32_t>;

Point to_point(const Vec2& v) { return Point(v.x(), v.y()); }

/// Whether segments f and g intersect other than in the one vertex they share.
bool segments_intersect(const Polyline& surface, std::int32_t fi, std::int32_t gi) {
    const auto& f = surface.facets[fi];
    const auto& g = surface.facets[gi];
    int shared = 0;
    std::int32_t common = -1;
    for (std::int32_t a : f)
        for (std::int32_t b : g)
            if (a == b) {
                ++shared;
                common = a;
            }
    if (shared >= 2) return true; // the same two points traversed twice
    const Segment sf(to_point(surface.vertices[f[0]]), to_point(surface.vertices[f[1]]));
    const Segment sg(to_point(surface.vertices[g[0]]), to_point(surface.vertices[g[1]]));
    if (shared == 0) return CGAL::do_intersect(sf, sg);
    // One shared vertex v, other ends a and b: they overlap exactly when a, v, b are
    // collinear and v is not between a and b (the polyline folds back on itself).
    const Point v = to_point(surface.vertices[common]);
    const Point a = to_point(surface.vertices[f[0] == common ? f[1] : f[0]]);
    const Point b = to_point(surface.vertices[g[0] == common ? g[1] : g[0]]);
    return CGAL::collinear(a, v, b) && !CGAL::collinear_are_ordered_along_line(a, v, b);
}

} // namespace

template <> bool has_zero_measure<2>(const Surface<2>& surface, std::int32_t facet) {
    const auto& f = surface.facets[facet];
    return to_point(surface.vertices[f[0]]) == to_point(surface.vertices[f[1]]);
}

template <>
bool touch_only_at_coincident_vertices<2>(const Surface<2>& surface, const FacetPair& pair) {
    const auto& f = surface.facets[pair.first];
    const auto& g = surface.facets[pair.second];
    int shared = 0;
    std::size_t fi = 0, gi = 0;
    for (std::size_t i = 0; i < 2; ++i)
        for (std::size_t j = 0; j < 2; ++j)
            if (surface.vertices[f[i]] == surface.vertices[g[j]]) {
                ++shared;
                fi = i;
                gi = j;
            }
    if (shared != 1) return false;
    // As for a shared vertex v: they overlap beyond it when a, v, b fold back on one line.
    const Point v = to_point(surface.vertices[f[fi]]);
    const Point a = to_point(surface.vertices[f[1 - fi]]);
    const Point b = to_point(surface.vertices[g[1 - gi]]);
    return !(CGAL::collinear(a, v, b) && !CGAL::collinear_are_ordered_along_line(a, v, b));
}

template <>
std::vector<FacetPair> intersecting_pairs<2>(const Surface<2>& surface, const SideAdjacency&,
                                             const std::vector<std::vector<std::int32_t>>& groups) {
    std::vector<FacetPair> pairs;
    for (const auto& facets : groups) {
        std::vector<Box> boxes;
        boxes.reserve(facets.size());
        for (std::int32_t f : facets) {
            const auto& s = surface.facets[f];
            const auto box =
                to_point(surface.vertices[s[0]]).bbox() + to_point(surface.vertices[s[1]]).bbox();
            boxes.emplace_back(box, f);
        }
        // Closed boxes (the default topology), so segments that only touch are candidates.
        CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& p, const Box& q) {
            if (segments_intersect(surface, p.info(), q.info()))
                pairs.emplace_back(std::min(p.info(), q.info()), std::max(p.info(), q.info()));
        });
    }
    return pairs;
}

} // namespace cartwheel::detail
