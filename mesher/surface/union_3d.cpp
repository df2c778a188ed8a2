// The 3D half of surface_union: CGAL Polygon Mesh Processing corefinement on Surface_mesh.
//
// Kernel: Epick points in the meshes. Corefinement then computes the intersection points
// with an exact kernel and retriangulates the split faces with exact predicates on those
// exact points (Surface_intersection_visitor_for_corefinement: "predicates on constructions
// needed"), so the topology of the result is exact; only the final coordinates of the new
// vertices are rounded to double when they are stored. union.cpp re-checks the result.
//
// Components: a face property "f:component" on every mesh, maintained through the
// corefinement visitor (split faces give their index to their sub-faces; faces copied from
// the second operand into the output take theirs), so no geometric search is involved.
#include "mesher/surface/union_boolean.hpp"

#include "common/core/error.hpp"
#include "mesher/surface/fp_environment.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_set>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace cartwheel::surface_detail {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using FaceIndex = Mesh::Face_index;
using ComponentMap = Mesh::Property_map<FaceIndex, std::int32_t>;

constexpr const char* component_property = "f:component";

ComponentMap component_map(const Mesh& mesh) {
    auto map = mesh.property_map<FaceIndex, std::int32_t>(component_property);
    if (!map.second) throw std::logic_error("surface union: mesh without a component map");
    return map.first;
}

/// Appends the facets of `shells` to `mesh` (vertices per shell, so shells that share a
/// vertex index stay separate), with their component indices.
void add_shells(Mesh& mesh, const Surface<3>& s, const ShellSet<3>& shells,
                const std::vector<std::int32_t>& shell_list) {
    ComponentMap comp =
        mesh.add_property_map<FaceIndex, std::int32_t>(component_property, -1).first;
    for (std::int32_t sh : shell_list) {
        std::map<std::int32_t, Mesh::Vertex_index> vertex;
        for (std::int32_t f : shells.shell_facets[sh])
            for (std::int32_t v : s.facets[f])
                if (vertex.find(v) == vertex.end()) {
                    const Vec3& p = s.vertices[v];
                    vertex[v] = mesh.add_vertex(Point(p.x(), p.y(), p.z()));
                }
        // Surface_mesh::add_face refuses a face whose neighbourhood is not linked up yet
        // (depends on the insertion order): refused faces are retried after the others.
        std::vector<std::int32_t> pending = shells.shell_facets[sh];
        while (!pending.empty()) {
            std::vector<std::int32_t> refused;
            for (std::int32_t f : pending) {
                const auto& t = s.facets[f];
                const FaceIndex face = mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]);
                if (face == Mesh::null_face())
                    refused.push_back(f);
                else
                    comp[face] = s.facet_component[f];
            }
            if (refused.size() == pending.size())
                throw InputError(fmt::format(
                    "surface union: shell {} is not a closed manifold surface (triangle {} "
                    "cannot be linked); run check_surface first",
                    sh + 1, refused.front() + 1));
            pending = std::move(refused);
        }
    }
}

/// Keeps the component index of every face through corefinement. CGAL copies visitors, so
/// the only state (the component of the face being split) lives behind a pointer.
struct ComponentVisitor : PMP::Corefinement::Default_visitor<Mesh> {
    std::int32_t* splitting = nullptr;

    void before_subface_creations(FaceIndex f_split, Mesh& tm) {
        *splitting = component_map(tm)[f_split];
    }
    void after_subface_created(FaceIndex f_new, Mesh& tm) { component_map(tm)[f_new] = *splitting; }
    void after_face_copy(FaceIndex f_old, const Mesh& tm_old, FaceIndex f_new, Mesh& tm_new) {
        component_map(tm_new)[f_new] = component_map(tm_old)[f_old];
    }
};

struct PointHash {
    std::size_t operator()(const Point& p) const {
        const std::hash<double> h;
        return h(p.x()) ^ (h(p.y()) * 3) ^ (h(p.z()) * 7);
    }
};

