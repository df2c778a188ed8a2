#include "common/mesh/geometry_residuals.hpp"

#include "common/mesh/grid.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

void toggle(double& value, double prediction) {
    value = std::bit_cast<double>(std::bit_cast<std::uint64_t>(value) ^
                                  std::bit_cast<std::uint64_t>(prediction));
}

template <int Dim> void toggle(Coords<Dim>& value, const Coords<Dim>& prediction) {
    for (int a = 0; a < Dim; ++a)
        toggle(value[static_cast<std::size_t>(a)], prediction[static_cast<std::size_t>(a)]);
}

template <int Dim> Coords<Dim> coords_of(const Vec<Dim>& v) {
    Coords<Dim> c;
    for (int a = 0; a < Dim; ++a) c[static_cast<std::size_t>(a)] = v[a];
    return c;
}

template <class F> void parallel_rows(std::size_t n, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) f(i);
    });
}

/// The leaf box of a cell, if its key is valid.
template <int Dim>
std::optional<Box<Dim>> box_of(const Grid<Dim>& grid, std::uint64_t morton, std::uint8_t level) {
    if (level > grid.max_level()) return std::nullopt;
    const CellKey<Dim> key = grid.keys().decode(morton, level);
    if (!grid.keys().valid(key) || grid.keys().code(key) != morton) return std::nullopt;
    return grid.cell_box(key);
}

} // namespace

template <int Dim> void toggle_cell_residuals(CartesianMesh<Dim>& m) {
    const Grid<Dim> grid = grid_of(m);
    const std::size_t n = std::min({m.morton.size(), m.level.size(), m.volume.size(),
                                    m.centroid.size()}); // unequal only in a corrupt file
    parallel_rows(n, [&](std::size_t i) {
        const std::optional<Box<Dim>> box = box_of(grid, m.morton[i], m.level[i]);
        if (!box) return;
        toggle(m.volume[i], box_measure(*box));
        toggle<Dim>(m.centroid[i], coords_of<Dim>(box_centre(*box)));
    });
}

template <int Dim>
void toggle_face_wall_residuals(CartesianMesh<Dim>& m, const CartesianMesh<Dim>& cells) {
    const Grid<Dim> grid = grid_of(m);
    const auto n_cells = static_cast<std::int64_t>(
        std::min({cells.morton.size(), cells.level.size(), cells.centroid.size()}));
    auto cell_box = [&](std::int32_t c) -> std::optional<Box<Dim>> {
        if (c < 0 || c >= n_cells) return std::nullopt;
        const auto i = static_cast<std::size_t>(c);
        return box_of(grid, cells.morton[i], cells.level[i]);
    };
    const std::size_t faces = std::min(
        {m.face_cells.size(), m.face_axis.size(), m.face_area.size(), m.face_centroid.size()});
    parallel_rows(faces, [&](std::size_t f) {
        const auto [owner, neighbour] = m.face_cells[f];
        const int axis = m.face_axis[f];
        if (axis >= Dim) return;
        std::optional<Box<Dim>> face;
        if (neighbour < 0) {
            const int side = -1 - neighbour;
            if (side >= 2 * Dim || side / 2 != axis) return;
            if (const auto box = cell_box(owner)) face = box_face(*box, side);
        } else {
            const auto lower = cell_box(owner), upper = cell_box(neighbour);
            if (!lower || !upper) return;
            face = cells.level[static_cast<std::size_t>(owner)] >=
                           cells.level[static_cast<std::size_t>(neighbour)]
                       ? box_face(*lower, 2 * axis + 1)
                       : box_face(*upper, 2 * axis);
        }
        if (!face) return;
        double area = 1.0;
        for (int a = 0; a < Dim; ++a)
            if (a != axis) area *= face->hi[a] - face->lo[a];
        toggle(m.face_area[f], area);
        toggle<Dim>(m.face_centroid[f], coords_of<Dim>(box_centre(*face)));
    });
    parallel_rows(std::min(m.wall_cell.size(), m.wall_centroid.size()), [&](std::size_t w) {
        const std::int32_t c = m.wall_cell[w];
        if (c < 0 || c >= n_cells) return;
        toggle<Dim>(m.wall_centroid[w], cells.centroid[static_cast<std::size_t>(c)]);
    });
}

template void toggle_cell_residuals(CartesianMesh<2>&);
template void toggle_cell_residuals(CartesianMesh<3>&);
template void toggle_face_wall_residuals(CartesianMesh<2>&, const CartesianMesh<2>&);
template void toggle_face_wall_residuals(CartesianMesh<3>&, const CartesianMesh<3>&);

} // namespace cartwheel
