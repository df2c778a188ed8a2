// surface_union: the dimension-independent part (which shells overlap, grouping into
// operands, assembly, checks, log). The Boolean itself is in union_2d.cpp / union_3d.cpp.
#include "mesher/surface/union.hpp"

#include "common/core/error.hpp"
#include "common/geometry/checks.hpp"
#include "mesher/surface/fp_environment.hpp"
#include "mesher/surface/rounding_repair.hpp"
#include "mesher/surface/shells.hpp"
#include "mesher/surface/union_boolean.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <numeric>
#include <set>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace cartwheel {

namespace {

constexpr const char* facets_word(int dim) { return dim == 3 ? "triangles" : "segments"; }

/// "'body', 'tail_1'": the components present in `shell_list`.
template <int Dim> std::string component_names(const Surface<Dim>& s, const ShellSet<Dim>& shells,
                                               const std::vector<std::int32_t>& shell_list) {
    std::set<std::int32_t> comps;
    for (std::int32_t sh : shell_list)
        for (std::int32_t f : shells.shell_facets[sh]) comps.insert(s.facet_component[f]);
    std::string text;
    for (std::int32_t c : comps) {
        if (!text.empty()) text += ", ";
        text += fmt::format("'{}'", s.components[c].name);
    }
    return text;
}

/// Appends `part` (same components table as `out`) to `out`.
template <int Dim> void append_part(Surface<Dim>& out, const Surface<Dim>& part) {
    const auto offset = static_cast<std::int32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (auto f : part.facets) {
        for (auto& v : f) v += offset;
        out.facets.push_back(f);
    }
    out.facet_component.insert(out.facet_component.end(), part.facet_component.begin(),
                               part.facet_component.end());
}

/// Splits the shells of a group into operands: shells of one batch pairwise do not overlap,
/// so each batch is one valid CGAL operand and the group needs (batches - 1) Booleans (RM-1:
/// the body, then all seven fins at once). Greedy colouring, largest shells first, so a body
/// with many fins is alone in the first batch.
template <int Dim> std::vector<std::vector<std::int32_t>>
operand_batches(const ShellSet<Dim>& shells, std::vector<std::int32_t> group,
                const std::vector<std::vector<std::int32_t>>& neighbours) {
    std::stable_sort(group.begin(), group.end(), [&](std::int32_t a, std::int32_t b) {
        return shells.shell_facets[a].size() > shells.shell_facets[b].size();
    });
    std::vector<std::vector<std::int32_t>> batches;
    std::vector<std::int32_t> batch_of(shells.size(), -1);
    for (std::int32_t sh : group) {
        std::size_t k = 0;
        for (;; ++k) {
            bool clash = false;
            for (std::int32_t other : neighbours[sh])
                if (batch_of[other] == static_cast<std::int32_t>(k)) clash = true;
            if (!clash) break;
        }
        if (k == batches.size()) batches.emplace_back();
        batches[k].push_back(sh);
        batch_of[sh] = static_cast<std::int32_t>(k);
    }
    return batches;
}

/// Removes the shells of negative enclosed volume (sealed voids) from `merged`; returns how
/// many were removed.
template <int Dim> std::size_t drop_voids(Surface<Dim>& merged) {
    const ShellSet<Dim> parts = find_shells(merged);
    std::vector<std::int32_t> kept;
    std::size_t voids = 0;
    for (const auto& facets : parts.shell_facets) {
        if (enclosed_volume(extract_facets(merged, facets)) < 0.0) {
            ++voids;
            continue;
        }
        kept.insert(kept.end(), facets.begin(), facets.end());
    }
    if (voids > 0) {
        std::sort(kept.begin(), kept.end());
        merged = extract_facets(merged, kept);
    }
    return voids;
}

/// A group's rounded union after the repair (rounding_repair.hpp), with what was done.
template <int Dim> struct Repaired {
    surface_detail::MergedShells<Dim> merged;
    surface_detail::RoundingRepair repair;
    std::size_t voids = 0; ///< enclosed voids dropped
    std::string error;     ///< "" or why the repaired union still fails check_surface
};

/// The exact repair (nothing moves), then check_surface (`options`); only if that fails, the
/// snapping repair of features below round-off on the same rounded union, and the check again.
template <int Dim> Repaired<Dim> repair_and_check(const surface_detail::MergedShells<Dim>& merged,
                                                  const SurfaceCheckOptions& options) {
    Repaired<Dim> out;
    std::string first_problem;
    for (const bool snap : {false, true}) {
        out.merged = merged;
        {
            surface_detail::ScopedLibraryFpEnv fp(surface_detail::Denormals::keep);
            out.repair =
                surface_detail::repair_rounding(out.merged.surface, out.merged.rounded, snap);
        }
        out.voids = drop_voids(out.merged.surface);
        try {
            surface_detail::ScopedLibraryFpEnv fp(surface_detail::Denormals::keep);
            check_surface(out.merged.surface, "surface union", options);
            return out;
        } catch (const InputError& e) {
            if (!snap) {
                first_problem = e.what();
                continue;
            }
            out.error = fmt::format("{} (and still after repairing {}: {})", first_problem,
                                    out.repair.describe(Dim), e.what());
        }
    }
    return out;
}

/// True if two vertices of `s` have the same coordinates.
template <int Dim> bool has_coincident_vertices(const Surface<Dim>& s) {
    std::vector<Vec<Dim>> sorted = s.vertices;
    std::sort(sorted.begin(), sorted.end(), [](const Vec<Dim>& a, const Vec<Dim>& b) {
        return std::lexicographical_compare(a.data(), a.data() + Dim, b.data(), b.data() + Dim);
    });
    return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

/// repair_and_check. A union split along contacts (not `merged.manifold`) touches itself at
/// coincident vertices there, which the check then allows (SurfaceCheckOptions). So may a
/// manifold union whose shell touches itself at a point (CGAL splits that vertex); it is
/// checked so only after failing the strict check, so that no union valid before changes.
template <int Dim> Repaired<Dim> repair_union(const surface_detail::MergedShells<Dim>& merged) {
    SurfaceCheckOptions options;
    options.allow_contact_at_coincident_vertices = !merged.manifold;
    Repaired<Dim> out = repair_and_check(merged, options);
    if (out.error.empty() || !merged.manifold || !has_coincident_vertices(merged.surface))
        return out;
    options.allow_contact_at_coincident_vertices = true;
    Repaired<Dim> touching = repair_and_check(merged, options);
    return touching.error.empty() ? touching : out;
}

} // namespace

template <int Dim> Surface<Dim> surface_union(const Surface<Dim>& surface) {
    const auto start = std::chrono::steady_clock::now();
    const ShellSet<Dim> shells = find_shells(surface);
    const auto n = static_cast<std::int32_t>(shells.size());
    surface_detail::ShellBoolean<Dim> boolean(surface, shells);

    // Overlap graph: boxes first (cheap), CGAL's exact test only where the boxes meet.
    std::vector<std::vector<std::int32_t>> neighbours(static_cast<std::size_t>(n));
    std::vector<std::int32_t> group_of(static_cast<std::size_t>(n));
    std::iota(group_of.begin(), group_of.end(), 0);
    const auto root = [&](std::int32_t i) {
        while (group_of[i] != i) i = group_of[i];
        return i;
    };
    for (std::int32_t a = 0; a < n; ++a)
        for (std::int32_t b = a + 1; b < n; ++b) {
            if (!boxes_overlap(shells.shell_bounds[a], shells.shell_bounds[b])) continue;
            if (!boolean.overlap(a, b)) continue;
            neighbours[a].push_back(b);
            neighbours[b].push_back(a);
            const std::int32_t ra = root(a), rb = root(b);
            group_of[std::max(ra, rb)] = std::min(ra, rb);
        }
    std::vector<std::vector<std::int32_t>> groups(static_cast<std::size_t>(n));
    for (std::int32_t sh = 0; sh < n; ++sh) groups[root(sh)].push_back(sh);

    std::vector<std::int32_t> unchanged_facets;
    std::vector<std::vector<std::int32_t>> merged_groups;
    for (const auto& g : groups) {
        if (g.size() == 1)
            unchanged_facets.insert(unchanged_facets.end(), shells.shell_facets[g[0]].begin(),
                                    shells.shell_facets[g[0]].end());
        else if (g.size() > 1)
            merged_groups.push_back(g);
    }
    if (merged_groups.empty()) {
        spdlog::info("surface union: {} shell(s), none overlaps another: surface unchanged", n);
        return surface;
    }
    std::sort(unchanged_facets.begin(), unchanged_facets.end());
    Surface<Dim> out = extract_facets(surface, unchanged_facets);

    // Input vertices of overlapping shells within round-off of each other made one point
    // (weld_shells); the Booleans then see those points as shared, exactly.
    // Groups share no shell, so each group's moves read the input's coordinates.
    Surface<Dim> welded;
    bool any_weld = false;
    const auto weld_start = std::chrono::steady_clock::now();
    std::vector<std::string> weld_notes(merged_groups.size()); // for the errors below
    for (std::size_t g = 0; g < merged_groups.size(); ++g) {
        const auto& group = merged_groups[g];
        const surface_detail::WeldReport weld =
            surface_detail::weld_shells(surface, shells, group, neighbours);
        if (weld.moves.empty()) continue;
        weld_notes[g] = fmt::format(" ({} input vertex(es) welded within round-off onto another "
                                    "component's, by at most {:.2g})",
                                    weld.moves.size(), weld.largest);
        if (!any_weld) welded = surface;
        any_weld = true;
        for (const auto& [v, target] : weld.moves) welded.vertices[v] = surface.vertices[target];
        spdlog::info("surface union of components {}: {} input vertex(es) within round-off of a "
                     "vertex of another component welded onto it (by at most {:.2g})",
                     component_names(surface, shells, group), weld.moves.size(), weld.largest);
    }
    spdlog::debug(
        "surface union: weld test in {:.3f} s",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - weld_start).count());
    std::unique_ptr<surface_detail::ShellBoolean<Dim>> welded_boolean =
        any_weld ? std::make_unique<surface_detail::ShellBoolean<Dim>>(welded, shells) : nullptr;
    surface_detail::ShellBoolean<Dim>& united = welded_boolean ? *welded_boolean : boolean;

