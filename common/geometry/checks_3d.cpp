// The 3D geometric predicates of check_surface: CGAL exact collinearity and Polygon Mesh
// Processing's self-intersection test on a Surface_mesh per group of shells.
#include "common/geometry/detail/facet_geometry.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

namespace cartwheel::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using FaceIndex = Mesh::Face_index;

Point to_point(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }

/// Index (0..2) of `vertex` in `facet`.
int corner_of(const Triangulation::Facet& facet, std::int32_t vertex) {
    for (int k = 0; k < 3; ++k)
        if (facet[static_cast<std::size_t>(k)] == vertex) return k;
    throw std::logic_error("corner_of: vertex not in facet");
}

/// A Surface_mesh of `facets`. A surface vertex may be pinched (two fans of triangles that
/// touch only at it): Surface_mesh cannot hold that, so each fan gets its own mesh vertex.
/// Fans are the classes of triangle corners joined across the shared edges. The touching of
/// the fans at the pinch point is then seen by the self-intersection test, as it should be.
Mesh build_mesh(const Triangulation& surface, const SideAdjacency& adjacency,
                const std::vector<std::int32_t>& facets, std::vector<std::int32_t>& local,
                std::vector<std::int32_t>& face_facet) {
    for (std::size_t i = 0; i < facets.size(); ++i) local[facets[i]] = static_cast<std::int32_t>(i);
    DisjointSets corners(3 * facets.size());
    for (std::size_t i = 0; i < facets.size(); ++i) {
        const auto& f = surface.facets[facets[i]];
        for (int k = 0; k < 3; ++k) {
            const auto run =
                adjacency.run(adjacency.side_run[3 * static_cast<std::size_t>(facets[i]) +
                                                 static_cast<std::size_t>(k)]);
            for (const SideUse& use : run) {
                if (use.facet == facets[i]) continue;
                const auto& g = surface.facets[use.facet];
                const std::int32_t j = local[use.facet];
                for (int e = 0; e < 2; ++e) {
                    const std::int32_t vertex = f[static_cast<std::size_t>((k + e) % 3)];
                    corners.unite(static_cast<std::int32_t>(3 * i) + (k + e) % 3,
                                  3 * j + corner_of(g, vertex));
                }
            }
        }
    }
    Mesh mesh;
    std::vector<Mesh::Vertex_index> corner_vertex(3 * facets.size());
    std::vector<std::int32_t> root_vertex(3 * facets.size(), -1);
    for (std::size_t c = 0; c < 3 * facets.size(); ++c) {
        const std::int32_t root = corners.find(static_cast<std::int32_t>(c));
        if (root_vertex[root] < 0) {
            const auto& f = surface.facets[facets[c / 3]];
            const Mesh::Vertex_index v = mesh.add_vertex(to_point(surface.vertices[f[c % 3]]));
            root_vertex[root] = static_cast<std::int32_t>(v);
        }
        corner_vertex[c] = Mesh::Vertex_index(static_cast<Mesh::size_type>(root_vertex[root]));
    }
    // Surface_mesh::add_face can refuse a face whose neighbourhood is not yet linked up
    // (depending on the order of insertion); such faces are retried after the others.
    std::vector<std::size_t> pending(facets.size());
    for (std::size_t i = 0; i < facets.size(); ++i) pending[i] = i;
    while (!pending.empty()) {
        std::vector<std::size_t> refused;
        for (std::size_t i : pending) {
            const FaceIndex face = mesh.add_face(corner_vertex[3 * i], corner_vertex[3 * i + 1],
                                                 corner_vertex[3 * i + 2]);
            if (face == Mesh::null_face())
                refused.push_back(i);
            else
                face_facet.push_back(facets[i]);
        }
        if (refused.size() == pending.size())
            throw std::logic_error(fmt::format(
                "intersecting_pairs: {} triangles (first: {}) cannot form a Surface_mesh",
                refused.size(), facets[refused.front()] + 1));
        pending = std::move(refused);
    }
    for (std::int32_t f : facets) local[f] = -1;
    return mesh;
}

} // namespace

template <> bool has_zero_measure<3>(const Surface<3>& surface, std::int32_t facet) {
    const auto& f = surface.facets[facet];
    return CGAL::collinear(to_point(surface.vertices[f[0]]), to_point(surface.vertices[f[1]]),
                           to_point(surface.vertices[f[2]]));
}

template <>
bool touch_only_at_coincident_vertices<3>(const Surface<3>& surface, const FacetPair& pair) {
    const auto& f = surface.facets[pair.first];
    const auto& g = surface.facets[pair.second];
    // The corners of g at the coordinates of a corner of f.
    std::array<int, 3> match{-1, -1, -1};
    int shared = 0;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
            if (surface.vertices[g[static_cast<std::size_t>(j)]] ==
                surface.vertices[f[static_cast<std::size_t>(i)]]) {
                match[static_cast<std::size_t>(j)] = i;
                ++shared;
                break;
            }
    if (shared == 0 || shared == 3) return false;
    // The two triangles with those corners made one: CGAL's test then allows exactly the
    // shared vertex or edge.
    Mesh mesh;
    std::array<Mesh::Vertex_index, 3> fv, gv;
    for (std::size_t i = 0; i < 3; ++i) fv[i] = mesh.add_vertex(to_point(surface.vertices[f[i]]));
    for (std::size_t j = 0; j < 3; ++j)
        gv[j] = match[j] >= 0 ? fv[static_cast<std::size_t>(match[j])]
                              : mesh.add_vertex(to_point(surface.vertices[g[j]]));
    mesh.add_face(fv[0], fv[1], fv[2]);
    // A shared edge traversed the same way by both: the test does not depend on orientation.
    if (mesh.add_face(gv[0], gv[1], gv[2]) == Mesh::null_face() &&
        mesh.add_face(gv[0], gv[2], gv[1]) == Mesh::null_face())
        return false;
    return !CGAL::Polygon_mesh_processing::does_self_intersect(mesh);
}

template <>
std::vector<FacetPair> intersecting_pairs<3>(const Surface<3>& surface,
                                             const SideAdjacency& adjacency,
                                             const std::vector<std::vector<std::int32_t>>& groups) {
    std::vector<FacetPair> pairs;
    std::vector<std::int32_t> local(surface.facets.size(), -1);
    for (const auto& facets : groups) {
        std::vector<std::int32_t> face_facet;
        const Mesh mesh = build_mesh(surface, adjacency, facets, local, face_facet);
        std::vector<std::pair<FaceIndex, FaceIndex>> found;
        CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(found));
        for (const auto& [a, b] : found) {
            const std::int32_t fa = face_facet[static_cast<std::size_t>(a)];
            const std::int32_t fb = face_facet[static_cast<std::size_t>(b)];
            if (fa != fb) pairs.emplace_back(std::min(fa, fb), std::max(fa, fb));
        }
    }
    return pairs;
}

} // namespace cartwheel::detail
