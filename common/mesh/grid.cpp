// Grid geometry (see grid.hpp for the conventions).
#include "common/mesh/grid.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cartwheel {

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

template <int Dim> Grid<Dim> grid_of(const CartesianMesh<Dim>& mesh) {
    Vec<Dim> lo, hi;
    std::array<int, Dim> roots{};
    for (std::size_t a = 0; a < Dim; ++a) {
        lo[static_cast<int>(a)] = mesh.lo[a];
        hi[static_cast<int>(a)] = mesh.hi[a];
        roots[a] = mesh.root_cells[a];
    }
    return Grid<Dim>(lo, hi, roots);
}

template <int Dim> void cell_boxes(const CartesianMesh<Dim>& mesh, std::vector<Coords<Dim>>& lo,
                                   std::vector<Coords<Dim>>& hi) {
    const Grid<Dim> grid = grid_of(mesh);
    const std::size_t n = mesh.cell_count();
    lo.resize(n);
    hi.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Box<Dim> box = grid.cell_box(grid.keys().decode(mesh.morton[i], mesh.level[i]));
        for (int a = 0; a < Dim; ++a) {
            lo[i][static_cast<std::size_t>(a)] = box.lo[a];
            hi[i][static_cast<std::size_t>(a)] = box.hi[a];
        }
    }
}

template <int Dim> std::pair<std::size_t, std::size_t>
cells_at(const Grid<Dim>& grid, const CartesianMesh<Dim>& mesh, const Vec<Dim>& point) {
    const std::optional<CellKey<Dim>> finest = grid.key_at(point, grid.max_level());
    if (!finest) return {0, 0};
    // The last control volume whose leaf starts at or before the point's finest-level code;
    // the point is in that leaf if the leaf's code span reaches it.
    const std::uint64_t code = grid.keys().code(*finest);
    const auto after = std::upper_bound(mesh.morton.begin(), mesh.morton.end(), code);
    if (after == mesh.morton.begin()) return {0, 0};
    const auto last = static_cast<std::size_t>(after - mesh.morton.begin());
    const std::uint64_t leaf = mesh.morton[last - 1];
    if ((leaf | grid.keys().span_mask(mesh.level[last - 1])) < code) return {0, 0};
    const auto first = std::lower_bound(mesh.morton.begin(), mesh.morton.end(), leaf);
    return {static_cast<std::size_t>(first - mesh.morton.begin()), last};
}

template std::pair<std::size_t, std::size_t> cells_at(const Grid<2>&, const CartesianMesh<2>&,
                                                      const Vec<2>&);
template std::pair<std::size_t, std::size_t> cells_at(const Grid<3>&, const CartesianMesh<3>&,
                                                      const Vec<3>&);
template void cell_boxes<2>(const CartesianMesh<2>&, std::vector<Coords<2>>&,
                            std::vector<Coords<2>>&);
template void cell_boxes<3>(const CartesianMesh<3>&, std::vector<Coords<3>>&,
                            std::vector<Coords<3>>&);
template Grid<2> grid_of(const CartesianMesh<2>&);
template Grid<3> grid_of(const CartesianMesh<3>&);
template class Grid<2>;
template class Grid<3>;

} // namespace cartwheel
