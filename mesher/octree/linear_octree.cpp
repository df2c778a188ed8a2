// The linear octree: sorted leaf codes, binary and galloping searches, face neighbours.
#include "mesher/octree/linear_octree.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <tbb/parallel_sort.h>

namespace cartwheel {

std::size_t locate_sorted(std::span<const std::uint64_t> codes, std::size_t hint,
                          std::uint64_t code_value) {
    constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
    const std::size_t n = codes.size();
    if (n == 0) return npos;
    hint = std::min(hint, n - 1);
    std::size_t lo = 0, hi = n; // answer + 1 lies in [lo, hi]: codes[lo-1] <= code < codes[hi]
    if (codes[hint] <= code_value) {
        std::size_t step = 1;
        lo = hint + 1;
        while (lo < n && codes[lo] <= code_value) {
            hint = lo;
            lo = hint + step;
            step *= 2;
        }
        hi = std::min(lo, n);
        lo = hint + 1;
    } else {
        std::size_t step = 1;
        hi = hint;
        while (true) {
            if (hi < step) {
                lo = 0;
                break;
            }
            const std::size_t probe = hi - step;
            if (codes[probe] <= code_value) {
                lo = probe + 1;
                break;
            }
            hi = probe;
            step *= 2;
        }
    }
    const auto first = codes.begin() + static_cast<std::ptrdiff_t>(lo);
    const auto last = codes.begin() + static_cast<std::ptrdiff_t>(hi);
    const auto it = std::upper_bound(first, last, code_value);
    return it == codes.begin() ? npos : static_cast<std::size_t>(it - codes.begin()) - 1;
}

template <int Dim>
LinearOctree<Dim>::LinearOctree(const KeySpace<Dim>& keys, std::vector<std::uint64_t> codes,
                                std::vector<std::uint8_t> levels)
    : m_keys(keys), m_codes(std::move(codes)), m_levels(std::move(levels)) {
    if (m_codes.size() != m_levels.size())
        throw std::logic_error("LinearOctree: codes and levels differ in length");
    for (std::size_t i = 1; i < m_codes.size(); ++i)
        if (m_codes[i] <= (m_codes[i - 1] | m_keys.span_mask(m_levels[i - 1])))
            throw std::logic_error(fmt::format(
                "LinearOctree: leaves {} and {} overlap or are out of order", i - 1, i));
}

template <int Dim> LinearOctree<Dim>
LinearOctree<Dim>::from_keys(const KeySpace<Dim>& keys, std::vector<CellKey<Dim>> leaves) {
    std::vector<std::pair<std::uint64_t, std::uint8_t>> sorted(leaves.size());
    for (std::size_t i = 0; i < leaves.size(); ++i) {
        if (!keys.valid(leaves[i])) throw std::logic_error("LinearOctree::from_keys: invalid key");
        sorted[i] = {keys.code(leaves[i]), static_cast<std::uint8_t>(leaves[i].level)};
    }
    tbb::parallel_sort(sorted.begin(), sorted.end());
    std::vector<std::uint64_t> codes(sorted.size());
    std::vector<std::uint8_t> levels(sorted.size());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        codes[i] = sorted[i].first;
        levels[i] = sorted[i].second;
    }
    return LinearOctree(keys, std::move(codes), std::move(levels));
}

template <int Dim>
LinearOctree<Dim> LinearOctree<Dim>::uniform(const KeySpace<Dim>& keys, int level) {
    std::size_t n = 1;
    for (int a = 0; a < Dim; ++a) n *= keys.cells_along(a, level);
    std::vector<CellKey<Dim>> leaves;
    leaves.reserve(n);
    CellKey<Dim> k;
    k.level = level;
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t rest = i;
        for (int a = 0; a < Dim; ++a) {
            const auto along = keys.cells_along(a, level);
            k.coords[static_cast<std::size_t>(a)] = static_cast<std::uint32_t>(rest % along);
            rest /= along;
        }
        leaves.push_back(k);
    }
    return from_keys(keys, std::move(leaves));
}

template <int Dim> std::size_t LinearOctree<Dim>::locate(std::uint64_t code_value) const {
    const auto it = std::upper_bound(m_codes.begin(), m_codes.end(), code_value);
    return it == m_codes.begin() ? npos : static_cast<std::size_t>(it - m_codes.begin()) - 1;
}

