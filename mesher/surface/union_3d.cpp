// The 3D half of surface_union: CGAL Polygon Mesh Processing corefinement on Surface_mesh.
//
// Kernel: Epick points in the meshes. Corefinement then computes the intersection points
// with an exact kernel and retriangulates the split faces with exact predicates on those
// exact points (Surface_intersection_visitor_for_corefinement: "predicates on constructions
// needed"), so the topology of the result is exact; only the final coordinates of the new
// vertices are rounded to double when they are stored. union.cpp re-checks the result.
// Where CGAL finds the union not to be a manifold (shells touching along an edge), the union
// is built by exact classification instead (below, "Unions whose boundary is not a manifold").
//
// Components: a face property "f:component" on every mesh, maintained through the
// corefinement visitor (split faces give their index to their sub-faces; faces copied from
// the second operand into the output take theirs), so no geometric search is involved.
#include "mesher/surface/union_boolean.hpp"

#include "common/core/disjoint_sets.hpp"
#include "common/core/error.hpp"
#include "mesher/surface/fp_environment.hpp"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <type_traits>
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

/// The component map of a mesh of either kernel.
template <class M> using ComponentMapOf =
    typename M::template Property_map<typename M::Face_index, std::int32_t>;

template <class M> ComponentMapOf<M> component_map(const M& mesh) {
    auto map = mesh.template property_map<typename M::Face_index, std::int32_t>(component_property);
    if (!map.second) throw std::logic_error("surface union: mesh without a component map");
    return map.first;
}

