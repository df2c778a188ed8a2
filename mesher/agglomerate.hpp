#pragma once
/// \file
/// Coarse multigrid levels by agglomeration of octree siblings.
///
/// One coarsening pass: every control volume is given the key of its parent octree cell
/// (the caller computes it; a level-0 cell keeps its own key); control volumes with the same
/// parent key form a group, and each group is split into its connected parts through the
/// faces between its members. The split keeps fluid on the two sides of a thin plate (the
/// two regions of a split cell, and their neighbours) in separate coarse cells, so the coarse
/// operator never connects flow across a wall. Coarse volumes are the sums of the fine ones.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace cartwheel {

struct Agglomeration {
    std::vector<std::int32_t> parent; ///< coarse cell of each fine cell
    std::int32_t coarse_count = 0;
};

/// \param group_key parent key of each fine cell (any integer identifying its group)
/// \param face_cells faces as (owner, neighbour); neighbours < 0 (domain boundary) are ignored
/// Coarse cells are numbered in order of their first fine cell, so a fine mesh in
/// space-filling-curve order gives a coarse mesh in the same order.
Agglomeration agglomerate(std::span<const std::uint64_t> group_key,
                          std::span<const std::array<std::int32_t, 2>> face_cells);

/// Sums fine values into their coarse cells.
std::vector<double> sum_to_coarse(const Agglomeration& agglomeration, std::span<const double> fine);

} // namespace cartwheel
