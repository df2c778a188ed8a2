// 2:1 face balance by a finest-to-coarsest ripple (see balance.hpp).
#include "mesher/octree/balance.hpp"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace cartwheel {

namespace {

/// A cell that must exist at the level being balanced, and the coarser leaf holding it.
struct Requirement {
    std::uint64_t leaf; ///< index of the leaf containing the cell
    std::uint64_t code; ///< code of the required cell
    auto operator<=>(const Requirement&) const = default;
};

/// Emits the leaves that replace `cell` when it is split just enough for every required
/// cell (codes in `required`, all inside `cell`, at level `level`) to exist.
template <int Dim> void split_towards(const KeySpace<Dim>& keys, const CellKey<Dim>& cell,
                                      std::span<const std::uint64_t> required, int level,
                                      std::vector<std::uint64_t>& codes,
                                      std::vector<std::uint8_t>& levels) {
    if (required.empty() || cell.level >= level) {
        codes.push_back(keys.code(cell));
        levels.push_back(static_cast<std::uint8_t>(cell.level));
        return;
    }
    auto first = required.begin();
    for (int k = 0; k < (1 << Dim); ++k) {
        const CellKey<Dim> child = cell.child(k);
        const std::uint64_t last = keys.last_code(child);
        const auto end = std::upper_bound(first, required.end(), last);
        split_towards(keys, child, std::span<const std::uint64_t>(first, end), level, codes,
                      levels);
        first = end;
    }
}

} // namespace

template <int Dim> std::vector<std::uint32_t> balance_faces(LinearOctree<Dim>& tree) {
    const KeySpace<Dim> keys = tree.keys();
    std::vector<std::uint32_t> origin(tree.size());
    std::iota(origin.begin(), origin.end(), 0u);
    const auto counts = tree.level_counts();
    const int finest = static_cast<int>(counts.size()) - 1;

    tbb::enumerable_thread_specific<std::vector<Requirement>> found;
    for (int level = finest; level >= 2; --level) {
        for (auto& v : found) v.clear();
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, tree.size(), 4096), [&](const auto& r) {
                auto& out = found.local();
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    if (tree.level(i) != level) continue;
                    const CellKey<Dim> k = tree.key(i);
                    const CellKey<Dim> parent = k.parent();
                    const int child = k.child_index();
                    // The child touches its parent's faces on its own side only; the siblings
                    // cover the others, so each requirement is found 2^(Dim-1) times at most.
                    for (int a = 0; a < Dim; ++a) {
                        const auto n = keys.face_neighbour(parent, 2 * a + ((child >> a) & 1));
                        if (!n) continue;
                        const std::uint64_t c = keys.code(*n);
                        const std::size_t j = tree.locate_from(i, c);
                        if (j == LinearOctree<Dim>::npos || tree.level(j) >= level - 1) continue;
                        if (c > (tree.code(j) | keys.span_mask(tree.level(j))))
                            continue; // not covered
                        out.push_back({j, c});
                    }
                }
            });
        std::vector<Requirement> all;
        for (auto& v : found) all.insert(all.end(), v.begin(), v.end());
        if (all.empty()) continue;
        tbb::parallel_sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());

        std::vector<std::uint64_t> codes;
        std::vector<std::uint8_t> levels;
        std::vector<std::uint32_t> new_origin;
        codes.reserve(tree.size() + all.size() * (1u << Dim));
        levels.reserve(codes.capacity());
        new_origin.reserve(codes.capacity());
        std::vector<std::uint64_t> required;
        std::size_t next = 0;
        for (std::size_t i = 0; i < tree.size(); ++i) {
            if (next == all.size() || all[next].leaf != i) {
                codes.push_back(tree.code(i));
                levels.push_back(static_cast<std::uint8_t>(tree.level(i)));
                new_origin.push_back(origin[i]);
                continue;
            }
            required.clear();
            for (; next < all.size() && all[next].leaf == i; ++next)
                required.push_back(all[next].code);
            const std::size_t before = codes.size();
            split_towards<Dim>(keys, tree.key(i), required, level - 1, codes, levels);
            new_origin.insert(new_origin.end(), codes.size() - before, origin[i]);
        }
        tree = LinearOctree<Dim>(keys, std::move(codes), std::move(levels));
        origin = std::move(new_origin);
    }
    return origin;
}

template <int Dim> bool is_face_balanced(const LinearOctree<Dim>& tree) {
    std::atomic<bool> balanced{true};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tree.size(), 1024), [&](const auto& r) {
        std::vector<std::size_t> neighbours;
        for (std::size_t i = r.begin(); i != r.end() && balanced.load(std::memory_order_relaxed);
             ++i)
            for (int f = 0; f < 2 * Dim; ++f) {
                tree.face_neighbours(i, f, neighbours);
                for (std::size_t j : neighbours)
                    if (std::abs(tree.level(i) - tree.level(j)) > 1)
                        balanced.store(false, std::memory_order_relaxed);
            }
    });
    return balanced.load();
}

template std::vector<std::uint32_t> balance_faces<2>(LinearOctree<2>&);
template std::vector<std::uint32_t> balance_faces<3>(LinearOctree<3>&);
template bool is_face_balanced<2>(const LinearOctree<2>&);
template bool is_face_balanced<3>(const LinearOctree<3>&);

} // namespace cartwheel
