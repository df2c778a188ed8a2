#pragma once
/// \file
/// The remap weights: how I_n^{n+1} (remap/operator/remap_operator.hpp) is built from the
/// meshes of steps n and n+1. docs/remap.md explains the rules; in short, per row j (a cell of
/// mesh n+1), with V the fluid volumes and the pools of remap/weights/matching.hpp:
///
/// | rule            | where                                              | weights I_ji         |
/// | --------------- | -------------------------------------------------- | -------------------- |
/// | unchanged       | same key, uncut at both steps                      | 1                    |
/// | refined         | uncut, the leaf of n split into finer leaves       | 1 (copy, no gradient)|
/// | coarsened       | uncut, finer leaves of n merged into j             | V_i^n / V_j^{n+1}    |
/// | cut at both     | same key, one region each, cut at both steps       | V_i^n / V_j^{n+1}    |
/// | cut once        | same key, one region each, cut at one step         | V_i^n / V_j^{n+1}    |
/// | fluid volume    | any other pool (cut or split cells with a level    | V_i^n / V_P^{n+1}    |
/// |                 | change, split regions, part of the box solid)      |                      |
/// | appearing       | no partner at n                                    | sources' average     |
///
/// V_P^{n+1} is the total fluid volume of the pool's cells at n+1. Every pool rule gives each
/// column i of the pool the column sum sum_j V_j I_ji / V_i = 1 (to round-off where a sum of
/// volumes enters), so content is kept pool by pool; the unchanged and cut-at-both weights are
/// one division (or 1), so they are bit-exact. Swept cells follow
/// remap/weights/swept_cells.hpp: their conservative treatment changes the rows of the cells
/// that receive vanishing content or are debited by an appearing one (flag
/// row_swept_neighbour).
///
/// Identical meshes (same cells, bit for bit) give the identity, which stores no matrix.

#include "common/mesh/cartesian_mesh.hpp"
#include "remap/operator/remap_operator.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace cartwheel {

/// The rule that made a row (low 7 bits) and whether the swept-cell treatment changed it.
enum RowRule : std::uint8_t {
    row_unchanged = 0,
    row_refined = 1,
    row_coarsened = 2,
    row_cut_both = 3,
    row_cut_once = 4,
    row_fluid_volume = 5,
    row_appearing = 6,
    row_rule_count = 7,
};
/// Flag on a row's rule: the row received vanishing content or was debited by an appearing
/// cell, so its weights are no longer the rule's alone.
inline constexpr std::uint8_t row_swept_neighbour = 0x80;

/// Options of the build.
struct RemapOptions {
    SweptCellTreatment swept = SweptCellTreatment::conservative;
    int max_rings = 4; ///< how far a swept cell looks for fluid neighbours (face rings)
    /// An appearing cell j is debited from neighbours of at least this times V_j in volume.
    double debit_ratio = 4.0;
};

/// What the build found and measured (logged by log_remap_summary, checked by the tests).
struct RemapSummary {
    int dimension = 0;
    std::size_t from_cells = 0, to_cells = 0;
    bool identity = false;
    std::array<std::size_t, row_rule_count> rows{}; ///< rows per rule (RowRule)
    std::size_t vanishing = 0;                      ///< cells of n with no partner at n+1
    std::size_t swept_neighbours = 0;               ///< rows flagged row_swept_neighbour
    std::size_t stranded = 0; ///< swept cells with no fluid neighbour within max_rings
    std::size_t groups = 0;   ///< leaf groups
    std::size_t nonzeros = 0;
    double min_weight = 0.0, max_weight = 0.0;
    /// Range of the row sums sum_i I_ji: Qhat / Q of a constant field (1 away from the body;
    /// V^n / V^{n+1} in cut cells; below 1 in debited neighbours of appearing cells).
    double min_row_sum = 0.0, max_row_sum = 0.0;
    /// Rows whose sum is outside [1/10, 10]: cut cells whose fluid volume changed tenfold
    /// between the steps (Eq. 4 compresses or expands their content that much).
    std::size_t strong_volume_change = 0;
    SweptCellTreatment swept = SweptCellTreatment::conservative;
    double seconds = 0.0;          ///< the whole build
    double matching_seconds = 0.0; ///< leaf groups and pools
    /// Relative conservation defect per conserved variable (Dim + 2), conservation_defect():
    /// for a uniform freestream state and for a smooth non-uniform test field.
    std::vector<double> uniform_defect, field_defect;
    double max_column_defect = 0.0; ///< worst column, max_column_defect()
};

/// The operator and, per row, its RowRule (with row_swept_neighbour).
struct RemapBuild {
    RemapOperator op;
    std::vector<std::uint8_t> row_rule;
    RemapSummary summary;
};

/// Builds I_n^{n+1} from mesh n (`from`) to mesh n+1 (`to`); the operator's content ids are
/// left 0 (the caller knows the files). Throws InputError (one line) if the meshes do not
/// share root box and root cells or a mesh is not in Morton order.
template <int Dim> RemapBuild build_remap_operator(const CartesianMesh<Dim>& from,
                                                   const CartesianMesh<Dim>& to,
                                                   const RemapOptions& options = {});

/// The smooth test field of the conservation check: Dim + 2 variables per cell, cell-major,
/// from the cell centroids relative to the root box (values in [0.5, 1.5]).
template <int Dim> std::vector<double> remap_test_field(const CartesianMesh<Dim>& mesh);

/// The uniform freestream state of the conservation check (Mach 2, alpha 5 deg, beta 3 deg,
/// rho 1, p 1 / gamma), conserved variables repeated over `cells` cells.
template <int Dim> std::vector<double> remap_uniform_state(std::size_t cells);

/// Logs the summary (spdlog info): cells, rows per rule, swept cells, non-zeros, time,
/// conservation defects.
void log_remap_summary(const RemapSummary& summary);

} // namespace cartwheel
