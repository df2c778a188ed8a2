// Cell keys and Morton codes (see cell_key.hpp for the conventions).
#include "common/mesh/cell_key.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace cartwheel {

namespace {

// Bit spreading by shifts and masks: each step moves groups of bits apart so that after the
// last one the k-th input bit sits at bit Dim k.
std::uint64_t spread3(std::uint64_t x) {
    x &= 0x1fffffULL;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

std::uint64_t compact3(std::uint64_t x) {
    x &= 0x1249249249249249ULL;
    x = (x ^ (x >> 2)) & 0x10c30c30c30c30c3ULL;
    x = (x ^ (x >> 4)) & 0x100f00f00f00f00fULL;
    x = (x ^ (x >> 8)) & 0x1f0000ff0000ffULL;
    x = (x ^ (x >> 16)) & 0x1f00000000ffffULL;
    x = (x ^ (x >> 32)) & 0x1fffffULL;
    return x;
}

std::uint64_t spread2(std::uint64_t x) {
    x &= 0xffffffffULL;
    x = (x | x << 16) & 0x0000ffff0000ffffULL;
    x = (x | x << 8) & 0x00ff00ff00ff00ffULL;
    x = (x | x << 4) & 0x0f0f0f0f0f0f0f0fULL;
    x = (x | x << 2) & 0x3333333333333333ULL;
    x = (x | x << 1) & 0x5555555555555555ULL;
    return x;
}

std::uint64_t compact2(std::uint64_t x) {
    x &= 0x5555555555555555ULL;
    x = (x ^ (x >> 1)) & 0x3333333333333333ULL;
    x = (x ^ (x >> 2)) & 0x0f0f0f0f0f0f0f0fULL;
    x = (x ^ (x >> 4)) & 0x00ff00ff00ff00ffULL;
    x = (x ^ (x >> 8)) & 0x0000ffff0000ffffULL;
    x = (x ^ (x >> 16)) & 0x00000000ffffffffULL;
    return x;
}

} // namespace

template <int Dim> std::uint64_t morton_interleave(const std::array<std::uint32_t, Dim>& x) {
    if constexpr (Dim == 3)
        return spread3(x[0]) | spread3(x[1]) << 1 | spread3(x[2]) << 2;
    else
        return spread2(x[0]) | spread2(x[1]) << 1;
}

template <int Dim> std::array<std::uint32_t, Dim> morton_deinterleave(std::uint64_t code) {
    std::array<std::uint32_t, Dim> x{};
    for (int a = 0; a < Dim; ++a) {
        const std::uint64_t bits = Dim == 3 ? compact3(code >> a) : compact2(code >> a);
        x[static_cast<std::size_t>(a)] = static_cast<std::uint32_t>(bits);
    }
    return x;
}

template <int Dim> CellKey<Dim> CellKey<Dim>::parent() const {
    if (level <= 0) throw std::logic_error("CellKey::parent of a root cell");
    CellKey p;
    for (int a = 0; a < Dim; ++a)
        p.coords[static_cast<std::size_t>(a)] = coords[static_cast<std::size_t>(a)] >> 1;
    p.level = level - 1;
    return p;
}

template <int Dim> CellKey<Dim> CellKey<Dim>::ancestor(int ancestor_level) const {
    if (ancestor_level > level || ancestor_level < 0)
        throw std::logic_error("CellKey::ancestor below the key's level");
    CellKey p;
    for (std::size_t a = 0; a < Dim; ++a)
        p.coords[a] =
            static_cast<std::uint32_t>(std::uint64_t{coords[a]} >> (level - ancestor_level));
    p.level = ancestor_level;
    return p;
}

template <int Dim> CellKey<Dim> CellKey<Dim>::child(int index) const {
    CellKey c;
    for (std::size_t a = 0; a < Dim; ++a)
        c.coords[a] = coords[a] << 1 | static_cast<std::uint32_t>((index >> a) & 1);
    c.level = level + 1;
    return c;
}

template <int Dim> int CellKey<Dim>::child_index() const {
    int index = 0;
    for (std::size_t a = 0; a < Dim; ++a) index |= static_cast<int>(coords[a] & 1u) << a;
    return index;
}

template <int Dim> bool CellKey<Dim>::contains(const CellKey& other) const {
    if (other.level < level) return false;
    for (std::size_t a = 0; a < Dim; ++a)
        if ((std::uint64_t{other.coords[a]} >> (other.level - level)) != coords[a]) return false;
    return true;
}

template <int Dim>
KeySpace<Dim>::KeySpace(const std::array<int, Dim>& root_cells, std::string domain)
    : m_root_cells(root_cells), m_domain(std::move(domain)) {
    int widest = 1;
    for (int n : root_cells) {
        if (n < 1)
            throw InputError(fmt::format("{}: root_cells {}: must be >= 1", m_domain, root_cells));
        widest = std::max(widest, n);
    }
    m_root_bits = std::bit_width(static_cast<unsigned>(widest - 1));
    m_max_level = morton_bits_per_axis<Dim> - m_root_bits;
    if (m_max_level < 0)
        throw InputError(fmt::format("{}: root_cells {} need {} bits per axis; a {}D Morton key "
                                     "holds {}",
                                     m_domain, root_cells, m_root_bits, Dim,
                                     morton_bits_per_axis<Dim>));
}

template <int Dim> void KeySpace<Dim>::check_level(int level, std::string_view what) const {
    if (level < 0)
        throw InputError(fmt::format("{}: level {} of {}: must be >= 0", m_domain, level, what));
    if (level > m_max_level)
        throw InputError(fmt::format(
            "{}: root_cells {} leave levels up to {} in a 64-bit {}D Morton key ({} bits per "
            "axis, {} taken by the root cells); {} asks for level {}",
            m_domain, m_root_cells, m_max_level, Dim, morton_bits_per_axis<Dim>, m_root_bits, what,
            level));
}

template <int Dim> bool KeySpace<Dim>::valid(const CellKey<Dim>& key) const {
    if (key.level < 0 || key.level > m_max_level) return false;
    for (int a = 0; a < Dim; ++a)
        if (key.coords[static_cast<std::size_t>(a)] >= cells_along(a, key.level)) return false;
    return true;
}

template <int Dim> std::uint64_t KeySpace<Dim>::code(const CellKey<Dim>& key) const {
    std::array<std::uint32_t, Dim> x{};
    const int shift = m_max_level - key.level;
    // 64-bit shifts: in 2D a shift may be 32 (root cell, code level 32).
    for (std::size_t a = 0; a < Dim; ++a)
        x[a] = static_cast<std::uint32_t>(std::uint64_t{key.coords[a]} << shift);
    return morton_interleave<Dim>(x);
}

template <int Dim> std::uint64_t KeySpace<Dim>::span_mask(int level) const {
    const int bits = Dim * (m_max_level - level);
    return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

template <int Dim> CellKey<Dim> KeySpace<Dim>::decode(std::uint64_t code_value, int level) const {
    CellKey<Dim> key;
    key.coords = morton_deinterleave<Dim>(code_value);
    const int shift = m_max_level - level;
    for (auto& c : key.coords) c = static_cast<std::uint32_t>(std::uint64_t{c} >> shift);
    key.level = level;
    return key;
}

template <int Dim>
std::optional<CellKey<Dim>> KeySpace<Dim>::face_neighbour(const CellKey<Dim>& key, int face) const {
    std::array<int, Dim> offset{};
    offset[static_cast<std::size_t>(face / 2)] = face % 2 == 0 ? -1 : 1;
    return offset_neighbour(key, offset);
}

template <int Dim> std::optional<CellKey<Dim>>
KeySpace<Dim>::offset_neighbour(const CellKey<Dim>& key, const std::array<int, Dim>& offset) const {
    CellKey<Dim> n = key;
    for (int a = 0; a < Dim; ++a) {
        const auto i = static_cast<std::size_t>(a);
        const std::int64_t c = static_cast<std::int64_t>(key.coords[i]) + offset[i];
        if (c < 0 || static_cast<std::uint64_t>(c) >= cells_along(a, key.level))
            return std::nullopt;
        n.coords[i] = static_cast<std::uint32_t>(c);
    }
    return n;
}

template std::uint64_t morton_interleave<2>(const std::array<std::uint32_t, 2>&);
template std::uint64_t morton_interleave<3>(const std::array<std::uint32_t, 3>&);
template std::array<std::uint32_t, 2> morton_deinterleave<2>(std::uint64_t);
template std::array<std::uint32_t, 3> morton_deinterleave<3>(std::uint64_t);
template struct CellKey<2>;
template struct CellKey<3>;
template class KeySpace<2>;
template class KeySpace<3>;

} // namespace cartwheel
