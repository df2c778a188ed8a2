// repair_rounding in 3D: edge collapses of coincident vertices and edge flips at collinear
// vertices, decided with CGAL's exact predicates on the rounded coordinates (Epick).
#include "mesher/surface/rounding_repair.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace cartwheel::surface_detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

Point to_point(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }

std::uint64_t edge_key(std::int32_t u, std::int32_t v) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
           static_cast<std::uint32_t>(v);
}

/// Passes over the degenerate triangles; each pass applies operations on disjoint
/// neighbourhoods (vertices touched by an operation are left alone until the next pass, when
/// the adjacency is rebuilt). A cluster of k degenerate triangles needs at most about k passes.
constexpr int max_passes = 200;

class Repair3 {
  public:
    Repair3(Surface<3>& s, std::vector<char>& rounded, bool snap)
        : m_s(s), m_rounded(rounded), m_snap(snap), m_removed(s.facets.size(), 0) {
        m_rounded.resize(s.vertices.size(), 0);
    }

    RoundingRepair run() {
        RoundingRepair r;
        for (int pass = 0; pass < max_passes; ++pass) {
            const std::vector<std::int32_t> candidates = candidate_facets();
            if (pass == 0) r.degenerate = count_degenerate();
            if (candidates.empty()) break;
            build_adjacency();
            bool progress = false;
            for (std::int32_t f : candidates) {
                if (m_removed[f] || any_touched(m_s.facets[f])) continue;
                const Action a = classify(f);
                if (a.kind == Action::collapse) {
                    const auto& t = m_s.facets[f];
                    const double moved = snap_distance(t[a.corner], t[(a.corner + 1) % 3]);
                    if (collapse(f, a.corner, a.keep_first)) {
                        if (moved == 0.0) {
                            ++r.collapses;
                        } else {
                            ++r.snaps;
                            r.largest_snap = std::max(r.largest_snap, moved);
                        }
                        progress = true;
                    }
                } else if (a.kind == Action::flip && flip(f, a.corner)) {
                    ++r.flips;
                    progress = true;
                }
            }
            if (!progress) break;
        }
        r.left = count_degenerate();
        compact();
        return r;
    }

  private:
    /// What to do with a candidate facet.
    struct Action {
        enum Kind { none, collapse, flip } kind = none;
        int corner = 0;         ///< collapse: edge (corner, corner+1); flip: the middle vertex
        bool keep_first = true; ///< collapse: keep the edge's first vertex (else its second)
    };

    Surface<3>& m_s;
    std::vector<char>& m_rounded; ///< kept in step with the vertices
    bool m_snap;                  ///< act on features below round-off, not only exact ones
    std::vector<char> m_removed;
    std::unordered_map<std::uint64_t, std::int32_t> m_edge_face; ///< directed edge -> facet
    std::vector<std::vector<std::int32_t>> m_vertex_faces;
    std::vector<char> m_touched; ///< per vertex, this pass

    Point point(std::int32_t v) const { return to_point(m_s.vertices[v]); }

    bool is_degenerate(std::int32_t f) const {
        const auto& t = m_s.facets[f];
        return CGAL::collinear(point(t[0]), point(t[1]), point(t[2]));
    }

    bool rounded(std::int32_t v) const {
        return static_cast<std::size_t>(v) < m_rounded.size() && m_rounded[v];
    }

    /// Largest coordinate difference of two vertices (0: the same point).
    double snap_distance(std::int32_t u, std::int32_t v) const {
        return (m_s.vertices[u] - m_s.vertices[v]).cwiseAbs().maxCoeff();
    }

    /// Round-off scale of a facet: snap_ulps ulps of its largest coordinate.
    double tolerance(const Surface<3>::Facet& t) const {
        double scale = 0.0;
        for (std::int32_t v : t) scale = std::max(scale, m_s.vertices[v].cwiseAbs().maxCoeff());
        return snap_ulps * std::numeric_limits<double>::epsilon() * scale;
    }

