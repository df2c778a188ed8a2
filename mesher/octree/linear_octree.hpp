#pragma once
/// \file
/// A linear octree (quadtree in 2D): the leaves only, sorted by Morton code
/// (common/mesh/cell_key.hpp), no pointers. The storage order is the space-filling-curve order, the
/// unit of TBB (and later MPI) partitioning.
///
/// Storage: one 64-bit code and one 8-bit level per leaf (9 bytes per leaf, plus the vectors'
/// spare capacity). Keys are decoded on demand. Leaves are disjoint, so their codes are
/// distinct and sorting by code alone is the (code, level) order.
///
/// A *complete* octree's leaves cover every root cell; the mesher's octrees are complete.
/// Lookups below are exact for any set of disjoint leaves and say so when nothing is found.

#include "common/mesh/cell_key.hpp"
#include "common/mesh/grid.hpp"

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace cartwheel {

/// Index of the last element of the sorted `codes` that is <= `code` (npos-like
/// std::size_t(-1) if none), searching outward from `hint` (galloping, then binary search):
/// O(log distance). Shared by the octree and the mesher's per-level cell lists.
std::size_t locate_sorted(std::span<const std::uint64_t> codes, std::size_t hint,
                          std::uint64_t code);

template <int Dim> class LinearOctree {
  public:
    /// "No leaf".
    static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

    /// An empty octree over `keys`.
    explicit LinearOctree(const KeySpace<Dim>& keys) : m_keys(keys) {}
    /// Takes leaves given as codes and levels (codes strictly increasing, cells disjoint: a
    /// std::logic_error otherwise; the check is one linear pass).
    LinearOctree(const KeySpace<Dim>& keys, std::vector<std::uint64_t> codes,
                 std::vector<std::uint8_t> levels);
    /// The octree of the given (disjoint) leaf keys, sorted here.
    static LinearOctree from_keys(const KeySpace<Dim>& keys, std::vector<CellKey<Dim>> leaves);
    /// The complete octree of all level-`level` cells.
    static LinearOctree uniform(const KeySpace<Dim>& keys, int level);

    /// The key space the codes belong to.
    const KeySpace<Dim>& keys() const { return m_keys; }
    /// Number of leaves.
    std::size_t size() const { return m_codes.size(); }
    /// True without leaves.
    bool empty() const { return m_codes.empty(); }
    /// Morton code of leaf `leaf` (index in curve order, < size()).
    std::uint64_t code(std::size_t leaf) const { return m_codes[leaf]; }
    /// Level of leaf `leaf`.
    int level(std::size_t leaf) const { return m_levels[leaf]; }
    /// Key of leaf `leaf` (decoded from its code and level).
    CellKey<Dim> key(std::size_t leaf) const {
        return m_keys.decode(m_codes[leaf], m_levels[leaf]);
    }
    /// All codes, increasing (a view into the octree; valid while it lives unchanged).
    std::span<const std::uint64_t> codes() const { return m_codes; }
    /// All levels, in the order of codes() (a view, as codes()).
    std::span<const std::uint8_t> levels() const { return m_levels; }

    /// Index of the last leaf whose code is <= `code` (npos if none): the only leaf that can
    /// contain the finest-level cell of that code.
    std::size_t locate(std::uint64_t code) const;
    /// As locate(), searching outward from leaf `hint` (galloping): fast when the answer is
    /// near the hint in curve order, as for neighbours.
    std::size_t locate_from(std::size_t hint, std::uint64_t code) const;
    /// The leaf equal to `key` or containing it (npos if `key` is refined further or not
    /// covered).
    std::size_t find(const CellKey<Dim>& key) const;
    /// As find(), searching outward from leaf `hint` (fast for a nearby key).
    std::size_t find_from(std::size_t hint, const CellKey<Dim>& key) const;
    /// The leaf containing `point` (geometry units) under the grid's half-open point rule
    /// (grid.hpp), or npos outside the root box. `grid` must be the grid of this tree's keys.
    std::size_t leaf_at(const Grid<Dim>& grid, const Vec<Dim>& point) const;
    /// Index range [first, last) of the leaves lying inside `key` (empty if `key` lies inside
    /// a coarser leaf or is not covered).
    std::pair<std::size_t, std::size_t> range_inside(const CellKey<Dim>& key) const;

    /// Face neighbours of `leaf` across `face` (2 axis + side), appended to `out` after
    /// clearing it, in curve order: one leaf of the same or a coarser level, or the finer
    /// leaves touching the face (2^(Dim-1) of them in a 2:1 balanced octree). Empty at the
    /// domain boundary.
    void face_neighbours(std::size_t leaf, int face, std::vector<std::size_t>& out) const;

    /// Empty string if the leaves are sorted, valid and disjoint, and, if `complete`, cover
    /// every root cell; else the first problem found. For tests and assertions.
    std::string check(bool complete) const;

    /// Number of leaves per level (index = level, size max level used + 1).
    std::vector<std::size_t> level_counts() const;
    /// Bytes held by the leaf arrays (capacity).
    std::size_t memory_bytes() const {
        return m_codes.capacity() * sizeof(std::uint64_t) + m_levels.capacity();
    }

    /// Iteration over the leaves in curve order, yielding keys (index() gives the leaf index).
    class const_iterator {
      public:
        using value_type = CellKey<Dim>;
        using difference_type = std::ptrdiff_t;
        const_iterator() = default;
        const_iterator(const LinearOctree* tree, std::size_t i) : m_tree(tree), m_i(i) {}
        CellKey<Dim> operator*() const { return m_tree->key(m_i); }
        const_iterator& operator++() {
            ++m_i;
            return *this;
        }
        const_iterator operator++(int) {
            const_iterator old = *this;
            ++m_i;
            return old;
        }
        bool operator==(const const_iterator& other) const { return m_i == other.m_i; }
        std::size_t index() const { return m_i; }

      private:
        const LinearOctree* m_tree = nullptr;
        std::size_t m_i = 0;
    };
    /// First leaf in curve order.
    const_iterator begin() const { return {this, 0}; }
    /// Past the last leaf.
    const_iterator end() const { return {this, size()}; }

  private:
    KeySpace<Dim> m_keys;
    std::vector<std::uint64_t> m_codes;
    std::vector<std::uint8_t> m_levels;
};

} // namespace cartwheel
