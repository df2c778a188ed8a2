// check_surface: the dimension-independent part (order of checks, shells, messages). The
// geometric predicates are in checks_2d.cpp / checks_3d.cpp.
#include "common/geometry/checks.hpp"

#include "common/core/error.hpp"
#include "common/geometry/detail/facet_adjacency.hpp"
#include "common/geometry/detail/facet_geometry.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cartwheel {

namespace {

using detail::facet_word;
using detail::facets_word;

/// "<source>: component 'body': triangle 12"
template <int Dim>
std::string at_facet(const Surface<Dim>& s, const std::string& source, std::int32_t f) {
    return fmt::format("{}: component '{}': {} {}", source, s.components[s.facet_component[f]].name,
                       facet_word<Dim>(), f + 1);
}

/// "<source>: component 'a': triangles 5 and 9" or
/// "<source>: triangle 5 (component 'a') and triangle 9 (component 'b')"
template <int Dim> std::string at_facet_pair(const Surface<Dim>& s, const std::string& source,
                                             std::int32_t f, std::int32_t g) {
    const std::string& cf = s.components[s.facet_component[f]].name;
    const std::string& cg = s.components[s.facet_component[g]].name;
    if (cf == cg)
        return fmt::format("{}: component '{}': {} {} and {}", source, cf, facets_word<Dim>(),
                           f + 1, g + 1);
    return fmt::format("{}: {} {} (component '{}') and {} {} (component '{}')", source,
                       facet_word<Dim>(), f + 1, cf, facet_word<Dim>(), g + 1, cg);
}

/// "1, nan, -inf": fmt's own formatting of a NaN compares it, which raises the invalid
/// operation flag (fatal under the tests' trapping), so non-finite values are spelt here.
template <int Dim> std::string coordinates_text(const Vec<Dim>& p) {
    std::string text;
    for (int d = 0; d < Dim; ++d) {
        if (d > 0) text += ", ";
        const double x = p[d];
        if (std::isnan(x))
            text += "nan";
        else if (std::isinf(x))
            text += std::signbit(x) ? "-inf" : "inf";
        else
            text += fmt::format("{}", x);
    }
    return text;
}

template <int Dim> void check_finite(const Surface<Dim>& s, const std::string& source) {
    for (std::size_t f = 0; f < s.facets.size(); ++f)
        for (std::int32_t v : s.facets[f]) {
            const auto& p = s.vertices[v];
            // std::isfinite, not Eigen's allFinite (which computes inf - inf and so raises the
            // invalid-operation flag).
            bool finite = true;
            for (int d = 0; d < Dim; ++d) finite = finite && std::isfinite(p[d]);
            if (!finite)
                throw InputError(fmt::format("{}: vertex {} has a non-finite coordinate ({})",
                                             at_facet(s, source, static_cast<std::int32_t>(f)),
                                             v + 1, coordinates_text<Dim>(p)));
        }
}

template <int Dim> void check_degenerate(const Surface<Dim>& s, const std::string& source) {
    for (std::size_t i = 0; i < s.facets.size(); ++i) {
        const auto f = static_cast<std::int32_t>(i);
        const auto& facet = s.facets[i];
        for (int a = 0; a < Dim; ++a)
            for (int b = a + 1; b < Dim; ++b)
                if (facet[static_cast<std::size_t>(a)] == facet[static_cast<std::size_t>(b)])
                    throw InputError(fmt::format("{}: vertex {} appears twice (degenerate)",
                                                 at_facet(s, source, f),
                                                 facet[static_cast<std::size_t>(a)] + 1));
        if (detail::has_zero_measure<Dim>(s, f))
            throw InputError(fmt::format("{}: has zero {} (its vertices are {})",
                                         at_facet(s, source, f), Dim == 3 ? "area" : "length",
                                         Dim == 3 ? "collinear" : "at the same point"));
    }
}

template <int Dim> void check_manifold(const Surface<Dim>& s, const detail::SideAdjacency& adj,
                                       const std::string& source) {
    for (std::size_t i = 0; i < s.facets.size(); ++i)
        for (int k = 0; k < Dim; ++k) {
            const auto run = adj.run(adj.side_run[Dim * i + static_cast<std::size_t>(k)]);
            if (run.size() == 2) continue;
            const auto f = static_cast<std::int32_t>(i);
            const std::string side = detail::describe_side<Dim>(s.facets[i], k);
            if (run.size() == 1)
                throw InputError(fmt::format("{}: {} is open (one {})", at_facet(s, source, f),
                                             side, facet_word<Dim>()));
            std::vector<std::int32_t> users;
            for (const auto& use : run) users.push_back(use.facet + 1);
            throw InputError(fmt::format("{}: {} is non-manifold: used by {} {} ({})",
                                         at_facet(s, source, f), side, run.size(),
                                         facets_word<Dim>(), fmt::join(users, ", ")));
        }
}

template <int Dim> void check_orientation(const Surface<Dim>& s, const detail::SideAdjacency& adj,
                                          const std::string& source) {
    for (std::size_t i = 0; i < s.facets.size(); ++i)
        for (int k = 0; k < Dim; ++k) {
            const auto run = adj.run(adj.side_run[Dim * i + static_cast<std::size_t>(k)]);
            if (run[0].direction != run[1].direction) continue;
            const std::int32_t f = run[0].facet, g = run[1].facet;
            const std::string side = detail::describe_side<Dim>(s.facets[i], k);
            if constexpr (Dim == 3)
                throw InputError(fmt::format("{} traverse {} in the same direction: orientation "
                                             "is inconsistent",
                                             at_facet_pair(s, source, f, g), side));
            else
                throw InputError(fmt::format("{} both {} at {}: orientation is inconsistent",
                                             at_facet_pair(s, source, f, g),
                                             run[0].direction > 0 ? "start" : "end", side));
        }
}

bool share_component(const Shell& a, const Shell& b) {
    auto i = a.components.begin();
    auto j = b.components.begin();
    while (i != a.components.end() && j != b.components.end()) {
        if (*i == *j) return true;
        if (*i < *j)
            ++i;
        else
            ++j;
    }
    return false;
}

/// Groups of shells linked (transitively) by common components: only facets within one group
/// can be forbidden to intersect.
std::vector<std::vector<std::int32_t>> intersection_groups(const std::vector<Shell>& shells,
                                                           std::size_t component_count) {
    DisjointSets sets(shells.size());
    std::vector<std::int32_t> first_shell(component_count, -1);
    for (std::size_t sh = 0; sh < shells.size(); ++sh)
        for (std::int32_t c : shells[sh].components) {
            if (first_shell[c] < 0)
                first_shell[c] = static_cast<std::int32_t>(sh);
            else
                sets.unite(first_shell[c], static_cast<std::int32_t>(sh));
        }
    std::vector<std::int32_t> root_group(shells.size(), -1);
    std::vector<std::vector<std::int32_t>> groups;
    for (std::size_t sh = 0; sh < shells.size(); ++sh) {
        const std::int32_t root = sets.find(static_cast<std::int32_t>(sh));
        if (root_group[root] < 0) {
            root_group[root] = static_cast<std::int32_t>(groups.size());
            groups.emplace_back();
        }
        auto& group = groups[root_group[root]];
        group.insert(group.end(), shells[sh].facets.begin(), shells[sh].facets.end());
    }
    return groups;
}

template <int Dim>
void check_intersections(const Surface<Dim>& s, const detail::SideAdjacency& adj,
                         const SurfaceReport& report, const std::vector<std::int32_t>& facet_shell,
                         const std::string& source, const SurfaceCheckOptions& options) {
    const auto groups = intersection_groups(report.shells, s.components.size());
    const auto pairs = detail::intersecting_pairs<Dim>(s, adj, groups);
    // Deterministic report: the forbidden pair with the lowest facet numbers.
    bool found = false;
    detail::FacetPair worst{};
    for (const auto& pair : pairs) {
        const std::int32_t sa = facet_shell[pair.first], sb = facet_shell[pair.second];
        if (sa != sb && !share_component(report.shells[sa], report.shells[sb])) continue;
        if (options.allow_contact_at_coincident_vertices &&
            detail::touch_only_at_coincident_vertices<Dim>(s, pair))
            continue;
        if (!found || pair < worst) worst = pair;
        found = true;
    }
    if (!found) return;
    const auto [f, g] = worst;
    const std::int32_t sa = facet_shell[f], sb = facet_shell[g];
    if (sa == sb)
        throw InputError(
            fmt::format("{} intersect (both in shell {})", at_facet_pair(s, source, f, g), sa + 1));
    throw InputError(fmt::format("{} intersect: they are in shells {} and {}, which share "
                                 "component(s) and so must not intersect",
                                 at_facet_pair(s, source, f, g), sa + 1, sb + 1));
}

} // namespace