/// Appends the facets of `shells` to `mesh` (vertices per shell, so shells that share a
/// vertex index stay separate), with their component indices.
template <class M> void add_shells(M& mesh, const Surface<3>& s, const ShellSet<3>& shells,
                                   const std::vector<std::int32_t>& shell_list) {
    using P = typename M::Point;
    using F = typename M::Face_index;
    ComponentMapOf<M> comp =
        mesh.template add_property_map<F, std::int32_t>(component_property, -1).first;
    for (std::int32_t sh : shell_list) {
        std::map<std::int32_t, typename M::Vertex_index> vertex;
        for (std::int32_t f : shells.shell_facets[sh])
            for (std::int32_t v : s.facets[f])
                if (vertex.find(v) == vertex.end()) {
                    const Vec3& p = s.vertices[v];
                    vertex[v] = mesh.add_vertex(P(p.x(), p.y(), p.z()));
                }
        // Surface_mesh::add_face refuses a face whose neighbourhood is not linked up yet
        // (depends on the insertion order): refused faces are retried after the others.
        std::vector<std::int32_t> pending = shells.shell_facets[sh];
        while (!pending.empty()) {
            std::vector<std::int32_t> refused;
            for (std::int32_t f : pending) {
                const auto& t = s.facets[f];
                const F face = mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]);
                if (face == M::null_face())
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
template <class M> struct ComponentVisitor : PMP::Corefinement::Default_visitor<M> {
    using F = typename M::Face_index;
    std::int32_t* splitting = nullptr;

    void before_subface_creations(F f_split, M& tm) { *splitting = component_map(tm)[f_split]; }
    void after_subface_created(F f_new, M& tm) { component_map(tm)[f_new] = *splitting; }
    void after_face_copy(F f_old, const M& tm_old, F f_new, M& tm_new) {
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

// ---------------------------------------------------------------------------------------------
// Unions whose boundary is not a manifold (shells touching along an edge or at a point).
//
// CGAL's union refuses to build them (a Surface_mesh cannot hold an edge with four faces), but
// the fluid region is well defined. The operands are corefined pairwise in the exact kernel
// (every intersection point kept exact), each face of an operand is classified exactly against
// every other operand (inside, outside, or on its boundary with the same or the opposite
// orientation), the faces outside all others are kept (of coincident faces of the same
// orientation, the first operand's; of opposite ones, none), and the kept faces are joined by
// their exact points. Around an edge with 2k > 2 faces the faces are sorted by angle (exact
// orientation tests) and each is paired with its neighbour across the fluid wedge on its
// outward side; every vertex is then split into one copy per fan of faces joined through those
// pairs. The result is a closed, oriented surface with two faces on every edge, whose copies
// of a contact edge or point each bound one fluid wedge: the cut cells (which join walls and
// face traces by vertex indices) keep the fluid on the two sides of a contact apart.

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = ExactKernel::Point_3;
using ExactMesh = CGAL::Surface_mesh<ExactPoint>;
using ExactFace = ExactMesh::Face_index;

/// The double nearest to the exact value `x` (ties: the lower one).
double nearest_double(const ExactKernel::FT& x) {
    const auto& e = CGAL::exact(x);
    const std::pair<double, double> range = CGAL::to_interval(e);
    if (range.first == range.second) return range.first;
    const double mid = range.first + 0.5 * (range.second - range.first);
    return e <= std::decay_t<decltype(e)>(mid) ? range.first : range.second;
}

bool is_double(const ExactKernel::FT& x) {
    const std::pair<double, double> range = CGAL::to_interval(CGAL::exact(x));
    return range.first == range.second;
}

struct ExactLess {
    bool operator()(const ExactPoint& a, const ExactPoint& b) const {
        return CGAL::compare_xyz(a, b) == CGAL::SMALLER;
    }
};

/// One face on an edge (a, b): `forward` if it runs from a to b; `third` its other vertex.
struct EdgeUse {
    std::int32_t face = 0;
    bool forward = false;
    std::int32_t third = 0;
};

/// Sorts the uses of edge (p, q) by the angle of their half-planes about the axis q - p
/// (counter-clockwise seen from q), from the first use's; throws if two share a half-plane.
void sort_about_edge(std::vector<EdgeUse>& uses, const ExactPoint& p, const ExactPoint& q,
                     const std::vector<ExactPoint>& points) {
    const ExactPoint r0 = points[uses.front().third];
    // 0: the reference half-plane, 1: (0, pi), 2: pi, 3: (pi, 2 pi).
    const auto quadrant = [&](const ExactPoint& r) {
        const CGAL::Orientation o = CGAL::orientation(p, q, r0, r);
        if (o == CGAL::POSITIVE) return 1;
        if (o == CGAL::NEGATIVE) return 3;
        return CGAL::coplanar_orientation(p, q, r0, r) == CGAL::POSITIVE ? 0 : 2;
    };
    const auto less = [&](const EdgeUse& u, const EdgeUse& v) {
        const ExactPoint& ru = points[u.third];
        const ExactPoint& rv = points[v.third];
        const int qu = quadrant(ru), qv = quadrant(rv);
        if (qu != qv) return qu < qv;
        return (qu == 1 || qu == 3) && CGAL::orientation(p, q, ru, rv) == CGAL::POSITIVE;
    };
    std::sort(uses.begin() + 1, uses.end(), less);
    for (std::size_t m = 0; m + 1 < uses.size(); ++m)
        if (!less(uses[m], uses[m + 1]))
            throw InputError("surface union: two faces of the united shells lie on one "
                             "half-plane of an edge (coincident faces left by the union)");
}

/// Joins the faces (exact points, oriented outward, closed) into a surface with two faces on
/// every edge, as in the comment above; reports the contacts it split.
MergedShells<3> split_contacts(const std::vector<ExactPoint>& points,
                               const std::vector<std::array<std::int32_t, 3>>& faces,
                               const std::vector<std::int32_t>& components,
                               const std::unordered_set<Point, PointHash>& input_points) {
    // Uses of every undirected edge, grouped by (lower, higher) vertex.
    std::vector<std::pair<std::pair<std::int32_t, std::int32_t>, EdgeUse>> uses;
    uses.reserve(3 * faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
        for (std::size_t k = 0; k < 3; ++k) {
            const std::int32_t a = faces[f][k], b = faces[f][(k + 1) % 3];
            const std::int32_t third = faces[f][(k + 2) % 3];
            uses.push_back({{std::min(a, b), std::max(a, b)},
                            EdgeUse{static_cast<std::int32_t>(f), a < b, third}});
        }
    std::sort(uses.begin(), uses.end(), [](const auto& x, const auto& y) {
        return x.first != y.first ? x.first < y.first : x.second.face < y.second.face;
    });
    DisjointSets corners(3 * faces.size());
    const auto corner = [&](std::int32_t f, std::int32_t v) {
        for (std::int32_t k = 0; k < 3; ++k)
            if (faces[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)] == v)
                return 3 * f + k;
        throw std::logic_error("surface union: vertex not in face");
    };
    MergedShells<3> merged;
    std::vector<EdgeUse> around;
    struct Pair {
        std::int32_t f, g, a, b; // f runs a -> b, g b -> a
    };
    std::vector<Pair> contact_pairs; // the pairs on edges of more than two faces
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        around.clear();
        while (j < uses.size() && uses[j].first == uses[i].first)
            around.push_back(uses[j++].second);
        const auto [a, b] = uses[i].first;
        i = j;
        std::size_t forward = 0;
        for (const EdgeUse& u : around) forward += u.forward ? 1 : 0;
        if (2 * forward != around.size())
            throw InputError("surface union: the united shells are not closed along the "
                             "intersection curves (an operand is not a closed surface)");
        if (around.size() > 2) {
            ++merged.contact_edges;
            sort_about_edge(around, points[a], points[b], points);
        }
        // A face running a -> b has the fluid on its side of increasing angle: its partner is
        // the next face, which must run b -> a.
        for (std::size_t m = 0; m < around.size(); ++m) {
            if (!around[m].forward) continue;
            const EdgeUse& partner = around[(m + 1) % around.size()];
            if (partner.forward)
                throw InputError("surface union: inconsistent orientation around an edge where "
                                 "shells touch");
            corners.unite(corner(around[m].face, a), corner(partner.face, a));
            corners.unite(corner(around[m].face, b), corner(partner.face, b));
            if (around.size() > 2) contact_pairs.push_back({around[m].face, partner.face, a, b});
        }
    }
    // One vertex per class of corners.
    const auto add_vertex = [&](const ExactPoint& p) {
        const bool exact = is_double(p.x()) && is_double(p.y()) && is_double(p.z());
        const Vec3 x(nearest_double(p.x()), nearest_double(p.y()), nearest_double(p.z()));
        merged.surface.vertices.push_back(x);
        const bool rounded =
            !exact || input_points.find(Point(x.x(), x.y(), x.z())) == input_points.end();
        merged.rounded.push_back(rounded ? 1 : 0);
        if (rounded) ++merged.new_vertices;
        return static_cast<std::int32_t>(merged.surface.vertices.size()) - 1;
    };
    std::vector<std::int32_t> vertex_of(3 * faces.size(), -1);
    std::vector<char> point_used(points.size(), 0);
    Surface<3>& out = merged.surface;
    out.facets.resize(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
        for (std::size_t k = 0; k < 3; ++k) {
            const auto root =
                static_cast<std::size_t>(corners.find(static_cast<std::int32_t>(3 * f + k)));
            if (vertex_of[root] < 0) {
                const auto p = static_cast<std::size_t>(faces[f][k]);
                if (point_used[p]++) ++merged.contact_vertices;
                vertex_of[root] = add_vertex(points[p]);
            }
            out.facets[f][k] = vertex_of[root];
        }
    out.facet_component = components;

    // A contact edge whose two ends did not split (a contact segment of one edge: its end
    // points have one fan each) has its copies between the same two vertices. Each copy gets
    // a vertex of its own at the edge's midpoint (rounded to double: exact on an edge along a
    // coordinate axis), which splits the copy's two faces.
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> copies;
    const auto ends = [&](const Pair& p) {
        const std::int32_t a = out.facets[static_cast<std::size_t>(p.f)]
                                         [static_cast<std::size_t>(corner(p.f, p.a) % 3)];
        const std::int32_t b = out.facets[static_cast<std::size_t>(p.f)]
                                         [static_cast<std::size_t>(corner(p.f, p.b) % 3)];
        return std::make_pair(std::min(a, b), std::max(a, b));
    };
    for (const Pair& p : contact_pairs) ++copies[ends(p)];
    // The faces that now cover each split face (a face can have two contact edges).
    std::map<std::int32_t, std::vector<std::int32_t>> pieces;
    const auto split = [&](std::int32_t face, std::int32_t from, std::int32_t to,
                           std::int32_t mid) {
        std::vector<std::int32_t>& list = pieces[face];
        if (list.empty()) list.push_back(face);
        for (const std::int32_t c : list) {
            // (from, to, r) becomes (from, mid, r) and (mid, to, r).
            auto t = out.facets[static_cast<std::size_t>(c)];
            for (int k = 0; k < 3 && t[0] != from; ++k)
                std::rotate(t.begin(), t.begin() + 1, t.end());
            if (t[0] != from || t[1] != to) continue;
            out.facets[static_cast<std::size_t>(c)] = {from, mid, t[2]};
            list.push_back(static_cast<std::int32_t>(out.facets.size()));
            out.facets.push_back({mid, to, t[2]});
            out.facet_component.push_back(out.facet_component[static_cast<std::size_t>(face)]);
            return;
        }
        throw std::logic_error("surface union: contact edge not in its face");
    };
    for (const Pair& p : contact_pairs) {
        if (copies[ends(p)] < 2) continue;
        const ExactPoint mid = CGAL::midpoint(points[static_cast<std::size_t>(p.a)],
                                              points[static_cast<std::size_t>(p.b)]);
        const std::int32_t m = add_vertex(mid);
        ++merged.contact_vertices;
        const std::int32_t a = out.facets[static_cast<std::size_t>(p.f)]
                                         [static_cast<std::size_t>(corner(p.f, p.a) % 3)];
        const std::int32_t b = out.facets[static_cast<std::size_t>(p.f)]
                                         [static_cast<std::size_t>(corner(p.f, p.b) % 3)];
        split(p.f, a, b, m);
        split(p.g, b, a, m);
    }
    return merged;
}

/// The union of the operands `batches` when it is not a manifold (see above).
MergedShells<3> unite_touching(const Surface<3>& s, const ShellSet<3>& shells,
                               const std::vector<std::vector<std::int32_t>>& batches,
                               const std::unordered_set<Point, PointHash>& input_points) {
    using EdgeMap = ExactMesh::Property_map<ExactMesh::Edge_index, bool>;
    const std::size_t n = batches.size();
    std::vector<ExactMesh> meshes(n);
    std::vector<EdgeMap> on_curve(n);
    for (std::size_t k = 0; k < n; ++k) {
        add_shells(meshes[k], s, shells, batches[k]);
        on_curve[k] =
            meshes[k].add_property_map<ExactMesh::Edge_index, bool>("e:on_curve", false).first;
    }
    std::int32_t splitting = -1;
    ComponentVisitor<ExactMesh> visitor;
    visitor.splitting = &splitting;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (!CGAL::do_overlap(PMP::bbox(meshes[i]), PMP::bbox(meshes[j]))) continue;
            try {
                PMP::corefine(meshes[i], meshes[j],
                              CGAL::parameters::visitor(visitor)
                                  .edge_is_constrained_map(on_curve[i])
                                  .throw_on_self_intersection(true),
                              CGAL::parameters::edge_is_constrained_map(on_curve[j]));
            } catch (const PMP::Corefinement::Self_intersection_exception&) {
                throw InputError("surface union: CGAL found a self-intersecting shell near the "
                                 "intersection curves; run check_surface first");
            }
        }
    std::vector<std::unique_ptr<CGAL::Side_of_triangle_mesh<ExactMesh, ExactKernel>>> side_of;
    std::vector<CGAL::Bbox_3> box(n);
    for (std::size_t k = 0; k < n; ++k) {
        side_of.push_back(
            std::make_unique<CGAL::Side_of_triangle_mesh<ExactMesh, ExactKernel>>(meshes[k]));
        box[k] = PMP::bbox(meshes[k]);
    }

    // Every face against every other operand, at its centroid (exact): dropped if inside one;
    // if it lies in another's surface (the operands are corefined, so a face meets another's
    // surface inside it only then), its fate waits for the orientation of the face there.
    struct Candidate {
        std::size_t mesh;
        ExactFace face;
        std::array<ExactPoint, 3> t;
        ExactPoint centroid;
        std::vector<std::size_t> on;  // operands whose surface holds the face
        std::vector<int> orientation; // per entry of `on`: +1 same, -1 opposite, 0 not yet
    };
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < n; ++i) {
        const ExactMesh& m = meshes[i];
        // Patches: faces joined across edges off the intersection curves lie on one side of
        // every other operand; one face decides for all, unless it lies in another's surface.
        DisjointSets patch(m.number_of_faces() + m.number_of_removed_faces());
        for (auto e : m.edges()) {
            if (on_curve[i][e]) continue;
            const auto h = m.halfedge(e);
            const ExactFace f = m.face(h), g = m.face(m.opposite(h));
            if (f != ExactMesh::null_face() && g != ExactMesh::null_face())
                patch.unite(static_cast<std::int32_t>(f), static_cast<std::int32_t>(g));
        }
        std::map<std::int32_t, bool> patch_kept; // by root; patches off every other surface
        for (ExactFace f : m.faces()) {
            Candidate c{i, f, {}, {}, {}, {}};
            std::size_t k = 0;
            for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
                if (k == 3)
                    throw std::logic_error("surface union: corefinement left a non-triangle");
                c.t[k++] = m.point(v);
            }
            const std::int32_t root = patch.find(static_cast<std::int32_t>(f));
            if (const auto known = patch_kept.find(root); known != patch_kept.end()) {
                if (known->second) candidates.push_back(std::move(c));
                continue;
            }
            c.centroid = CGAL::centroid(c.t[0], c.t[1], c.t[2]);
            const CGAL::Bbox_3 tb = c.t[0].bbox() + c.t[1].bbox() + c.t[2].bbox();
            bool inside = false;
            for (std::size_t j = 0; j < n && !inside; ++j) {
                if (j == i || !CGAL::do_overlap(tb, box[j])) continue;
                const CGAL::Bounded_side side = (*side_of[j])(c.centroid);
                inside = side == CGAL::ON_BOUNDED_SIDE;
                if (side == CGAL::ON_BOUNDARY) c.on.push_back(j);
            }
            if (c.on.empty()) patch_kept.emplace(root, !inside);
            if (inside) continue;
            c.orientation.assign(c.on.size(), 0);
            candidates.push_back(std::move(c));
        }
    }
    // The faces of operand j that hold the centroids of the faces lying in its surface, by box
    // intersection, then exact tests.
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
    for (std::size_t j = 0; j < n; ++j) {
        std::vector<Box> queries, targets;
        std::vector<std::pair<std::size_t, std::size_t>> query_of; // (candidate, entry of `on`)
        for (std::size_t q = 0; q < candidates.size(); ++q)
            for (std::size_t e = 0; e < candidates[q].on.size(); ++e)
                if (candidates[q].on[e] == j) {
                    queries.emplace_back(candidates[q].centroid.bbox(), query_of.size());
                    query_of.emplace_back(q, e);
                }
        if (queries.empty()) continue;
        const ExactMesh& other = meshes[j];
        std::vector<ExactFace> target_face;
        for (ExactFace g : other.faces()) {
            CGAL::Bbox_3 b;
            for (auto v : CGAL::vertices_around_face(other.halfedge(g), other))
                b += other.point(v).bbox();
            targets.emplace_back(b, target_face.size());
            target_face.push_back(g);
        }
        CGAL::box_intersection_d(
            queries.begin(), queries.end(), targets.begin(), targets.end(),
            [&](const Box& query, const Box& target) {
                const auto [q, e] = query_of[query.info()];
                Candidate& c = candidates[q];
                if (c.orientation[e] != 0) return;
                std::array<ExactPoint, 3> u;
                std::size_t k = 0;
                for (auto v :
                     CGAL::vertices_around_face(other.halfedge(target_face[target.info()]), other))
                    u[k++] = other.point(v);
                if (CGAL::orientation(u[0], u[1], u[2], c.centroid) != CGAL::COPLANAR ||
                    !ExactKernel::Triangle_3(u[0], u[1], u[2]).has_on(c.centroid))
                    return;
                const ExactKernel::Vector_3 nf = CGAL::normal(c.t[0], c.t[1], c.t[2]);
                c.orientation[e] =
                    CGAL::sign(nf * CGAL::normal(u[0], u[1], u[2])) == CGAL::POSITIVE ? 1 : -1;
            });
    }

    std::map<ExactPoint, std::int32_t, ExactLess> index;
    std::vector<ExactPoint> points;
    std::vector<std::array<std::int32_t, 3>> faces;
    std::vector<std::int32_t> components;
    for (const Candidate& c : candidates) {
        // Coincident faces: of opposite orientations none is kept (a fin's root face on the
        // body), of the same orientation the first operand's.
        bool kept = true;
        for (std::size_t e = 0; e < c.on.size(); ++e) {
            if (c.orientation[e] == 0)
                throw std::logic_error("surface union: a face in another operand's surface lies "
                                       "in none of its faces");
            if (c.orientation[e] < 0 || c.on[e] < c.mesh) kept = false;
        }
        if (!kept) continue;
        std::array<std::int32_t, 3> face{};
        for (std::size_t k = 0; k < 3; ++k) {
            const auto [it, added] =
                index.emplace(c.t[k], static_cast<std::int32_t>(points.size()));
            if (added) points.push_back(c.t[k]);
            face[k] = it->second;
        }
        const std::int32_t comp = component_map(meshes[c.mesh])[c.face];
        if (comp < 0) throw std::logic_error("surface union: a face lost its component index");
        faces.push_back(face);
        components.push_back(comp);
    }
    MergedShells<3> merged = split_contacts(points, faces, components, input_points);
    merged.surface.components = s.components;
    merged.manifold = false;
    return merged;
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
    ComponentVisitor<Mesh> visitor;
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
        if (!merged.manifold) break;
    }

    std::unordered_set<Point, PointHash> input_points;
    for (const auto& batch : batches)
        for (std::int32_t sh : batch)
            for (std::int32_t f : m_impl->shells.shell_facets[sh])
                for (std::int32_t v : s.facets[f]) {
                    const Vec3& p = s.vertices[v];
                    input_points.insert(Point(p.x(), p.y(), p.z()));
                }
    if (!merged.manifold) {
        // Shells touch along an edge or at a point: the exact construction above, from the
        // input operands again.
        merged = unite_touching(s, m_impl->shells, batches, input_points);
        canonical_order(merged);
        return merged;
    }

    // Back to a Surface: only vertices used by faces (removed elements are skipped).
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
