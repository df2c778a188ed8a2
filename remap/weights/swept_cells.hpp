#pragma once
/// \file
/// Swept cells: control volumes fluid at one step and inside the body at the other (no pool in
/// remap/weights/matching.hpp). docs/remap.md, "Swept cells".
///
/// - A *vanishing* cell i of mesh n gives its content V_i Q_i to its fluid neighbours at n+1:
///   the cells of mesh n+1 pooled with the nearest ring of non-vanishing face neighbours of i
///   at step n (ring 1: face neighbours; ring r+1: their unvisited face neighbours). The
///   content is spread by volume over those targets T: each gets the weight V_i / V_T, V_T
///   their total volume (so the same increment of value).
/// - An *appearing* cell j of mesh n+1 is filled from its sources S: the non-appearing cells of
///   the nearest rings around it at n+1, as many rings as it takes for their volume V_S to
///   reach `debit_ratio` V_j (within `max_rings`). Conservative treatment: the content of S
///   spreads over S and j alike, Qhat_m <- Qhat_m V_S / (V_S + V_j) for m in S and
///   Qhat_j = sum_m V_m Qhat_m / (V_S + V_j): j takes the volume-weighted average of its
///   sources' values after the draw, and the sources lose exactly what j holds. Every factor
///   is in (0, 1), so weights stay non-negative (a positive state stays positive) and no
///   source loses more than 1 / (1 + debit_ratio) of its value per appearing cell. The
///   appearing cells are composed one after another in increasing index (I = D_k ... D_1 W0),
///   so a source shared by several of them is scaled by each factor in turn. The paper's
///   treatment: S is the nearest ring only, Qhat_j = sum_m V_m Qhat_m / V_S, nobody is debited,
///   and vanishing content is dropped.
/// Both are linear in Q: the vanishing gifts are entries added to the pool matrix W0, the
/// appearing cells change a few rows of it (draw_appearing).
/// A swept cell with no acceptable cell within `max_rings` rings takes the nearest ring that
/// has one within 2 `max_rings`; with none there it is *stranded*: its content is lost
/// (vanishing) or its row stays empty (appearing); the builder reports the count.

#include "common/mesh/cartesian_mesh.hpp"
#include "remap/operator/remap_operator.hpp"
#include "remap/weights/matching.hpp"

#include <Eigen/SparseCore>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace cartwheel {

/// Face adjacency of a mesh's control volumes through interior faces, CSR; each neighbour
/// once, sorted.
struct CellGraph {
    std::vector<std::int64_t> start;
    std::vector<std::int32_t> cells;
    std::span<const std::int32_t> neighbours(std::int32_t c) const {
        const auto i = static_cast<std::size_t>(c);
        return {cells.data() + start[i], static_cast<std::size_t>(start[i + 1] - start[i])};
    }
};

template <int Dim> CellGraph face_graph(const CartesianMesh<Dim>& mesh);

/// The swept cells and their transfers.
struct SweptTransfers {
    std::vector<std::int32_t> vanishing; ///< cells of mesh n, sorted
    std::vector<std::int32_t> appearing; ///< cells of mesh n+1, sorted
    std::size_t stranded_vanishing = 0;
    std::size_t stranded_appearing = 0;
    /// Vanishing content: (row of n+1, column of n, weight), added to W0 (conservative only).
    std::vector<Eigen::Triplet<double>> gifts;
    /// Sources of the appearing cells: (appearing cell, source cell, source volume), grouped
    /// by appearing cell in increasing order.
    std::vector<Eigen::Triplet<double>> draws;
};

/// A sparse row: (column, weight), sorted by column.
using SparseRow = std::vector<std::pair<std::int32_t, double>>;

/// Finds the swept cells of the pools and builds their transfers (swept cells in parallel,
/// results in a fixed order).
template <int Dim>
SweptTransfers swept_transfers(const CartesianMesh<Dim>& from, const CartesianMesh<Dim>& to,
                               const std::vector<LeafGroup>& groups, const CellPools& pools,
                               SweptCellTreatment treatment, int max_rings = 4,
                               double debit_ratio = 4.0);

/// Composes the appearing cells' draws onto W0 (the pool weights and vanishing gifts): the rows
/// that change (appearing cells and, conservative, their sources), sorted by row.
std::vector<std::pair<std::int32_t, SparseRow>>
draw_appearing(const SweptTransfers& transfers,
               const Eigen::SparseMatrix<double, Eigen::RowMajor>& w0,
               const std::vector<double>& to_volume, SweptCellTreatment treatment);

} // namespace cartwheel