    /// Zero-area facets, and facets with a new vertex that have an edge or a height below
    /// round-off (the slivers rounding can invert).
    std::vector<std::int32_t> candidate_facets() const {
        std::vector<std::int32_t> out;
        for (std::size_t f = 0; f < m_s.facets.size(); ++f)
            if (!m_removed[f] && classify(static_cast<std::int32_t>(f)).kind != Action::none)
                out.push_back(static_cast<std::int32_t>(f));
        return out;
    }

    std::size_t count_degenerate() const {
        std::size_t n = 0;
        for (std::size_t f = 0; f < m_s.facets.size(); ++f)
            if (!m_removed[f] && is_degenerate(static_cast<std::int32_t>(f))) ++n;
        return n;
    }

    Action classify(std::int32_t f) const {
        const auto& t = m_s.facets[f];
        const bool exact_degenerate = is_degenerate(f);
        if (!exact_degenerate && (!m_snap || (!rounded(t[0]) && !rounded(t[1]) && !rounded(t[2]))))
            return {};
        const double tol = tolerance(t);
        // The shortest edge: coincident ends, or a new end within round-off of the other.
        int shortest = 0;
        double length[3];
        for (int k = 0; k < 3; ++k) length[k] = snap_distance(t[k], t[(k + 1) % 3]);
        for (int k = 1; k < 3; ++k)
            if (length[k] < length[shortest]) shortest = k;
        const std::int32_t a = t[shortest], b = t[(shortest + 1) % 3];
        if (length[shortest] == 0.0) return {Action::collapse, shortest, true};
        if (m_snap && length[shortest] <= tol && (rounded(a) || rounded(b)))
            return {Action::collapse, shortest, rounded(b)}; // keep an input vertex if any
        // The vertex opposite the longest edge on it (exactly) or within round-off of it.
        int longest = 0;
        for (int k = 1; k < 3; ++k)
            if (length[k] > length[longest]) longest = k;
        const int middle = (longest + 2) % 3;
        if (exact_degenerate) {
            for (int m = 0; m < 3; ++m)
                if (CGAL::collinear_are_strictly_ordered_along_line(
                        point(t[(m + 2) % 3]), point(t[m]), point(t[(m + 1) % 3])))
                    return {Action::flip, m, true};
            return {};
        }
        if (!m_snap) return {};
        const Vec3 p = m_s.vertices[t[longest]], q = m_s.vertices[t[(longest + 1) % 3]];
        const Vec3 e = q - p;
        const double height = e.cross(m_s.vertices[t[middle]] - p).norm() / e.norm();
        if (height <= tol) return {Action::flip, middle, true};
        return {};
    }

    void build_adjacency() {
        m_edge_face.clear();
        m_vertex_faces.assign(m_s.vertices.size(), {});
        m_touched.assign(m_s.vertices.size(), 0);
        for (std::size_t i = 0; i < m_s.facets.size(); ++i) {
            if (m_removed[i]) continue;
            const auto f = static_cast<std::int32_t>(i);
            const auto& t = m_s.facets[i];
            for (int k = 0; k < 3; ++k) {
                m_edge_face[edge_key(t[k], t[(k + 1) % 3])] = f;
                m_vertex_faces[t[k]].push_back(f);
            }
        }
    }

    bool any_touched(const Surface<3>::Facet& t) const {
        return m_touched[t[0]] || m_touched[t[1]] || m_touched[t[2]];
    }

    std::int32_t face_of(std::int32_t u, std::int32_t v) const {
        const auto it = m_edge_face.find(edge_key(u, v));
        return it == m_edge_face.end() ? -1 : it->second;
    }

    static std::int32_t third(const Surface<3>::Facet& t, std::int32_t u, std::int32_t v) {
        for (std::int32_t w : t)
            if (w != u && w != v) return w;
        return -1;
    }

