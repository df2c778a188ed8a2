#include "mesher/agglomerate.hpp"

#include "common/core/disjoint_sets.hpp"

#include <array>
#include <stdexcept>

namespace cartwheel {

Agglomeration agglomerate(std::span<const std::uint64_t> group_key,
                          std::span<const std::array<std::int32_t, 2>> face_cells) {
    const std::size_t n = group_key.size();
    DisjointSets sets(n);
    for (const auto& [owner, neighbour] : face_cells) {
        if (neighbour < 0) continue;
        if (owner < 0 || static_cast<std::size_t>(owner) >= n ||
            static_cast<std::size_t>(neighbour) >= n)
            throw std::invalid_argument("agglomerate: face cell index out of range");
        if (group_key[static_cast<std::size_t>(owner)] ==
            group_key[static_cast<std::size_t>(neighbour)])
            sets.unite(owner, neighbour);
    }
    Agglomeration out;
    out.parent.assign(n, -1);
    std::vector<std::int32_t> coarse_of_root(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const auto root = static_cast<std::size_t>(sets.find(static_cast<std::int32_t>(i)));
        if (coarse_of_root[root] < 0) coarse_of_root[root] = out.coarse_count++;
        out.parent[i] = coarse_of_root[root];
    }
    return out;
}

std::vector<double> sum_to_coarse(const Agglomeration& agglomeration,
                                  std::span<const double> fine) {
    if (fine.size() != agglomeration.parent.size())
        throw std::invalid_argument("sum_to_coarse: size differs from the agglomeration");
    std::vector<double> coarse(static_cast<std::size_t>(agglomeration.coarse_count), 0.0);
    for (std::size_t i = 0; i < fine.size(); ++i)
        coarse[static_cast<std::size_t>(agglomeration.parent[i])] += fine[i];
    return coarse;
}

} // namespace cartwheel
