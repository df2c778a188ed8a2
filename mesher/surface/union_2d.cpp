// The 2D half of surface_union: CGAL's regularised Boolean set operations (Polygon_set_2)
// with an exact-construction kernel, so intersection points are exact until the output is
// rounded to double.
//
// Components: CGAL's Boolean operations carry no data on the curves (Arr_curve_data_traits_2
// lacks the directional operations Polygon_set_2 needs), so each output edge is traced back
// to the input segment that contains it: the union's boundary is made of pieces of the input
// boundaries, traversed in the same direction (body on the left). The lookup is exact
// (collinearity and order along the line in the exact kernel), candidates found by box
// intersection; an output edge spanning several collinear input segments is split at their
// end points, so every output segment lies on exactly one input segment.
#include "mesher/surface/union_boolean.hpp"

#include "common/core/error.hpp"
#include "mesher/surface/fp_environment.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace cartwheel::surface_detail {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::int32_t>;

Point to_point(const Vec2& v) { return Point(v.x(), v.y()); }

/// The loop of shell `sh` as a polygon, in the direction of its segments (counter-clockwise
/// for an outward-oriented shell). Every vertex of a valid shell starts exactly one segment.
Polygon shell_polygon(const Surface<2>& s, const std::vector<std::int32_t>& facets) {
    std::map<std::int32_t, std::int32_t> starting;
    for (std::int32_t f : facets) starting[s.facets[f][0]] = f;
    Polygon polygon;
    std::int32_t f = facets.front();
    for (std::size_t k = 0; k < facets.size(); ++k) {
        polygon.push_back(to_point(s.vertices[s.facets[f][0]]));
        const auto next = starting.find(s.facets[f][1]);
        if (next == starting.end())
            throw InputError(fmt::format("surface union: segment {} ends where no segment starts "
                                         "(open loop); run check_surface first",
                                         f + 1));
        f = next->second;
    }
    if (f != facets.front())
        throw InputError("surface union: a shell is not one simple loop; run check_surface first");
    return polygon;
}

Box segment_box(const Point& a, const Point& b, std::int32_t info) {
    const CGAL::Bbox_2 box = a.bbox() + b.bbox();
    double lo[2] = {box.xmin(), box.ymin()};
    double hi[2] = {box.xmax(), box.ymax()};
    return Box(lo, hi, info);
}

/// Input segment `f` contains the output piece (p, q) and runs the same way.
bool contains(const Point& a, const Point& b, const Point& p, const Point& q) {
    return CGAL::collinear(a, b, p) && CGAL::collinear(a, b, q) &&
           CGAL::collinear_are_ordered_along_line(a, p, b) &&
           CGAL::collinear_are_ordered_along_line(a, q, b) &&
           CGAL::compare_xy(a, b) == CGAL::compare_xy(p, q);
}

} // namespace

template <> struct ShellBoolean<2>::Impl {
    const Surface<2>& surface;
    const ShellSet<2>& shells;
    std::map<std::int32_t, Polygon> polygons;

    const Polygon& polygon_of(std::int32_t sh) {
        auto it = polygons.find(sh);
        if (it == polygons.end())
            it = polygons.emplace(sh, shell_polygon(surface, shells.shell_facets[sh])).first;
        return it->second;
    }
};

template <> ShellBoolean<2>::ShellBoolean(const Surface<2>& surface, const ShellSet<2>& shells)
    : m_impl(new Impl{surface, shells, {}}) {}
template <> ShellBoolean<2>::~ShellBoolean() = default;

template <> bool ShellBoolean<2>::overlap(std::int32_t a, std::int32_t b) {
    ScopedLibraryFpEnv fp(Denormals::keep);
    const Polygon& pa = m_impl->polygon_of(a);
    const Polygon& pb = m_impl->polygon_of(b);
    if (CGAL::do_intersect(pa, pb)) return true; // the interiors overlap (regularised test)
    // Boundaries that touch (a shared segment or point) count too, as in 3D: the union then
    // joins loops that share a segment, and splits a loop that touches itself at a point.
    const std::vector<Kernel::Segment_2> ea(pa.edges_begin(), pa.edges_end());
    const std::vector<Kernel::Segment_2> eb(pb.edges_begin(), pb.edges_end());
    const auto boxes = [](const std::vector<Kernel::Segment_2>& edges) {
        std::vector<Box> out;
        for (std::size_t i = 0; i < edges.size(); ++i)
            out.push_back(
                segment_box(edges[i].source(), edges[i].target(), static_cast<std::int32_t>(i)));
        return out;
    };
    std::vector<Box> boxes_a = boxes(ea), boxes_b = boxes(eb);
    bool touch = false;
    CGAL::box_intersection_d(boxes_a.begin(), boxes_a.end(), boxes_b.begin(), boxes_b.end(),
                             [&](const Box& x, const Box& y) {
                                 touch = touch ||
                                         CGAL::do_intersect(ea[static_cast<std::size_t>(x.info())],
                                                            eb[static_cast<std::size_t>(y.info())]);
                             });
    return touch;
}

