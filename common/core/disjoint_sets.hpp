#pragma once
/// \file
/// Union-find over 0 .. n-1 with path halving. The root of a set is its smallest element, so
/// numbering sets in order of first appearance is numbering them by their smallest element
/// (shells by their lowest facet, coarse cells by their first fine cell): results do not
/// depend on the order of the unions.

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace cartwheel {

class DisjointSets {
  public:
    explicit DisjointSets(std::size_t n) : m_parent(n) {
        std::iota(m_parent.begin(), m_parent.end(), 0);
    }
    /// The smallest element of the set of `x`.
    std::int32_t find(std::int32_t x) {
        while (m_parent[static_cast<std::size_t>(x)] != x) {
            std::int32_t& p = m_parent[static_cast<std::size_t>(x)];
            p = m_parent[static_cast<std::size_t>(p)];
            x = p;
        }
        return x;
    }
    void unite(std::int32_t a, std::int32_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (b < a) std::swap(a, b);
        m_parent[static_cast<std::size_t>(b)] = a;
    }
    std::size_t size() const { return m_parent.size(); }

  private:
    std::vector<std::int32_t> m_parent;
};

} // namespace cartwheel
