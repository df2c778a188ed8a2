#pragma once
/// \file
/// The interpolation operator I_n^{n+1} (the paper's Eq. 6, Qhat^n = I Q^n): the sparse matrix
/// that carries the conserved state of the mesh of step n onto the mesh of step n+1, its file
/// (container kind remap_operator) and its application. How the weights are chosen is
/// remap/weights/build_operator.hpp's business (docs/remap.md).
///
/// Conventions (owned here):
/// - Rows are the control volumes of mesh n+1, columns those of mesh n, both in their mesh's
///   storage order. Q holds per-cell *intensive* values (conserved variables per unit volume),
///   so the content a cell holds is V Q. An operator is conservative if for every column i
///   sum_j V_j^{n+1} I_ji = V_i^n (the column sums of diag(V^{n+1}) I diag(V^n)^-1 are 1):
///   then sum_j V_j^{n+1} Qhat_j = sum_i V_i^n Q_i for every variable.
/// - CSR storage in memory: row j's entries are column[row_start[j] .. row_start[j+1]), sorted by
///   column, with the matching weights. A row may be empty (a cell whose value cannot be
///   drawn from anywhere; the builder reports it).
/// - The identity (two identical meshes) stores no matrix: `identity` is set and the CSR
///   arrays are empty; apply_remap() copies.
/// - The operator names the two meshes it maps between by their content ids
///   (ContainerReader::content_id(), the value write_mesh returns) and cell counts; reading it
///   for other meshes is refused.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace cartwheel {

/// What the operator does with swept cells (fluid at one step, inside the body at the other).
enum class SweptCellTreatment : std::uint8_t {
    /// Vanishing cells give their content to fluid neighbours, appearing cells draw theirs from
    /// neighbours that are debited by as much: totals are kept (the default).
    conservative = 0,
    /// The method paper's approximation: appearing cells take the neighbours' average, nobody
    /// is debited; vanishing cells are dropped. Not conservative (the defect is reported).
    paper = 1,
};

/// "conservative" or "paper", for logs and file metadata.
const char* swept_cell_treatment_name(SweptCellTreatment treatment);

/// I_n^{n+1} between two meshes of the same dimension. Owns its arrays.
struct RemapOperator {
    int dimension = 0;            ///< 2 or 3
    std::uint64_t from_id = 0;    ///< content id of mesh n
    std::uint64_t to_id = 0;      ///< content id of mesh n+1
    std::uint64_t from_cells = 0; ///< control volumes of mesh n (columns)
    std::uint64_t to_cells = 0;   ///< control volumes of mesh n+1 (rows)
    bool identity = false;        ///< the meshes are identical: no matrix stored
    SweptCellTreatment swept = SweptCellTreatment::conservative;
    std::vector<std::int64_t> row_start; ///< to_cells + 1 offsets (empty for the identity)
    std::vector<std::int32_t> column;    ///< cell of mesh n, per entry
    std::vector<double> weight;          ///< per entry

    /// Stored entries (0 for the identity).
    std::size_t nonzeros() const { return weight.size(); }
};

/// The identity between two identical meshes of `cells` control volumes.
RemapOperator identity_operator(int dimension, std::uint64_t cells);

/// Structural checks: sizes agree, offsets non-decreasing from 0 to the entry count, columns in
/// range and sorted within a row, weights finite; the identity square and without a matrix.
/// Returns "" if consistent, else the first problem in one line.
std::string check_remap_operator(const RemapOperator& op);

/// Writes `op` atomically as a container of kind remap_operator; returns its content id.
/// Throws std::invalid_argument if check_remap_operator finds a problem.
std::uint64_t write_remap_operator(const std::filesystem::path& path, const RemapOperator& op);

/// Reads an operator (checksums verified, structure checked) that must map the mesh of
/// content id `expected_from_id` onto the one of `expected_to_id`. Throws InputError with a
/// one-line reason naming the file: not an operator, truncated or corrupt, inconsistent, or
/// made for other meshes (saying so when it maps the two the other way round).
RemapOperator read_remap_operator(const std::filesystem::path& path, std::uint64_t expected_from_id,
                                  std::uint64_t expected_to_id);

/// Qhat = I Q for `vars` variables per cell (named apply_remap, not apply: an unqualified call
/// with std::vector arguments would find std::apply by argument-dependent lookup): `q` holds
/// from_cells * vars values, cell-major (q[i * vars + v]); `out` receives to_cells * vars values.
/// Rows in parallel (TBB). Throws std::invalid_argument if the sizes do not match the operator.
void apply_remap(const RemapOperator& op, std::span<const double> q, int vars,
                 std::span<double> out);

/// The same for per-cell state vectors (the solver's Conserved<Dim>, N = Dim + 2).
template <int N> std::vector<Eigen::Matrix<double, N, 1>>
apply_remap(const RemapOperator& op, const std::vector<Eigen::Matrix<double, N, 1>>& q) {
    std::vector<Eigen::Matrix<double, N, 1>> out(static_cast<std::size_t>(op.to_cells));
    apply_remap(op, std::span<const double>(q.empty() ? nullptr : q.front().data(), q.size() * N),
                N, std::span<double>(out.empty() ? nullptr : out.front().data(), out.size() * N));
    return out;
}

/// Relative conservation defect of applying `op` to `q` (layout as in apply_remap), per variable v:
/// (sum_j V_j^{n+1} Qhat_jv - sum_i V_i^n Q_iv) / sum_i V_i^n |Q_iv| (0 where the
/// denominator is 0). Sums are compensated (Neumaier), so the figure is the operator's, not the
/// summation's.
std::vector<double> conservation_defect(const RemapOperator& op,
                                        std::span<const double> from_volume,
                                        std::span<const double> to_volume,
                                        std::span<const double> q, int vars);

/// max_i |sum_j V_j^{n+1} I_ji / V_i^n - 1|: how far the worst column is from conservative.
double max_column_defect(const RemapOperator& op, std::span<const double> from_volume,
                         std::span<const double> to_volume);

} // namespace cartwheel
