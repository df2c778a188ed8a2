#include "remap/weights/matching.hpp"

#include "common/core/error.hpp"
#include "common/mesh/cell_key.hpp"

#include <limits>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

/// A leaf of one mesh: its Morton code range and its control volumes [first, end).
struct Leaf {
    std::uint64_t code = 0;
    std::uint64_t last = 0;
    int level = 0;
    std::int32_t first = 0, end = 0;
    bool uncut = false; ///< one region, not cut
};

template <int Dim> std::vector<Leaf> leaves_of(const CartesianMesh<Dim>& m, const char* which) {
    std::array<int, Dim> roots{};
    for (int a = 0; a < Dim; ++a) roots[a] = m.root_cells[a];
    const KeySpace<Dim> keys(roots);
    std::vector<Leaf> leaves;
    const std::size_t n = m.cell_count();
    leaves.reserve(n);
    if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        throw InputError(fmt::format("mesh {}: {} cells exceed 32-bit indices", which, n));
    for (std::size_t i = 0; i < n;) {
        std::size_t e = i + 1;
        while (e < n && m.morton[e] == m.morton[i] && m.level[e] == m.level[i]) ++e;
        if (m.level[i] > keys.max_level())
            throw InputError(fmt::format("mesh {}: cell {} has level {} beyond the grid's {}",
                                         which, i, m.level[i], keys.max_level()));
        Leaf leaf;
        leaf.code = m.morton[i];
        leaf.last = m.morton[i] | keys.span_mask(m.level[i]);
        leaf.level = m.level[i];
        leaf.first = static_cast<std::int32_t>(i);
        leaf.end = static_cast<std::int32_t>(e);
        leaf.uncut = e == i + 1 && (m.flags[i] & (cell_cut | cell_split)) == 0;
        if (!leaves.empty() && leaf.code <= leaves.back().last)
            throw InputError(fmt::format("mesh {}: cell {} is not in Morton order or overlaps "
                                         "the leaf before it",
                                         which, i));
        leaves.push_back(leaf);
        i = e;
    }
    return leaves;
}

/// Leaves [first, end) tile the box of `outer` (consecutive code ranges from its first code
/// to its last), all of them uncut.
bool tiles_uncut(const std::vector<Leaf>& leaves, std::size_t first, std::size_t end,
                 const Leaf& outer) {
    std::uint64_t next = outer.code;
    for (std::size_t k = first; k < end; ++k) {
        if (!leaves[k].uncut || leaves[k].code != next) return false;
        if (leaves[k].last == outer.last) return k + 1 == end;
        next = leaves[k].last + 1;
    }
    return false;
}

double squared_distance(const auto& a, const auto& b) {
    double d = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
    return d;
}

} // namespace

template <int Dim> bool same_grid(const CartesianMesh<Dim>& from, const CartesianMesh<Dim>& to) {
    return from.lo == to.lo && from.hi == to.hi && from.root_cells == to.root_cells;
}

template <int Dim>
std::vector<LeafGroup> leaf_groups(const CartesianMesh<Dim>& from, const CartesianMesh<Dim>& to) {
    const std::vector<Leaf> a = leaves_of(from, "n");
    const std::vector<Leaf> b = leaves_of(to, "n+1");
    std::vector<LeafGroup> groups;
    groups.reserve(std::max(a.size(), b.size()));
    const auto from_cells = static_cast<std::int32_t>(from.cell_count());
    const auto to_cells = static_cast<std::int32_t>(to.cell_count());
    std::size_t ia = 0, ib = 0;
    // The merge consumes, at every step, the leaf whose range starts first; a leaf of the
    // other mesh overlapping it then lies inside it or contains it (linear octrees).
    while (ia < a.size() || ib < b.size()) {
        LeafGroup g;
        if (ib == b.size() || (ia < a.size() && a[ia].last < b[ib].code)) {
            const std::int32_t at = ib < b.size() ? b[ib].first : to_cells;
            g = {a[ia].first, a[ia].end, at, at, GroupKind::from_only, false};
            ++ia;
        } else if (ia == a.size() || b[ib].last < a[ia].code) {
            const std::int32_t at = ia < a.size() ? a[ia].first : from_cells;
            g = {at, at, b[ib].first, b[ib].end, GroupKind::to_only, false};
            ++ib;
        } else if (a[ia].level == b[ib].level) {
            g = {a[ia].first,          a[ia].end,
                 b[ib].first,          b[ib].end,
                 GroupKind::same_leaf, a[ia].uncut && b[ib].uncut};
            ++ia;
            ++ib;
        } else if (a[ia].level < b[ib].level) {
            const std::size_t first = ib;
            while (ib < b.size() && b[ib].code <= a[ia].last) ++ib;
            g = {a[ia].first,
                 a[ia].end,
                 b[first].first,
                 b[ib - 1].end,
                 GroupKind::from_coarser,
                 a[ia].uncut && tiles_uncut(b, first, ib, a[ia])};
            ++ia;
        } else {
            const std::size_t first = ia;
            while (ia < a.size() && a[ia].code <= b[ib].last) ++ia;
            g = {a[first].first,        a[ia - 1].end,
                 b[ib].first,           b[ib].end,
                 GroupKind::to_coarser, b[ib].uncut && tiles_uncut(a, first, ia, b[ib])};
            ++ib;
        }
        groups.push_back(g);
    }
    return groups;
}

