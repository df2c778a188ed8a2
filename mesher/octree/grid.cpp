// Grid geometry (see grid.hpp for the conventions).
#include "mesher/octree/grid.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cartwheel {

namespace {

template <int Dim> std::array<int, Dim> first_axes(const std::array<int, 3>& n) {
    std::array<int, Dim> out{};
    for (std::size_t a = 0; a < Dim; ++a) out[a] = n[a];
    return out;
}

} // namespace

template <int Dim> Grid<Dim>::Grid(const DomainSettings& domain)
    : Grid(domain.lo.template head<Dim>(), domain.hi.template head<Dim>(),
           first_axes<Dim>(domain.root_cells)) {}

template <int Dim>
Grid<Dim>::Grid(const Vec<Dim>& lo, const Vec<Dim>& hi, const std::array<int, Dim>& root_cells)
    : m_lo(lo), m_hi(hi), m_keys(root_cells) {
    for (int a = 0; a < Dim; ++a) {
        if (!(hi[a] > lo[a]))
            throw InputError(
                fmt::format("domain: hi[{}] = {} must be > lo[{}] = {}", a, hi[a], a, lo[a]));
        m_root_size[a] = (hi[a] - lo[a]) / root_cells[static_cast<std::size_t>(a)];
    }
}

template <int Dim> Vec<Dim> Grid<Dim>::cell_size(int level) const {
    return m_root_size * std::ldexp(1.0, -level);
}

template <int Dim> double Grid<Dim>::grid_line(int axis, std::uint64_t index, int level) const {
    if (index >= m_keys.cells_along(axis, level)) return m_hi[axis];
    // (index * h0) then an exact power-of-two scaling: the same line at every level.
    return m_lo[axis] + std::ldexp(static_cast<double>(index) * m_root_size[axis], -level);
}

template <int Dim> Box<Dim> Grid<Dim>::cell_box(const CellKey<Dim>& key) const {
    Box<Dim> box;
    for (int a = 0; a < Dim; ++a) {
        const std::uint64_t i = key.coords[static_cast<std::size_t>(a)];
        box.lo[a] = grid_line(a, i, key.level);
        box.hi[a] = grid_line(a, i + 1, key.level);
    }
    return box;
}

template <int Dim>
std::optional<CellKey<Dim>> Grid<Dim>::key_at(const Vec<Dim>& point, int level) const {
    CellKey<Dim> key;
    key.level = level;
    for (int a = 0; a < Dim; ++a) {
        const double x = point[a];
        if (!(x >= m_lo[a] && x <= m_hi[a])) return std::nullopt;
        const auto n = static_cast<std::int64_t>(m_keys.cells_along(a, level));
        const double h = std::ldexp(m_root_size[a], -level);
        auto i = std::clamp(static_cast<std::int64_t>(std::floor((x - m_lo[a]) / h)),
                            std::int64_t{0}, n - 1);
        // The division may round across a line: correct against the lines themselves.
        while (i > 0 && x < grid_line(a, static_cast<std::uint64_t>(i), level)) --i;
        while (i + 1 < n && x >= grid_line(a, static_cast<std::uint64_t>(i + 1), level)) ++i;
        key.coords[static_cast<std::size_t>(a)] = static_cast<std::uint32_t>(i);
    }
    return key;
}

template class Grid<2>;
template class Grid<3>;

} // namespace cartwheel