/// Puts the union in an order that depends on its geometry only: vertices sorted by their
/// coordinates (ties, coincident vertices that rounding made, by the sorted coordinates of
/// their neighbours), each facet turned (cyclically: orientation kept) to start at its
/// lowest vertex, facets sorted by their vertices and component. CGAL emits the corefined
/// union in an order that depends on heap addresses (its box intersection breaks ties by the
/// boxes' addresses), so without this the same input could mesh differently from one build or
/// run to the next, and the rounding repair, which works in facet order, could succeed or not.
void canonical_order(MergedShells<3>& merged) {
    Surface<3>& s = merged.surface;
    const std::size_t n = s.vertices.size();
    const auto less_point = [](const Vec3& a, const Vec3& b) {
        if (a.x() != b.x()) return a.x() < b.x();
        if (a.y() != b.y()) return a.y() < b.y();
        return a.z() < b.z();
    };
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
        if (less_point(s.vertices[a], s.vertices[b])) return true;
        if (less_point(s.vertices[b], s.vertices[a])) return false;
        return merged.rounded[a] < merged.rounded[b];
    });
    // Runs of coincident vertices (rare: rounding onto one point) ordered by their neighbours.
    std::vector<std::vector<std::int32_t>> vertex_facets;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        if (s.vertices[order[i]] != s.vertices[order[i + 1]]) continue;
        if (vertex_facets.empty()) {
            vertex_facets.resize(n);
            for (std::size_t f = 0; f < s.facets.size(); ++f)
                for (std::int32_t v : s.facets[f])
                    vertex_facets[v].push_back(static_cast<std::int32_t>(f));
        }
        std::size_t j = i + 1;
        while (j + 1 < n && s.vertices[order[j + 1]] == s.vertices[order[i]]) ++j;
        std::vector<std::pair<std::vector<std::array<double, 3>>, std::int32_t>> keyed;
        for (std::size_t k = i; k <= j; ++k) {
            std::vector<std::array<double, 3>> key;
            for (std::int32_t f : vertex_facets[order[k]])
                for (std::int32_t w : s.facets[f])
                    if (w != order[k])
                        key.push_back({s.vertices[w].x(), s.vertices[w].y(), s.vertices[w].z()});
            std::sort(key.begin(), key.end());
            keyed.emplace_back(std::move(key), order[k]);
        }
        std::stable_sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
            if (merged.rounded[a.second] != merged.rounded[b.second])
                return merged.rounded[a.second] < merged.rounded[b.second];
            return a.first < b.first;
        });
        for (std::size_t k = i; k <= j; ++k) order[k] = keyed[k - i].second;
        i = j;
    }
    std::vector<std::int32_t> index(n);
    Surface<3> sorted;
    sorted.components = s.components;
    sorted.vertices.reserve(n);
    std::vector<char> rounded(n);
    for (std::size_t k = 0; k < n; ++k) {
        index[order[k]] = static_cast<std::int32_t>(k);
        sorted.vertices.push_back(s.vertices[order[k]]);
        rounded[k] = merged.rounded[order[k]];
    }
    std::vector<std::pair<Surface<3>::Facet, std::int32_t>> facets;
    facets.reserve(s.facets.size());
    for (std::size_t f = 0; f < s.facets.size(); ++f) {
        Surface<3>::Facet t = s.facets[f];
        for (auto& v : t) v = index[v];
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        facets.emplace_back(t, s.facet_component[f]);
    }
    std::sort(facets.begin(), facets.end());
    for (const auto& [t, c] : facets) {
        sorted.facets.push_back(t);
        sorted.facet_component.push_back(c);
    }
    s = std::move(sorted);
    merged.rounded = std::move(rounded);
}

} // namespace

template <> struct ShellBoolean<3>::Impl {
    const Surface<3>& surface;
    const ShellSet<3>& shells;
    std::map<std::int32_t, Mesh> single; ///< one mesh per shell, built for overlap tests

    const Mesh& mesh_of(std::int32_t sh) {
        auto it = single.find(sh);
        if (it == single.end()) {
            it = single.emplace(sh, Mesh()).first;
            add_shells(it->second, surface, shells, {sh});
        }
        return it->second;
    }
};

