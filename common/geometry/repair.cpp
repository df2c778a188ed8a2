// repair_surface: the safe, exact repairs, the same code for both dimensions.
#include "common/core/error.hpp"
#include "common/geometry/checks.hpp"
#include "common/geometry/detail/facet_adjacency.hpp"
#include "common/geometry/surface_cleanup.hpp"

#include <algorithm>
#include <deque>
#include <utility>

#include <fmt/format.h>

namespace cartwheel {

namespace {

using detail::facets_word;

template <int Dim> void flip(typename Surface<Dim>::Facet& facet) {
    // 3D: (a, b, c) -> (a, c, b); 2D: (a, b) -> (b, a).
    std::swap(facet[Dim - 2], facet[Dim - 1]);
}

template <int Dim> std::string shell_name(const Surface<Dim>& s, std::size_t shell,
                                          const std::vector<std::int32_t>& facets) {
    const auto components = detail::components_of(s.facet_component, facets);
    return fmt::format("shell {} (component{} {})", shell + 1, components.size() > 1 ? "s" : "",
                       detail::quoted_component_names(s, components));
}

/// Orients every region of `shell` (facets joined through sides used exactly twice) like the
/// majority of its facets, by breadth-first propagation from the region's first facet.
/// Returns the number of facets flipped; sets `orientable` false (and flips nothing in that
/// region) if a region cannot be oriented (a Moebius-like strip).
template <int Dim> std::size_t orient_shell(Surface<Dim>& s, const detail::SideAdjacency& adj,
                                            const std::vector<std::int32_t>& shell,
                                            std::vector<std::int8_t>& state,
                                            std::vector<std::int8_t>& sign, bool& orientable) {
    // state: 0 unvisited, +1 keep, -1 flip (relative to the region's seed).
    std::size_t flipped = 0;
    for (std::int32_t seed : shell) {
        if (state[seed] != 0) continue;
        std::vector<std::int32_t> region{seed};
        std::deque<std::int32_t> queue{seed};
        state[seed] = 1;
        bool consistent = true;
        while (!queue.empty()) {
            const std::int32_t f = queue.front();
            queue.pop_front();
            for (int k = 0; k < Dim; ++k) {
                const auto run = adj.run(
                    adj.side_run[Dim * static_cast<std::size_t>(f) + static_cast<std::size_t>(k)]);
                if (run.size() != 2) continue; // open or non-manifold: no neighbour to follow
                const detail::SideUse& mine =
                    run[0].facet == f && run[0].slot == k ? run[0] : run[1];
                const detail::SideUse& other = &mine == &run[0] ? run[1] : run[0];
                if (other.facet == f) continue;
                // The neighbour must traverse the side opposite to us once both are applied.
                const auto wanted = static_cast<std::int8_t>(
                    -mine.direction * state[f] == other.direction ? 1 : -1);
                if (state[other.facet] == 0) {
                    state[other.facet] = wanted;
                    region.push_back(other.facet);
                    queue.push_back(other.facet);
                } else if (state[other.facet] != wanted) {
                    consistent = false;
                }
            }
        }
        if (!consistent) {
            orientable = false;
            continue;
        }
        const auto minus = static_cast<std::size_t>(std::count_if(
            region.begin(), region.end(), [&](std::int32_t f) { return state[f] < 0; }));
        // Flip the minority: the orientation most of the region already has is kept.
        const std::int8_t to_flip = 2 * minus > region.size() ? 1 : -1;
        for (std::int32_t f : region)
            if (state[f] == to_flip) {
                flip<Dim>(s.facets[f]);
                sign[f] = static_cast<std::int8_t>(-sign[f]);
                ++flipped;
            }
    }
    return flipped;
}

/// Every side of the shell's facets used twice, in opposite directions once the flips made
/// since `adj` was built (sign -1) are applied.
template <int Dim> bool is_closed_and_oriented(const detail::SideAdjacency& adj,
                                               const std::vector<std::int32_t>& shell,
                                               const std::vector<std::int8_t>& sign) {
    for (std::int32_t f : shell)
        for (int k = 0; k < Dim; ++k) {
            const auto run = adj.run(
                adj.side_run[Dim * static_cast<std::size_t>(f) + static_cast<std::size_t>(k)]);
            if (run.size() != 2 ||
                run[0].direction * sign[run[0].facet] == run[1].direction * sign[run[1].facet])
                return false;
        }
    return true;
}

} // namespace

template <int Dim> RepairLog repair_surface(Surface<Dim>& surface) {
    detail::check_structure(surface, "repair_surface");
    RepairLog log;
    if (const std::size_t merged = merge_duplicate_vertices(surface))
        log.changes.push_back(fmt::format("merged {} duplicate vertices", merged));
    if (const std::size_t dropped = drop_duplicate_facets(surface))
        log.changes.push_back(fmt::format("dropped {} duplicate {}", dropped, facets_word<Dim>()));

    const detail::SideAdjacency adjacency = detail::build_side_adjacency(surface);
    const detail::ShellPartition partition = detail::find_shells(surface.facets.size(), adjacency);
    std::vector<std::int8_t> state(surface.facets.size(), 0);
    std::vector<std::int8_t> sign(surface.facets.size(), 1); // -1: flipped since `adjacency`
    for (std::size_t sh = 0; sh < partition.shell_facets.size(); ++sh) {
        const auto& shell = partition.shell_facets[sh];
        bool orientable = true;
        const std::size_t flipped =
            orient_shell(surface, adjacency, shell, state, sign, orientable);
        if (flipped > 0)
            log.changes.push_back(fmt::format("flipped {} {} of {} to match their neighbours",
                                              flipped, facets_word<Dim>(),
                                              shell_name(surface, sh, shell)));
        if (!orientable)
            log.changes.push_back(fmt::format("{} cannot be oriented consistently (left as is)",
                                              shell_name(surface, sh, shell)));
        // Turning a shell outward needs its volume, which only a closed, oriented shell has.
        if (!orientable || !is_closed_and_oriented<Dim>(adjacency, shell, sign)) continue;
        const double volume = detail::enclosed_volume_of(surface, shell);
        if (volume < 0.0) {
            for (std::int32_t f : shell) {
                flip<Dim>(surface.facets[f]);
                sign[f] = static_cast<std::int8_t>(-sign[f]);
            }
            log.changes.push_back(fmt::format("turned {} outward ({} {} flipped; enclosed {} was "
                                              "{:.6g})",
                                              shell_name(surface, sh, shell), shell.size(),
                                              facets_word<Dim>(), Dim == 3 ? "volume" : "area",
                                              volume));
        }
    }
    return log;
}

template RepairLog repair_surface(Surface<2>&);
template RepairLog repair_surface(Surface<3>&);

} // namespace cartwheel
