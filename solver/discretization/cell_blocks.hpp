#pragma once
/// \file
/// The cells of a level in blocks of consecutive cells (the mesh's space-filling-curve order)
/// and its faces sorted by block, so that the residual adds every flux straight into the
/// cells it belongs to without two threads ever writing one cell:
/// - an *inner* face (both cells in one block) is computed and added by that block's task;
/// - a *cut* face (cells in two blocks: the blocks' surfaces, a small share of the faces) is
///   computed once beforehand, and each of its two blocks adds it to its own cell;
/// - a domain-box face or a wall piece belongs to its cell's block.
/// Blocks have a fixed size, so every cell sums its fluxes in an order that does not depend on
/// the thread count, and they are the unit a distributed-memory partition along the curve
/// would hand out. On RM-1's fine level this costs about 40 B per cell (the lists, and the
/// fluxes of the cut faces and walls), against about 175 B for a flux slot per face, box face
/// and wall plus a cell -> slots table: 1076 -> 911 B per cell in all.

#include "solver/mesh/flow_level.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace cartwheel {

struct CellBlocks {
    std::size_t cells_per_block = 0;
    std::size_t cells = 0;
    /// Per block b, its entries of each list are [first[b], first[b + 1]).
    std::vector<std::int32_t> inner_first, inner; ///< interior faces inside b
    /// Cut faces: cut_face[k] is interior face index; block b's entries of `cut_side` are
    /// 2 k + side, side 0 if b holds the owner of cut face k, 1 if it holds the neighbour.
    std::vector<std::int32_t> cut_face;
    std::vector<std::int32_t> cut_first, cut_side;
    std::vector<std::int32_t> boundary_first, boundary; ///< domain-box faces of b's cells
    std::vector<std::int32_t> wall_first, wall;         ///< wall pieces of b's cells

    std::size_t count() const { return inner_first.empty() ? 0 : inner_first.size() - 1; }
    /// Block b's entries [first[b], first[b + 1]) of one of the lists above (`items`, with its
    /// `first`).
    static std::span<const std::int32_t> entries(std::size_t block,
                                                 const std::vector<std::int32_t>& first,
                                                 const std::vector<std::int32_t>& items) {
        const auto begin = static_cast<std::size_t>(first[block]);
        return {items.data() + begin, static_cast<std::size_t>(first[block + 1]) - begin};
    }
    std::size_t begin(std::size_t block) const { return block * cells_per_block; }
    std::size_t end(std::size_t block) const {
        return std::min(cells, (block + 1) * cells_per_block);
    }
};

/// Cells per block for a level of `cells` cells: a 64th of them, within [512, 16384] (64
/// blocks to share out on all but the coarsest levels, and large blocks, hence few cut faces,
/// on the fine one: on RM-1, medians of 3 runs on a noisy machine, 2.26 s per W-cycle with
/// 16384 against 2.50 s with 4096).
/// It depends on the level alone, never on the thread count.
std::size_t default_cells_per_block(std::size_t cells);

/// The blocks of `level`, `cells_per_block` cells each (0: default_cells_per_block).
template <int Dim>
CellBlocks make_cell_blocks(const FlowLevel<Dim>& level, std::size_t cells_per_block = 0);

} // namespace cartwheel
