#include "common/geometry/detail/facet_adjacency.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

namespace cartwheel::detail {

template <int Dim> int side_direction(const typename Surface<Dim>::Facet& facet, int slot) {
    if constexpr (Dim == 3) {
        return facet[static_cast<std::size_t>(slot)] <
                       facet[static_cast<std::size_t>((slot + 1) % 3)]
                   ? 1
                   : -1;
    } else {
        (void)facet;
        return slot == 0 ? 1 : -1;
    }
}

namespace {

template <int Dim> std::uint64_t side_key(const typename Surface<Dim>::Facet& facet, int slot) {
    if constexpr (Dim == 3) {
        const auto a = static_cast<std::uint64_t>(facet[static_cast<std::size_t>(slot)]);
        const auto b = static_cast<std::uint64_t>(facet[static_cast<std::size_t>((slot + 1) % 3)]);
        return (std::min(a, b) << 32) | std::max(a, b);
    } else {
        return static_cast<std::uint64_t>(facet[static_cast<std::size_t>(slot)]);
    }
}

} // namespace

template <int Dim> SideAdjacency build_side_adjacency(const Surface<Dim>& surface) {
    SideAdjacency adjacency;
    const std::size_t n = surface.facets.size();
    adjacency.uses.reserve(Dim * n);
    for (std::size_t f = 0; f < n; ++f)
        for (int s = 0; s < Dim; ++s)
            adjacency.uses.push_back(
                SideUse{side_key<Dim>(surface.facets[f], s), static_cast<std::int32_t>(f),
                        static_cast<std::int8_t>(s),
                        static_cast<std::int8_t>(side_direction<Dim>(surface.facets[f], s))});
    std::sort(adjacency.uses.begin(), adjacency.uses.end(), [](const SideUse& a, const SideUse& b) {
        if (a.key != b.key) return a.key < b.key;
        if (a.facet != b.facet) return a.facet < b.facet;
        return a.slot < b.slot;
    });
    adjacency.side_run.assign(Dim * n, -1);
    for (std::size_t i = 0; i < adjacency.uses.size(); ++i) {
        if (i == 0 || adjacency.uses[i].key != adjacency.uses[i - 1].key)
            adjacency.run_begin.push_back(static_cast<std::int32_t>(i));
        const SideUse& u = adjacency.uses[i];
        adjacency
            .side_run[static_cast<std::size_t>(u.facet) * Dim + static_cast<std::size_t>(u.slot)] =
            static_cast<std::int32_t>(adjacency.run_begin.size() - 1);
    }
    adjacency.run_begin.push_back(static_cast<std::int32_t>(adjacency.uses.size()));
    return adjacency;
}

template <int Dim> std::string describe_side(const typename Surface<Dim>::Facet& facet, int slot) {
    if constexpr (Dim == 3)
        return fmt::format("edge ({}, {})", facet[static_cast<std::size_t>(slot)] + 1,
                           facet[static_cast<std::size_t>((slot + 1) % 3)] + 1);
    else
        return fmt::format("vertex {}", facet[static_cast<std::size_t>(slot)] + 1);
}

ShellPartition find_shells(std::size_t facet_count, const SideAdjacency& adjacency) {
    DisjointSets sets(facet_count);
    for (std::size_t r = 0; r < adjacency.run_count(); ++r) {
        const auto run = adjacency.run(static_cast<std::int32_t>(r));
        for (std::size_t k = 1; k < run.size(); ++k) sets.unite(run[0].facet, run[k].facet);
    }
    ShellPartition partition;
    partition.facet_shell.assign(facet_count, -1);
    std::vector<std::int32_t> root_shell(facet_count, -1);
    for (std::size_t f = 0; f < facet_count; ++f) {
        const std::int32_t root = sets.find(static_cast<std::int32_t>(f));
        if (root_shell[root] < 0) {
            root_shell[root] = static_cast<std::int32_t>(partition.shell_facets.size());
            partition.shell_facets.emplace_back();
        }
        partition.facet_shell[f] = root_shell[root];
        partition.shell_facets[root_shell[root]].push_back(static_cast<std::int32_t>(f));
    }
    return partition;
}

std::vector<std::int32_t> components_of(const std::vector<std::int32_t>& facet_component,
                                        const std::vector<std::int32_t>& facets) {
    std::vector<std::int32_t> components;
    for (std::int32_t f : facets) components.push_back(facet_component[f]);
    std::sort(components.begin(), components.end());
    components.erase(std::unique(components.begin(), components.end()), components.end());
    return components;
}

template <int Dim>
double enclosed_volume_of(const Surface<Dim>& surface, const std::vector<std::int32_t>& facets) {
    if (facets.empty()) return 0.0;
    // About a vertex of the shell, as enclosed_volume does: small terms far from the origin.
    const Vec<Dim> origin = surface.vertices[surface.facets[facets.front()][0]];
    double sum = 0.0, carry = 0.0; // Neumaier
    for (std::int32_t i : facets) {
        const auto& f = surface.facets[i];
        double term;
        if constexpr (Dim == 3) {
            const Vec3 a = surface.vertices[f[0]] - origin;
            const Vec3 b = surface.vertices[f[1]] - origin;
            const Vec3 c = surface.vertices[f[2]] - origin;
            term = a.dot(b.cross(c)) / 6.0;
        } else {
            const Vec2 a = surface.vertices[f[0]] - origin;
            const Vec2 b = surface.vertices[f[1]] - origin;
            term = (a.x() * b.y() - a.y() * b.x()) / 2.0;
        }
        const double t = sum + term;
        carry += std::abs(sum) >= std::abs(term) ? (sum - t) + term : (term - t) + sum;
        sum = t;
    }
    return sum + carry;
}

template <int Dim> std::string quoted_component_names(const Surface<Dim>& surface,
                                                      const std::vector<std::int32_t>& components) {
    std::string text;
    for (std::int32_t c : components) {
        if (!text.empty()) text += ", ";
        text += fmt::format("'{}'", surface.components[c].name);
    }
    return text;
}

template <int Dim> void check_structure(const Surface<Dim>& surface, const std::string& source) {
    if (surface.facet_component.size() != surface.facets.size())
        throw InputError(fmt::format("{}: {} {} but {} component entries", source,
                                     surface.facets.size(), facets_word<Dim>(),
                                     surface.facet_component.size()));
    if (surface.vertices.size() > static_cast<std::size_t>(INT32_MAX))
        throw InputError(fmt::format("{}: too many vertices", source));
    for (std::size_t f = 0; f < surface.facets.size(); ++f) {
        const std::int32_t c = surface.facet_component[f];
        if (c < 0 || static_cast<std::size_t>(c) >= surface.components.size())
            throw InputError(fmt::format("{}: {} {}: component index {} out of range ({} "
                                         "components)",
                                         source, facet_word<Dim>(), f + 1, c,
                                         surface.components.size()));
        for (std::int32_t v : surface.facets[f])
            if (v < 0 || static_cast<std::size_t>(v) >= surface.vertices.size())
                throw InputError(fmt::format("{}: component '{}': {} {}: vertex index {} out of "
                                             "range ({} vertices)",
                                             source, surface.components[c].name, facet_word<Dim>(),
                                             f + 1, v + 1, surface.vertices.size()));
    }
}

template SideAdjacency build_side_adjacency(const Surface<2>&);
template SideAdjacency build_side_adjacency(const Surface<3>&);
template int side_direction<2>(const Surface<2>::Facet&, int);
template int side_direction<3>(const Surface<3>::Facet&, int);
template std::string describe_side<2>(const Surface<2>::Facet&, int);
template std::string describe_side<3>(const Surface<3>::Facet&, int);
template double enclosed_volume_of(const Surface<2>&, const std::vector<std::int32_t>&);
template double enclosed_volume_of(const Surface<3>&, const std::vector<std::int32_t>&);
template std::string quoted_component_names(const Surface<2>&, const std::vector<std::int32_t>&);
template std::string quoted_component_names(const Surface<3>&, const std::vector<std::int32_t>&);
template void check_structure(const Surface<2>&, const std::string&);
template void check_structure(const Surface<3>&, const std::string&);

} // namespace cartwheel::detail
