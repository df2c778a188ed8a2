// repair_rounding in 2D: zero-length segments removed from their loops, loops flattened onto a
// line removed; CGAL's exact predicates on the rounded coordinates (Epick).
#include "mesher/surface/rounding_repair.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <limits>
#include <unordered_map>
#include <vector>

namespace cartwheel::surface_detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

Point to_point(const Vec2& v) { return Point(v.x(), v.y()); }

/// One loop as the start point of each segment, in order.
struct LoopPoint {
    Vec2 point;
    bool rounded;
    std::int32_t component; ///< of the segment starting here
};

double snap_distance(const Vec2& a, const Vec2& b) { return (a - b).cwiseAbs().maxCoeff(); }

bool below_round_off(const LoopPoint& a, const LoopPoint& b, bool snap) {
    const double d = snap_distance(a.point, b.point);
    if (d == 0.0) return true;
    if (!snap || (!a.rounded && !b.rounded)) return false;
    const double scale = std::max(a.point.cwiseAbs().maxCoeff(), b.point.cwiseAbs().maxCoeff());
    return d <= snap_ulps * std::numeric_limits<double>::epsilon() * scale;
}

} // namespace

template <>
RoundingRepair repair_rounding<2>(Surface<2>& surface, std::vector<char>& rounded, bool snap) {
    RoundingRepair r;
    const auto is_rounded = [&](std::int32_t v) {
        return static_cast<std::size_t>(v) < rounded.size() && rounded[v] != 0;
    };
    // Loops (each vertex starts exactly one segment in the union's output).
    std::unordered_map<std::int32_t, std::int32_t> starting; // vertex -> segment
    for (std::size_t f = 0; f < surface.facets.size(); ++f)
        starting[surface.facets[f][0]] = static_cast<std::int32_t>(f);
    std::vector<char> seen(surface.facets.size(), 0);
    std::vector<std::vector<LoopPoint>> loops;
    bool any = false;
    for (std::size_t f0 = 0; f0 < surface.facets.size(); ++f0) {
        if (seen[f0]) continue;
        std::vector<LoopPoint> loop;
        auto f = static_cast<std::int32_t>(f0);
        while (!seen[f]) {
            seen[f] = 1;
            const std::int32_t v = surface.facets[f][0];
            loop.push_back({surface.vertices[v], is_rounded(v), surface.facet_component[f]});
            const auto next = starting.find(surface.facets[f][1]);
            if (next == starting.end()) return r; // not a closed loop: left to check_surface
            f = next->second;
        }
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const LoopPoint& a = loop[k];
            const LoopPoint& b = loop[(k + 1) % loop.size()];
            if (a.point == b.point) ++r.degenerate;
            any = any || below_round_off(a, b, snap);
        }
        loops.push_back(std::move(loop));
    }
    // A loop whose points all lie on one line is flat.
    const auto flat = [](const std::vector<LoopPoint>& loop) {
        const Point a = to_point(loop.front().point);
        Point b = a;
        for (const LoopPoint& lp : loop) {
            const Point p = to_point(lp.point);
            if (b == a && p != a) b = p;
            if (b != a && !CGAL::collinear(a, b, p)) return false;
        }
        return true;
    };
    for (const auto& loop : loops) any = any || flat(loop);
    if (!any) return r;

    Surface<2> out;
    out.components = surface.components;
    std::vector<char> out_rounded;
    for (auto& loop : loops) {
        // Merge the ends of every segment below round-off: the start goes (keeping an input
        // point if either end is one), the merged point starts the next segment.
        for (std::size_t k = 0; loop.size() > 1 && k < loop.size();) {
            const std::size_t next = (k + 1) % loop.size();
            if (!below_round_off(loop[k], loop[next], snap)) {
                ++k;
                continue;
            }
            const double moved = snap_distance(loop[k].point, loop[next].point);
            if (moved == 0.0) {
                ++r.collapses;
            } else {
                ++r.snaps;
                r.largest_snap = std::max(r.largest_snap, moved);
            }
            if (loop[next].rounded && !loop[k].rounded) loop[next].point = loop[k].point;
            loop[next].rounded = loop[next].rounded && loop[k].rounded;
            loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(k));
        }
        if (flat(loop)) {
            ++r.loops_removed;
            continue;
        }
        const auto first = static_cast<std::int32_t>(out.vertices.size());
        for (const LoopPoint& lp : loop) {
            out.vertices.push_back(lp.point);
            out_rounded.push_back(lp.rounded ? 1 : 0);
            const auto a = static_cast<std::int32_t>(out.vertices.size()) - 1;
            out.facets.push_back({a, a + 1});
            out.facet_component.push_back(lp.component);
        }
        out.facets.back()[1] = first;
    }
    surface = std::move(out);
    rounded = std::move(out_rounded);
    return r;
}

} // namespace cartwheel::surface_detail