template <>
MergedShells<2> ShellBoolean<2>::unite(const std::vector<std::vector<std::int32_t>>& batches) {
    ScopedLibraryFpEnv fp(Denormals::keep);
    const Surface<2>& s = m_impl->surface;
    PolygonSet set;
    std::vector<std::int32_t> input; // the input segments of the group, increasing
    for (const auto& batch : batches)
        for (std::int32_t sh : batch) {
            set.join(m_impl->polygon_of(sh));
            const auto& f = m_impl->shells.shell_facets[sh];
            input.insert(input.end(), f.begin(), f.end());
        }
    std::sort(input.begin(), input.end());
    std::vector<PolygonWithHoles> pieces;
    set.polygons_with_holes(std::back_inserter(pieces));

    // Output loops (outer boundaries counter-clockwise, holes clockwise: body on the left).
    std::vector<std::vector<Point>> loops;
    for (const PolygonWithHoles& piece : pieces) {
        if (piece.is_unbounded()) throw std::logic_error("surface union: unbounded union");
        loops.emplace_back(piece.outer_boundary().vertices_begin(),
                           piece.outer_boundary().vertices_end());
        for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole)
            loops.emplace_back(hole->vertices_begin(), hole->vertices_end());
    }

    // Candidate input segments of every output edge, by box intersection.
    std::vector<Box> input_boxes, output_boxes;
    for (std::size_t i = 0; i < input.size(); ++i) {
        const auto& f = s.facets[input[i]];
        input_boxes.push_back(segment_box(to_point(s.vertices[f[0]]), to_point(s.vertices[f[1]]),
                                          static_cast<std::int32_t>(i)));
    }
    std::vector<std::pair<std::size_t, std::size_t>> edge_ref; // (loop, vertex)
    for (std::size_t l = 0; l < loops.size(); ++l)
        for (std::size_t k = 0; k < loops[l].size(); ++k) {
            output_boxes.push_back(segment_box(loops[l][k], loops[l][(k + 1) % loops[l].size()],
                                               static_cast<std::int32_t>(edge_ref.size())));
            edge_ref.emplace_back(l, k);
        }
    std::vector<std::vector<std::int32_t>> candidates(edge_ref.size());
    CGAL::box_intersection_d(output_boxes.begin(), output_boxes.end(), input_boxes.begin(),
                             input_boxes.end(), [&](const Box& out, const Box& in) {
                                 candidates[static_cast<std::size_t>(out.info())].push_back(
                                     in.info());
                             });

    std::set<std::pair<double, double>> input_points;
    for (std::int32_t f : input)
        for (std::int32_t v : s.facets[f])
            input_points.emplace(s.vertices[v].x(), s.vertices[v].y());

    MergedShells<2> merged;
    merged.surface.components = s.components;
    std::size_t e = 0;
    for (const auto& loop : loops) {
        const auto first = static_cast<std::int32_t>(merged.surface.vertices.size());
        const auto add_vertex = [&](const Point& p) {
            const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
            const bool rounded = input_points.find({x, y}) == input_points.end();
            merged.rounded.push_back(rounded ? 1 : 0);
            if (rounded) ++merged.new_vertices;
            merged.surface.vertices.emplace_back(x, y);
        };
        for (std::size_t k = 0; k < loop.size(); ++k, ++e) {
            const Point& p = loop[k];
            const Point& q = loop[(k + 1) % loop.size()];
            auto& cand = candidates[e];
            std::sort(cand.begin(), cand.end());
            // Split points: ends of collinear input segments strictly inside (p, q).
            std::vector<Point> cuts{p};
            for (std::int32_t c : cand) {
                const auto& f = s.facets[input[static_cast<std::size_t>(c)]];
                for (std::int32_t v : f) {
                    const Point r = to_point(s.vertices[v]);
                    if (r != p && r != q && CGAL::collinear(p, q, r) &&
                        CGAL::collinear_are_ordered_along_line(p, r, q))
                        cuts.push_back(r);
                }
            }
            std::sort(cuts.begin() + 1, cuts.end(), [&](const Point& a, const Point& b) {
                return CGAL::has_smaller_distance_to_point(p, a, b);
            });
            cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
            cuts.push_back(q);
            for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
                std::int32_t owner = -1;
                for (std::int32_t c : cand) {
                    const auto& f = s.facets[input[static_cast<std::size_t>(c)]];
                    if (contains(to_point(s.vertices[f[0]]), to_point(s.vertices[f[1]]), cuts[j],
                                 cuts[j + 1])) {
                        owner = input[static_cast<std::size_t>(c)];
                        break;
                    }
                }
                if (owner < 0)
                    throw std::logic_error(
                        "surface union: an output edge lies on no input segment");
                add_vertex(cuts[j]);
                const auto a = static_cast<std::int32_t>(merged.surface.vertices.size()) - 1;
                merged.surface.facets.push_back({a, a + 1});
                merged.surface.facet_component.push_back(s.facet_component[owner]);
            }
        }
        merged.surface.facets.back()[1] = first; // close the loop
    }
    // A loop that touches itself, or two loops that touch, at a point (shells touching at a
    // corner) visit it twice: two vertices at one point, each joining the two segments that
    // bound one fluid wedge there (CGAL traces the boundary of each face of the arrangement).
    std::vector<Vec2> sorted = merged.surface.vertices;
    std::sort(sorted.begin(), sorted.end(), [](const Vec2& a, const Vec2& b) {
        return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
    });
    for (std::size_t i = 0; i + 1 < sorted.size(); ++i)
        if (sorted[i] == sorted[i + 1]) ++merged.contact_vertices;
    merged.manifold = merged.contact_vertices == 0;
    return merged;
}

} // namespace cartwheel::surface_detail