    for (std::size_t g = 0; g < merged_groups.size(); ++g) {
        const auto& group = merged_groups[g];
        const auto batches = operand_batches(shells, group, neighbours);
        const auto boolean_start = std::chrono::steady_clock::now();
        surface_detail::MergedShells<Dim> merged;
        try {
            merged = united.unite(batches);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{} (components {}){}", e.what(),
                                         component_names(surface, shells, group), weld_notes[g]));
        }
        const auto check_start = std::chrono::steady_clock::now();
        const std::string names = component_names(surface, shells, group);
        if (!merged.manifold && Dim == 3)
            spdlog::info("surface union of components {}: shells touch along an edge or at a "
                         "point; united by exact classification and split there, one copy per "
                         "fluid wedge ({} edge(s) of four or more triangles, {} extra vertex "
                         "copies)",
                         names, merged.contact_edges, merged.contact_vertices);
        if (!merged.manifold && Dim == 2)
            spdlog::info("surface union of components {}: shells touch at {} point(s); the "
                         "union's loops pass there twice, one vertex per fluid wedge",
                         names, merged.contact_vertices);
        Repaired<Dim> result = repair_union(merged);
        if (!result.error.empty())
            throw InputError(
                fmt::format("surface union of components {}: the result, after rounding its {} new "
                            "vertices to double, is invalid: {}{}",
                            names, result.merged.new_vertices, result.error, weld_notes[g]));
        merged = std::move(result.merged);
        const surface_detail::RoundingRepair& repair = result.repair;
        const std::size_t voids = result.voids;
        if (repair.degenerate > 0 || repair.acted())
            spdlog::info("surface union of components {}: rounding its {} new vertices to double "
                         "left {}",
                         names, merged.new_vertices, repair.describe(Dim));
        const auto check_end = std::chrono::steady_clock::now();
        std::size_t input_facets = 0;
        for (std::int32_t sh : group) input_facets += shells.shell_facets[sh].size();
        spdlog::info("surface union: merged {} overlapping shells (components {}) in {} "
                     "Boolean(s): {} {} -> {}, {} new vertices on the intersection curves "
                     "(rounded to double){}; Boolean {:.2f} s, check after rounding {:.2f} s",
                     group.size(), names, batches.size() - 1, input_facets, facets_word(Dim),
                     merged.surface.facets.size(), merged.new_vertices,
                     voids > 0 ? fmt::format(", {} enclosed void(s) dropped", voids) : "",
                     std::chrono::duration<double>(check_start - boolean_start).count(),
                     std::chrono::duration<double>(check_end - check_start).count());
        append_part(out, merged.surface);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spdlog::info("surface union: {} shells -> {} {} in {:.2f} s", n, out.facets.size(),
                 facets_word(Dim), seconds);
    return out;
}

template Surface<2> surface_union(const Surface<2>&);
template Surface<3> surface_union(const Surface<3>&);

} // namespace cartwheel
