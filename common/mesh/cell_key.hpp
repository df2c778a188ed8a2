#pragma once
/// \file
/// Cell keys of the linear octree (quadtree in 2D) and their Morton (Z-order) codes.
///
/// Conventions (owned here):
/// - A key is (level, integer coordinates). At level L the coordinate along axis a ranges over
///   [0, root_cells[a] * 2^L); level 0 is the root cells. A key's children halve it along every
///   axis; child index bit a is 1 for the upper half along axis a.
/// - Morton code: the coordinates are scaled to the deepest level the key space can hold
///   (KeySpace::max_level(), the *code level* C: x << (C - L)) and their bits interleaved, bit
///   k of axis a going to bit Dim * k + a (x least significant). A cell's code is that of its
///   lower corner; the cell covers the codes [code, code + 2^(Dim (C - L))). Sorting keys by
///   (code, level) is therefore the depth-first Z-order: a parent just before its first child.
/// - Bits: 64 / Dim per axis (21 in 3D, 32 in 2D). The root cells take
///   ceil(log2(max root_cells)) of them, the levels the rest: max_level() = 64 / Dim - that.
///   With 1 root cell along every axis 3D keys reach level 21 (common's max_refinement_level);
///   2 root cells along some axis leave 20, 4096 leave 9. Asking for a deeper level is an
///   InputError naming the domain's root cells (KeySpace::check_level).
/// - Face index: 2 * axis + side (side 0 lower, 1 upper), as everywhere in the mesher.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace cartwheel {

/// Morton bits available per axis in Dim dimensions (21 in 3D, 32 in 2D).
template <int Dim> inline constexpr int morton_bits_per_axis = 64 / Dim;

/// A cell of the octree: its level and integer coordinates at that level. A plain value; it
/// knows nothing of the domain (KeySpace checks ranges and makes codes).
template <int Dim> struct CellKey {
    std::array<std::uint32_t, Dim> coords{}; ///< integer coordinates at `level`
    int level = 0;                           ///< 0 = root cell

    /// Same level and coordinates.
    friend bool operator==(const CellKey&, const CellKey&) = default;

    /// The cell one level coarser that contains this one. Requires level > 0.
    CellKey parent() const;
    /// The ancestor at `ancestor_level` (<= level); the key itself if equal.
    CellKey ancestor(int ancestor_level) const;
    /// Child `index` in [0, 2^Dim): bit a of `index` selects the upper half along axis a.
    /// Children in increasing index are in Morton order.
    CellKey child(int index) const;
    /// Which child of its parent this key is (bit a = lowest coordinate bit of axis a).
    int child_index() const;
    /// True if `other` is this cell or lies inside it (other.level >= level).
    bool contains(const CellKey& other) const;
};

/// The integer key space of one domain: root cell counts, the deepest representable level,
/// range checks, Morton encoding and decoding, neighbour keys. Cheap to copy.
template <int Dim> class KeySpace {
  public:
    /// `root_cells[a]` >= 1 level-0 cells along axis a. `domain` names the domain in error
    /// messages (default "domain"). Throws InputError if the root cells alone need more bits
    /// than a Morton code holds.
    explicit KeySpace(const std::array<int, Dim>& root_cells, std::string domain = "domain");

    /// Level-0 cells along each axis.
    const std::array<int, Dim>& root_cells() const { return m_root_cells; }
    /// The deepest level a key may have (the code level C of the file comment).
    int max_level() const { return m_max_level; }
    /// Throws InputError (one line, naming the domain's root cells and `what`, e.g.
    /// "refine[2]") if `level` is negative or deeper than max_level().
    void check_level(int level, std::string_view what) const;

    /// Cells along `axis` at `level`: root_cells[axis] * 2^level.
    std::uint64_t cells_along(int axis, int level) const {
        return static_cast<std::uint64_t>(m_root_cells[static_cast<std::size_t>(axis)]) << level;
    }
    /// True if 0 <= level <= max_level() and every coordinate is in range.
    bool valid(const CellKey<Dim>& key) const;

    /// Morton code of the key (of its lower corner at the code level). Requires valid(key).
    std::uint64_t code(const CellKey<Dim>& key) const;
    /// The last code a key covers: code | (2^(Dim (C - level)) - 1).
    std::uint64_t last_code(const CellKey<Dim>& key) const {
        return code(key) | span_mask(key.level);
    }
    /// 2^(Dim (C - level)) - 1: the low code bits a level-`level` cell leaves free.
    std::uint64_t span_mask(int level) const;
    /// The key of `level` whose code is `code` (the code must have its low span bits clear).
    CellKey<Dim> decode(std::uint64_t code, int level) const;

    /// The same-level neighbour across face `face` (2 axis + side), or none at the domain
    /// boundary.
    std::optional<CellKey<Dim>> face_neighbour(const CellKey<Dim>& key, int face) const;
    /// The same-level cell displaced by `offset` cells, or none outside the domain.
    std::optional<CellKey<Dim>> offset_neighbour(const CellKey<Dim>& key,
                                                 const std::array<int, Dim>& offset) const;

  private:
    std::array<int, Dim> m_root_cells;
    int m_root_bits = 0;
    int m_max_level = 0;
    std::string m_domain;
};

/// Interleaves the low morton_bits_per_axis<Dim> bits of each coordinate (bit k of axis a ->
/// bit Dim k + a). Exposed for tests and for code that works on finest-level coordinates.
template <int Dim> std::uint64_t morton_interleave(const std::array<std::uint32_t, Dim>& x);
/// Inverse of morton_interleave.
template <int Dim> std::array<std::uint32_t, Dim> morton_deinterleave(std::uint64_t code);

} // namespace cartwheel
