#include "solver/discretization/cell_blocks.hpp"

#include <algorithm>
#include <numeric>

namespace cartwheel {

namespace {

/// Groups `n` items by block (counting sort, stable): `block_of(i)` gives item i's block.
template <class BlockOf> void group(std::size_t blocks, std::size_t n, BlockOf block_of,
                                    std::vector<std::int32_t>& first,
                                    std::vector<std::int32_t>& items) {
    first.assign(blocks + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++first[block_of(i) + 1];
    std::partial_sum(first.begin(), first.end(), first.begin());
    items.resize(static_cast<std::size_t>(first.back()));
    std::vector<std::int32_t> next(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        items[static_cast<std::size_t>(next[block_of(i)]++)] = static_cast<std::int32_t>(i);
}

} // namespace

std::size_t default_cells_per_block(std::size_t cells) {
    return std::clamp<std::size_t>(cells / 64, 512, 16384);
}

template <int Dim>
CellBlocks make_cell_blocks(const FlowLevel<Dim>& level, std::size_t cells_per_block) {
    if (cells_per_block == 0) cells_per_block = default_cells_per_block(level.cell_count());
    CellBlocks b;
    b.cells_per_block = cells_per_block;
    b.cells = level.cell_count();
    const std::size_t blocks = (b.cells + cells_per_block - 1) / cells_per_block;
    auto block_of = [&](std::int32_t cell) {
        return static_cast<std::size_t>(cell) / cells_per_block;
    };
    const auto& fc = level.face_cells;
    // Inner faces; cut faces in face order.
    std::vector<std::int32_t> inner_faces;
    for (std::size_t f = 0; f < fc.size(); ++f)
        (block_of(fc[f][0]) == block_of(fc[f][1]) ? inner_faces : b.cut_face)
            .push_back(static_cast<std::int32_t>(f));
    {
        std::vector<std::int32_t> order;
        group(
            blocks, inner_faces.size(),
            [&](std::size_t i) {
                return block_of(fc[static_cast<std::size_t>(inner_faces[i])][0]);
            },
            b.inner_first, order);
        b.inner.resize(order.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            b.inner[i] = inner_faces[static_cast<std::size_t>(order[i])];
    }
    // Each cut face twice: its owner's side, its neighbour's side.
    group(
        blocks, 2 * b.cut_face.size(),
        [&](std::size_t e) {
            return block_of(fc[static_cast<std::size_t>(b.cut_face[e / 2])][e % 2]);
        },
        b.cut_first, b.cut_side);
    group(
        blocks, level.boundary_count(),
        [&](std::size_t k) { return block_of(level.boundary_cell[k]); }, b.boundary_first,
        b.boundary);
    group(
        blocks, level.wall_count(), [&](std::size_t w) { return block_of(level.wall_cell[w]); },
        b.wall_first, b.wall);
    return b;
}

template CellBlocks make_cell_blocks(const FlowLevel<2>&, std::size_t);
template CellBlocks make_cell_blocks(const FlowLevel<3>&, std::size_t);

} // namespace cartwheel