template <int Dim> CellPools assign_pools(const std::vector<LeafGroup>& groups,
                                          const CartesianMesh<Dim>& from,
                                          const CartesianMesh<Dim>& to) {
    CellPools pools;
    pools.from.assign(from.cell_count(), no_pool);
    pools.to.assign(to.cell_count(), no_pool);
    pools.from_group.assign(from.cell_count(), -1);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, groups.size(), 1024),
        [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t gi = range.begin(); gi != range.end(); ++gi) {
                const LeafGroup& g = groups[gi];
                for (std::int32_t i = g.from_first; i < g.from_end; ++i)
                    pools.from_group[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(gi);
                const std::int32_t nf = g.from_end - g.from_first;
                const std::int32_t nt = g.to_end - g.to_first;
                if (nf == 0 || nt == 0) continue; // every cell of the group is swept
                // The many side: more cells; a tie goes to the finer leaves (mesh n+1 for the
                // same key).
                const bool to_is_many = nt > nf || (nt == nf && g.kind != GroupKind::to_coarser);
                const auto& many = to_is_many ? to : from;
                const auto& few = to_is_many ? from : to;
                auto& many_pool = to_is_many ? pools.to : pools.from;
                auto& few_pool = to_is_many ? pools.from : pools.to;
                const std::int32_t many_first = to_is_many ? g.to_first : g.from_first;
                const std::int32_t many_end = to_is_many ? g.to_end : g.from_end;
                const std::int32_t few_first = to_is_many ? g.from_first : g.to_first;
                const std::int32_t few_end = to_is_many ? g.from_end : g.to_end;
                const std::int64_t few_side = to_is_many ? 0 : 1;
                for (std::int32_t c = many_first; c < many_end; ++c) {
                    std::int32_t best = few_first;
                    if (few_end - few_first > 1) {
                        double best_d = std::numeric_limits<double>::infinity();
                        for (std::int32_t f = few_first; f < few_end; ++f) {
                            const double d =
                                squared_distance(many.centroid[static_cast<std::size_t>(c)],
                                                 few.centroid[static_cast<std::size_t>(f)]);
                            if (d < best_d) {
                                best_d = d;
                                best = f;
                            }
                        }
                    }
                    const std::int64_t id = 2 * static_cast<std::int64_t>(best) + few_side;
                    many_pool[static_cast<std::size_t>(c)] = id;
                    few_pool[static_cast<std::size_t>(best)] = id;
                }
            }
        });
    return pools;
}

template bool same_grid(const CartesianMesh<2>&, const CartesianMesh<2>&);
template bool same_grid(const CartesianMesh<3>&, const CartesianMesh<3>&);
template std::vector<LeafGroup> leaf_groups(const CartesianMesh<2>&, const CartesianMesh<2>&);
template std::vector<LeafGroup> leaf_groups(const CartesianMesh<3>&, const CartesianMesh<3>&);
template CellPools assign_pools(const std::vector<LeafGroup>&, const CartesianMesh<2>&,
                                const CartesianMesh<2>&);
template CellPools assign_pools(const std::vector<LeafGroup>&, const CartesianMesh<3>&,
                                const CartesianMesh<3>&);

} // namespace cartwheel