template <int Dim> SurfaceReport check_surface(const Surface<Dim>& surface,
                                               const std::string& source,
                                               const SurfaceCheckOptions& options) {
    detail::check_structure(surface, source);
    check_finite(surface, source);
    check_degenerate(surface, source);
    const detail::SideAdjacency adjacency = detail::build_side_adjacency(surface);
    check_manifold(surface, adjacency, source);
    check_orientation(surface, adjacency, source);

    const detail::ShellPartition partition = detail::find_shells(surface.facets.size(), adjacency);
    SurfaceReport report;
    for (const auto& facets : partition.shell_facets) {
        Shell shell;
        shell.facets = facets;
        shell.components = detail::components_of(surface.facet_component, facets);
        shell.volume = detail::enclosed_volume_of(surface, facets);
        report.total_volume += shell.volume;
        report.shells.push_back(std::move(shell));
    }
    for (std::size_t sh = 0; sh < report.shells.size(); ++sh) {
        const Shell& shell = report.shells[sh];
        if (shell.volume < 0.0)
            throw InputError(fmt::format(
                "{}: shell {} (component{} {}, {} {} from {} {}) faces inward: enclosed {} {:.6g} "
                "< 0",
                source, sh + 1, shell.components.size() > 1 ? "s" : "",
                detail::quoted_component_names(surface, shell.components), shell.facets.size(),
                facets_word<Dim>(), facet_word<Dim>(), shell.facets.front() + 1,
                Dim == 3 ? "volume" : "area", shell.volume));
    }
    check_intersections(surface, adjacency, report, partition.facet_shell, source, options);
    return report;
}

template SurfaceReport check_surface(const Surface<2>&, const std::string&,
                                     const SurfaceCheckOptions&);
template SurfaceReport check_surface(const Surface<3>&, const std::string&,
                                     const SurfaceCheckOptions&);

} // namespace cartwheel