    std::vector<std::int32_t> neighbours(std::int32_t u) const {
        std::vector<std::int32_t> out;
        for (std::int32_t g : m_vertex_faces[u])
            for (std::int32_t w : m_s.facets[g])
                if (w != u) out.push_back(w);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    /// Merges the two ends of edge (corner, corner+1) of facet f: the second into the first
    /// if keep_first, else the first into the second.
    bool collapse(std::int32_t f, int corner, bool keep_first) {
        const auto& t = m_s.facets[f];
        const std::int32_t a = t[corner], b = t[(corner + 1) % 3];
        const std::int32_t g = face_of(b, a);
        if (g < 0) return false;
        const std::int32_t w = third(t, a, b), x = third(m_s.facets[g], a, b);
        if (w == x || m_touched[x]) return false;
        // Link condition: the common neighbours of a and b are exactly w and x, so the merged
        // vertex keeps a disc of triangles (no edge is used three times afterwards).
        const auto na = neighbours(a), nb = neighbours(b);
        std::vector<std::int32_t> common;
        std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(),
                              std::back_inserter(common));
        if (common.size() != 2) return false;
        const std::int32_t keep = keep_first ? a : b, gone = keep_first ? b : a;
        for (std::int32_t y : {a, b})
            for (std::int32_t h : m_vertex_faces[y])
                for (std::int32_t z : m_s.facets[h]) m_touched[z] = 1;
        m_removed[f] = 1;
        m_removed[g] = 1;
        for (std::int32_t h : m_vertex_faces[gone]) {
            if (h == f || h == g) continue;
            for (std::int32_t& y : m_s.facets[h])
                if (y == gone) y = keep;
        }
        return true;
    }

    /// Facet f has its vertex m strictly inside its opposite edge (p, q): flips that edge, so
    /// the neighbour (q, p, d) becomes (m, p, d) and (m, d, q), which cover it exactly.
    bool flip(std::int32_t f, int m) {
        const auto t = m_s.facets[f];
        const std::int32_t mv = t[m], p = t[(m + 1) % 3], q = t[(m + 2) % 3];
        const std::int32_t g = face_of(q, p);
        if (g < 0) return false;
        const std::int32_t d = third(m_s.facets[g], q, p);
        if (d < 0 || d == mv || m_touched[d]) return false;
        if (face_of(mv, d) >= 0 || face_of(d, mv) >= 0) return false; // the edge exists
        m_s.facets[f] = {mv, p, d};
        m_s.facets[g] = {mv, d, q};
        m_s.facet_component[f] = m_s.facet_component[g];
        for (std::int32_t y : {mv, p, q, d}) m_touched[y] = 1;
        return true;
    }

    /// Drops removed facets and the vertices no facet uses (order kept).
    void compact() {
        std::size_t kept = 0;
        for (std::size_t f = 0; f < m_s.facets.size(); ++f) {
            if (m_removed[f]) continue;
            m_s.facets[kept] = m_s.facets[f];
            m_s.facet_component[kept] = m_s.facet_component[f];
            ++kept;
        }
        if (kept == m_s.facets.size()) return;
        m_s.facets.resize(kept);
        m_s.facet_component.resize(kept);
        std::vector<std::int32_t> index(m_s.vertices.size(), -1);
        for (const auto& t : m_s.facets)
            for (std::int32_t v : t) index[v] = 0;
        std::int32_t next = 0;
        for (std::size_t v = 0; v < m_s.vertices.size(); ++v)
            if (index[v] == 0) {
                m_s.vertices[static_cast<std::size_t>(next)] = m_s.vertices[v];
                m_rounded[static_cast<std::size_t>(next)] = m_rounded[v];
                index[v] = next++;
            }
        m_s.vertices.resize(static_cast<std::size_t>(next));
        m_rounded.resize(static_cast<std::size_t>(next));
        for (auto& t : m_s.facets)
            for (std::int32_t& v : t) v = index[v];
    }
};

} // namespace

template <>
RoundingRepair repair_rounding<3>(Surface<3>& surface, std::vector<char>& rounded, bool snap) {
    return Repair3(surface, rounded, snap).run();
}

} // namespace cartwheel::surface_detail
