#include "mesher/surface/shells.hpp"

#include "common/core/disjoint_sets.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace cartwheel {

namespace {

/// Key of side `k` of a facet: its edge's two vertices (3D) or its vertex (2D).
template <int Dim> std::uint64_t side_key(const typename Surface<Dim>::Facet& f, int k) {
    if constexpr (Dim == 3) {
        const auto a = static_cast<std::uint32_t>(f[static_cast<std::size_t>(k)]);
        const auto b = static_cast<std::uint32_t>(f[static_cast<std::size_t>((k + 1) % 3)]);
        return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    } else {
        return static_cast<std::uint32_t>(f[static_cast<std::size_t>(k)]);
    }
}

} // namespace

template <int Dim> ShellSet<Dim> find_shells(const Surface<Dim>& surface) {
    const std::size_t n = surface.facets.size();
    std::vector<std::pair<std::uint64_t, std::int32_t>> sides;
    sides.reserve(Dim * n);
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < Dim; ++k)
            sides.emplace_back(side_key<Dim>(surface.facets[i], k), static_cast<std::int32_t>(i));
    std::sort(sides.begin(), sides.end());
    DisjointSets sets(n);
    for (std::size_t i = 1; i < sides.size(); ++i)
        if (sides[i].first == sides[i - 1].first) sets.unite(sides[i].second, sides[i - 1].second);

    ShellSet<Dim> shells;
    shells.facet_shell.assign(n, -1);
    std::vector<std::int32_t> root_shell(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t root = sets.find(static_cast<std::int32_t>(i));
        if (root_shell[root] < 0) {
            root_shell[root] = static_cast<std::int32_t>(shells.shell_facets.size());
            shells.shell_facets.emplace_back();
            Bounds<Dim> empty;
            empty.lo.setConstant(std::numeric_limits<double>::infinity());
            empty.hi.setConstant(-std::numeric_limits<double>::infinity());
            shells.shell_bounds.push_back(empty);
        }
        const std::int32_t sh = root_shell[root];
        shells.facet_shell[i] = sh;
        shells.shell_facets[sh].push_back(static_cast<std::int32_t>(i));
        for (std::int32_t v : surface.facets[i]) {
            shells.shell_bounds[sh].lo = shells.shell_bounds[sh].lo.cwiseMin(surface.vertices[v]);
            shells.shell_bounds[sh].hi = shells.shell_bounds[sh].hi.cwiseMax(surface.vertices[v]);
        }
    }
    return shells;
}

template <int Dim> bool boxes_overlap(const Bounds<Dim>& a, const Bounds<Dim>& b) {
    for (int d = 0; d < Dim; ++d)
        if (a.hi[d] < b.lo[d] || b.hi[d] < a.lo[d]) return false;
    return true;
}

template <int Dim>
Surface<Dim> extract_facets(const Surface<Dim>& surface, const std::vector<std::int32_t>& facets) {
    std::vector<std::int32_t> used(surface.vertices.size(), -1);
    for (std::int32_t f : facets)
        for (std::int32_t v : surface.facets[f]) used[v] = 0;
    Surface<Dim> out;
    out.components = surface.components;
    for (std::size_t v = 0; v < used.size(); ++v)
        if (used[v] == 0) {
            used[v] = static_cast<std::int32_t>(out.vertices.size());
            out.vertices.push_back(surface.vertices[v]);
        }
    out.facets.reserve(facets.size());
    out.facet_component.reserve(facets.size());
    for (std::int32_t f : facets) {
        typename Surface<Dim>::Facet g = surface.facets[f];
        for (auto& v : g) v = used[v];
        out.facets.push_back(g);
        out.facet_component.push_back(surface.facet_component[f]);
    }
    return out;
}

template struct ShellSet<2>;
template struct ShellSet<3>;
template ShellSet<2> find_shells(const Surface<2>&);
template ShellSet<3> find_shells(const Surface<3>&);
template bool boxes_overlap(const Bounds<2>&, const Bounds<2>&);
template bool boxes_overlap(const Bounds<3>&, const Bounds<3>&);
template Surface<2> extract_facets(const Surface<2>&, const std::vector<std::int32_t>&);
template Surface<3> extract_facets(const Surface<3>&, const std::vector<std::int32_t>&);

} // namespace cartwheel