template <> ShellBoolean<3>::ShellBoolean(const Surface<3>& surface, const ShellSet<3>& shells)
    : m_impl(new Impl{surface, shells, {}}) {}
template <> ShellBoolean<3>::~ShellBoolean() = default;

template <> bool ShellBoolean<3>::overlap(std::int32_t a, std::int32_t b) {
    ScopedLibraryFpEnv fp(Denormals::keep);
    const Mesh& ma = m_impl->mesh_of(a);
    const Mesh& mb = m_impl->mesh_of(b);
    // Surfaces meeting (touching counts) or one volume inside the other.
    return PMP::do_intersect(ma, mb, CGAL::parameters::do_overlap_test_of_bounded_sides(true),
                             CGAL::parameters::do_overlap_test_of_bounded_sides(true));
}

template <>
MergedShells<3> ShellBoolean<3>::unite(const std::vector<std::vector<std::int32_t>>& batches) {
    ScopedLibraryFpEnv fp(Denormals::keep);
    const Surface<3>& s = m_impl->surface;
    MergedShells<3> merged;
    Mesh result;
    add_shells(result, s, m_impl->shells, batches.front());
    m_impl->single.clear(); // the overlap tests are over: free their meshes
    std::int32_t splitting = -1;
    ComponentVisitor visitor;
    visitor.splitting = &splitting;
    for (std::size_t k = 1; k < batches.size(); ++k) {
        Mesh operand;
        add_shells(operand, s, m_impl->shells, batches[k]);
        try {
            merged.manifold = PMP::corefine_and_compute_union(
                result, operand, result,
                CGAL::parameters::visitor(visitor).throw_on_self_intersection(true),
                CGAL::parameters::default_values(), CGAL::parameters::default_values());
        } catch (const PMP::Corefinement::Self_intersection_exception&) {
            throw InputError("surface union: CGAL found a self-intersecting shell near the "
                             "intersection curves; run check_surface first");
        }
        if (!merged.manifold) return merged;
    }

    // Back to a Surface: only vertices used by faces (removed elements are skipped).
    std::unordered_set<Point, PointHash> input_points;
    for (const auto& batch : batches)
        for (std::int32_t sh : batch)
            for (std::int32_t f : m_impl->shells.shell_facets[sh])
                for (std::int32_t v : s.facets[f]) {
                    const Vec3& p = s.vertices[v];
                    input_points.insert(Point(p.x(), p.y(), p.z()));
                }
    merged.surface.components = s.components;
    const ComponentMap comp = component_map(result);
    std::vector<std::int32_t> index(
        result.number_of_vertices() + result.number_of_removed_vertices(), -1);
    for (FaceIndex face : result.faces()) {
        Surface<3>::Facet facet{};
        std::size_t k = 0;
        for (Mesh::Vertex_index v : CGAL::vertices_around_face(result.halfedge(face), result)) {
            if (k == 3) throw std::logic_error("surface union: corefinement left a non-triangle");
            std::int32_t& i = index[static_cast<std::size_t>(v)];
            if (i < 0) {
                const Point& p = result.point(v);
                i = static_cast<std::int32_t>(merged.surface.vertices.size());
                merged.surface.vertices.emplace_back(p.x(), p.y(), p.z());
                const bool rounded = input_points.find(p) == input_points.end();
                merged.rounded.push_back(rounded ? 1 : 0);
                if (rounded) ++merged.new_vertices;
            }
            facet[k++] = i;
        }
        if (comp[face] < 0)
            throw std::logic_error("surface union: a face lost its component index");
        merged.surface.facets.push_back(facet);
        merged.surface.facet_component.push_back(comp[face]);
    }
    canonical_order(merged);
    return merged;
}

} // namespace cartwheel::surface_detail