template <int Dim>
std::size_t LinearOctree<Dim>::locate_from(std::size_t hint, std::uint64_t code_value) const {
    return locate_sorted(m_codes, hint, code_value);
}

template <int Dim> std::size_t LinearOctree<Dim>::find(const CellKey<Dim>& key) const {
    return find_from(m_codes.size() / 2, key);
}

template <int Dim>
std::size_t LinearOctree<Dim>::find_from(std::size_t hint, const CellKey<Dim>& key) const {
    const std::uint64_t c = m_keys.code(key);
    const std::size_t i = locate_from(hint, c);
    if (i == npos || m_levels[i] > key.level) return npos;
    return c <= (m_codes[i] | m_keys.span_mask(m_levels[i])) ? i : npos;
}

template <int Dim>
std::size_t LinearOctree<Dim>::leaf_at(const Grid<Dim>& grid, const Vec<Dim>& point) const {
    const auto key = grid.key_at(point, m_keys.max_level());
    return key ? find(*key) : npos;
}

template <int Dim>
std::pair<std::size_t, std::size_t> LinearOctree<Dim>::range_inside(const CellKey<Dim>& key) const {
    const std::uint64_t c = m_keys.code(key);
    const auto first = std::lower_bound(m_codes.begin(), m_codes.end(), c);
    if (first != m_codes.end() && *first == c &&
        m_levels[static_cast<std::size_t>(first - m_codes.begin())] < key.level)
        return {0, 0}; // a coarser leaf contains the key
    const auto last = std::upper_bound(first, m_codes.end(), c | m_keys.span_mask(key.level));
    return {static_cast<std::size_t>(first - m_codes.begin()),
            static_cast<std::size_t>(last - m_codes.begin())};
}

template <int Dim> void LinearOctree<Dim>::face_neighbours(std::size_t leaf, int face,
                                                           std::vector<std::size_t>& out) const {
    out.clear();
    const auto n = m_keys.face_neighbour(key(leaf), face);
    if (!n) return;
    const std::size_t j = find_from(leaf, *n);
    if (j != npos) {
        out.push_back(j);
        return;
    }
    // Refined beyond the leaf's level: the leaves inside n on the side facing the leaf.
    const auto [first, last] = range_inside(*n);
    const auto axis = static_cast<std::size_t>(face / 2);
    const bool above = face % 2 == 1; // n lies on the upper side of the leaf
    for (std::size_t m = first; m < last; ++m) {
        const CellKey<Dim> k = key(m);
        const int shift = k.level - n->level;
        const std::uint64_t c = n->coords[axis];
        const std::uint64_t touching = above ? c << shift : ((c + 1) << shift) - 1;
        if (k.coords[axis] == touching) out.push_back(m);
    }
}

template <int Dim> std::string LinearOctree<Dim>::check(bool complete) const {
    __extension__ using Wide = unsigned __int128; // a complete 2D tree covers 2^64 codes
    Wide covered = 0;
    for (std::size_t i = 0; i < m_codes.size(); ++i) {
        const CellKey<Dim> k = key(i);
        if (!m_keys.valid(k) || m_keys.code(k) != m_codes[i])
            return fmt::format("leaf {}: code {:#x} at level {} is not a valid key", i, m_codes[i],
                               m_levels[i]);
        if (i > 0 && m_codes[i] <= (m_codes[i - 1] | m_keys.span_mask(m_levels[i - 1])))
            return fmt::format("leaves {} and {} overlap or are out of order", i - 1, i);
        covered += Wide{m_keys.span_mask(m_levels[i])} + 1;
    }
    if (complete) {
        Wide root = Wide{m_keys.span_mask(0)} + 1, domain = 1;
        for (int a = 0; a < Dim; ++a)
            domain *= static_cast<Wide>(m_keys.root_cells()[static_cast<std::size_t>(a)]);
        if (covered != root * domain) return "the leaves do not cover every root cell";
    }
    return {};
}

template <int Dim> std::vector<std::size_t> LinearOctree<Dim>::level_counts() const {
    std::vector<std::size_t> counts;
    for (std::uint8_t l : m_levels) {
        if (l >= counts.size()) counts.resize(l + 1u, 0);
        ++counts[l];
    }
    return counts;
}

template class LinearOctree<2>;
template class LinearOctree<3>;

} // namespace cartwheel
