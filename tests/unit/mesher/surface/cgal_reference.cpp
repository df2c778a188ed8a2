#include "tests/unit/mesher/surface/cgal_reference.hpp"

#include "tests/support/fpe.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <map>
#include <stdexcept>
#include <vector>

namespace cartwheel::test {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

Mesh to_mesh(const Triangulation& s) {
    // Only the vertices the facets use (the tests pass surfaces with some facets removed).
    std::vector<K::Point_3> points;
    std::map<std::int32_t, std::size_t> index;
    std::vector<std::vector<std::size_t>> polygons;
    for (const auto& f : s.facets) {
        std::vector<std::size_t> polygon;
        for (std::int32_t v : f) {
            auto [it, added] = index.emplace(v, points.size());
            if (added) points.emplace_back(s.vertices[v].x(), s.vertices[v].y(), s.vertices[v].z());
            polygon.push_back(it->second);
        }
        polygons.push_back(polygon);
    }
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    return mesh;
}

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

CGAL::Polygon_2<EK> to_polygon(const Polyline& s) {
    // One loop: follow the segments from the first.
    std::map<std::int32_t, std::int32_t> starting;
    for (std::size_t f = 0; f < s.facets.size(); ++f)
        starting[s.facets[f][0]] = static_cast<std::int32_t>(f);
    CGAL::Polygon_2<EK> polygon;
    std::int32_t f = 0;
    for (std::size_t k = 0; k < s.facets.size(); ++k) {
        polygon.push_back(
            EK::Point_2(s.vertices[s.facets[f][0]].x(), s.vertices[s.facets[f][0]].y()));
        f = starting.at(s.facets[f][1]);
    }
    if (f != 0) throw std::logic_error("to_polygon: more than one loop");
    return polygon;
}

} // namespace

double intersection_volume(const Triangulation& a, const Triangulation& b) {
    FpeTrapsOff traps_off;
    Mesh ma = to_mesh(a), mb = to_mesh(b), out;
    if (!PMP::corefine_and_compute_intersection(ma, mb, out))
        throw std::runtime_error("intersection_volume: non-manifold intersection");
    if (out.number_of_faces() == 0) return 0.0;
    return PMP::volume(out);
}

double intersection_area(const Polyline& a, const Polyline& b) {
    FpeTrapsOff traps_off;
    CGAL::Polygon_set_2<EK> set(to_polygon(a));
    set.intersection(to_polygon(b));
    std::vector<CGAL::Polygon_with_holes_2<EK>> pieces;
    set.polygons_with_holes(std::back_inserter(pieces));
    EK::FT area = 0;
    for (const auto& piece : pieces) {
        area += piece.outer_boundary().area();
        for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) area += h->area();
    }
    return CGAL::to_double(area);
}

struct ExactSide3::Impl {
    Mesh mesh;
    std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
};

ExactSide3::ExactSide3(const Triangulation& surface) : m_impl(std::make_unique<Impl>()) {
    FpeTrapsOff traps_off;
    m_impl->mesh = to_mesh(surface);
    m_impl->side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, K>>(m_impl->mesh);
}
ExactSide3::~ExactSide3() = default;

int ExactSide3::side(const Vec3& p) const {
    FpeTrapsOff traps_off;
    const CGAL::Bounded_side s = (*m_impl->side)(K::Point_3(p.x(), p.y(), p.z()));
    return s == CGAL::ON_BOUNDED_SIDE ? 1 : s == CGAL::ON_BOUNDARY ? 0 : -1;
}

int exact_side_2(const Polyline& surface, const Vec2& p) {
    FpeTrapsOff traps_off;
    int result = -1;
    const K::Point_2 q(p.x(), p.y());
    for (std::size_t f = 0; f < surface.facets.size(); ++f) {
        const Vec2& a = surface.vertices[surface.facets[f][0]];
        const Vec2& b = surface.vertices[surface.facets[f][1]];
        const K::Point_2 pa(a.x(), a.y()), pb(b.x(), b.y());
        if (CGAL::collinear(pa, pb, q) && CGAL::collinear_are_ordered_along_line(pa, q, pb))
            return 0;
    }
    // Crossing parity per component-free loop set: the union of loops by even-odd over all
    // loops is only right for non-overlapping loops, so test each loop on its own.
    std::map<std::int32_t, std::int32_t> starting;
    for (std::size_t f = 0; f < surface.facets.size(); ++f)
        starting[surface.facets[f][0]] = static_cast<std::int32_t>(f);
    std::vector<bool> seen(surface.facets.size(), false);
    for (std::size_t f0 = 0; f0 < surface.facets.size(); ++f0) {
        if (seen[f0]) continue;
        std::vector<K::Point_2> loop;
        auto f = static_cast<std::int32_t>(f0);
        while (!seen[static_cast<std::size_t>(f)]) {
            seen[static_cast<std::size_t>(f)] = true;
            const Vec2& a = surface.vertices[surface.facets[f][0]];
            loop.emplace_back(a.x(), a.y());
            f = starting.at(surface.facets[f][1]);
        }
        if (CGAL::bounded_side_2(loop.begin(), loop.end(), q, K()) == CGAL::ON_BOUNDED_SIDE)
            result = 1;
    }
    return result;
}

} // namespace cartwheel::test
