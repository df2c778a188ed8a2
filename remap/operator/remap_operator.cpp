#include "remap/operator/remap_operator.hpp"

#include "common/core/error.hpp"
#include "common/io/container.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

/// Neumaier's compensated sum.
struct CompensatedSum {
    double sum = 0.0;
    double carry = 0.0;
    void add(double x) {
        const double t = sum + x;
        carry += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
        sum = t;
    }
    double value() const { return sum + carry; }
};

// Section "operator.meshes": from_id, to_id, from_cells, to_cells.
constexpr const char* meshes_section = "operator.meshes";

std::string id_text(std::uint64_t id) { return fmt::format("{:016x}", id); }

/// The matrix as stored. Most rows of an operator are cells present unchanged at both steps: one
/// entry of weight exactly 1, and runs of them map consecutive rows onto consecutive columns
/// (both meshes are in space-filling-curve order). Those are stored as runs, section
/// "unit.runs" (row, column, length triples: rows row + k take column + k with weight 1); the
/// other rows as a sparse list of rows, "rest.row" (ascending), "rest.count" (entries each)
/// and their "rest.column" and "rest.weight". About a quarter of the plain CSR's bytes for
/// the quickstart's canard pair (docs/remap.md).
struct StoredMatrix {
    std::vector<std::int64_t> runs; ///< (row, column, length) triples
    std::vector<std::int32_t> rest_row;
    std::vector<std::uint32_t> rest_count;
    std::vector<std::int32_t> rest_column;
    std::vector<double> rest_weight;
};

bool is_unit_row(const RemapOperator& op, std::size_t j) {
    return op.row_start[j + 1] - op.row_start[j] == 1 &&
           op.weight[static_cast<std::size_t>(op.row_start[j])] == 1.0;
}

StoredMatrix stored_matrix(const RemapOperator& op) {
    StoredMatrix m;
    for (std::size_t j = 0; j < op.to_cells; ++j) {
        const auto first = static_cast<std::size_t>(op.row_start[j]);
        if (is_unit_row(op, j)) {
            const std::int64_t column = op.column[first];
            const std::size_t n = m.runs.size();
            if (n >= 3 && m.runs[n - 3] + m.runs[n - 1] == static_cast<std::int64_t>(j) &&
                m.runs[n - 2] + m.runs[n - 1] == column)
                ++m.runs[n - 1];
            else
                m.runs.insert(m.runs.end(), {static_cast<std::int64_t>(j), column, 1});
            continue;
        }
        const auto last = static_cast<std::size_t>(op.row_start[j + 1]);
        m.rest_row.push_back(static_cast<std::int32_t>(j));
        m.rest_count.push_back(static_cast<std::uint32_t>(last - first));
        m.rest_column.insert(m.rest_column.end(),
                             op.column.begin() + static_cast<std::ptrdiff_t>(first),
                             op.column.begin() + static_cast<std::ptrdiff_t>(last));
        m.rest_weight.insert(m.rest_weight.end(),
                             op.weight.begin() + static_cast<std::ptrdiff_t>(first),
                             op.weight.begin() + static_cast<std::ptrdiff_t>(last));
    }
    return m;
}

/// The CSR arrays of `op` (to_cells set) from the stored form; "" or the first inconsistency.
std::string expand_matrix(const StoredMatrix& m, RemapOperator& op) {
    if (op.to_cells > static_cast<std::uint64_t>(INT32_MAX))
        return "more rows than 32-bit indices hold";
    if (m.runs.size() % 3 != 0) return "unit runs not in triples";
    if (m.rest_row.size() != m.rest_count.size()) return "rest rows and counts differ in number";
    if (m.rest_column.size() != m.rest_weight.size())
        return "rest columns and weights differ in number";
    const std::size_t rows = op.to_cells;
    // Entries per row: -1 = not yet given.
    std::vector<std::int64_t> count(rows, -1);
    std::uint64_t entries = 0;
    for (std::size_t r = 0; r < m.runs.size(); r += 3) {
        const std::int64_t row = m.runs[r], length = m.runs[r + 2];
        if (row < 0 || length < 1 || static_cast<std::uint64_t>(row + length) > rows)
            return fmt::format("unit run {} out of range", r / 3);
        for (std::int64_t k = 0; k < length; ++k) {
            if (count[static_cast<std::size_t>(row + k)] >= 0)
                return fmt::format("row {} given twice", row + k);
            count[static_cast<std::size_t>(row + k)] = 1;
        }
        entries += static_cast<std::uint64_t>(length);
    }
    std::uint64_t rest_entries = 0;
    for (std::size_t r = 0; r < m.rest_row.size(); ++r) {
        const std::int32_t row = m.rest_row[r];
        if (row < 0 || static_cast<std::uint64_t>(row) >= rows)
            return fmt::format("rest row {} out of range", row);
        if (count[static_cast<std::size_t>(row)] >= 0)
            return fmt::format("row {} given twice", row);
        count[static_cast<std::size_t>(row)] = m.rest_count[r];
        rest_entries += m.rest_count[r];
    }
    if (rest_entries != m.rest_column.size()) return "rest counts do not span the rest entries";
    entries += rest_entries;
    op.row_start.assign(rows + 1, 0);
    for (std::size_t j = 0; j < rows; ++j) {
        if (count[j] < 0) return fmt::format("row {} is not stored", j);
        op.row_start[j + 1] = op.row_start[j] + count[j];
    }
    op.column.assign(entries, 0);
    op.weight.assign(entries, 1.0);
    for (std::size_t r = 0; r < m.runs.size(); r += 3)
        for (std::int64_t k = 0; k < m.runs[r + 2]; ++k) {
            const auto e =
                static_cast<std::size_t>(op.row_start[static_cast<std::size_t>(m.runs[r] + k)]);
            const std::int64_t column = m.runs[r + 1] + k;
            if (column < 0 || column > INT32_MAX)
                return fmt::format("unit run {} names column {}", r / 3, column);
            op.column[e] = static_cast<std::int32_t>(column);
        }
    std::size_t from = 0;
    for (std::size_t r = 0; r < m.rest_row.size(); ++r) {
        const auto e =
            static_cast<std::size_t>(op.row_start[static_cast<std::size_t>(m.rest_row[r])]);
        std::copy_n(m.rest_column.begin() + static_cast<std::ptrdiff_t>(from), m.rest_count[r],
                    op.column.begin() + static_cast<std::ptrdiff_t>(e));
        std::copy_n(m.rest_weight.begin() + static_cast<std::ptrdiff_t>(from), m.rest_count[r],
                    op.weight.begin() + static_cast<std::ptrdiff_t>(e));
        from += m.rest_count[r];
    }
    return {};
}

} // namespace

const char* swept_cell_treatment_name(SweptCellTreatment treatment) {
    return treatment == SweptCellTreatment::paper ? "paper" : "conservative";
}

RemapOperator identity_operator(int dimension, std::uint64_t cells) {
    RemapOperator op;
    op.dimension = dimension;
    op.from_cells = cells;
    op.to_cells = cells;
    op.identity = true;
    return op;
}

std::string check_remap_operator(const RemapOperator& op) {
    if (op.dimension != 2 && op.dimension != 3)
        return fmt::format("invalid dimension {}", op.dimension);
    if (op.identity) {
        if (op.from_cells != op.to_cells) return "an identity between meshes of different sizes";
        if (!op.row_start.empty() || !op.column.empty() || !op.weight.empty())
            return "an identity with a stored matrix";
        return {};
    }
    if (op.from_cells > static_cast<std::uint64_t>(INT32_MAX))
        return "more columns than 32-bit indices hold";
    if (op.row_start.size() != op.to_cells + 1)
        return fmt::format("{} row offsets for {} rows", op.row_start.size(), op.to_cells);
    if (op.column.size() != op.weight.size())
        return fmt::format("{} columns but {} weights", op.column.size(), op.weight.size());
    if (op.row_start.front() != 0 ||
        op.row_start.back() != static_cast<std::int64_t>(op.weight.size()))
        return "row offsets do not span the entries";
    for (std::size_t j = 0; j < op.to_cells; ++j) {
        const std::int64_t first = op.row_start[j];
        const std::int64_t last = op.row_start[j + 1];
        if (last < first) return fmt::format("row {} has decreasing offsets", j);
        for (std::int64_t k = first; k < last; ++k) {
            const auto e = static_cast<std::size_t>(k);
            if (op.column[e] < 0 || static_cast<std::uint64_t>(op.column[e]) >= op.from_cells)
                return fmt::format("row {} names column {} of {}", j, op.column[e], op.from_cells);
            if (k > first && op.column[e] <= op.column[e - 1])
                return fmt::format("row {} has unsorted or repeated columns", j);
            if (!std::isfinite(op.weight[e]))
                return fmt::format("row {} has a weight not finite", j);
        }
    }
    return {};
}

std::uint64_t write_remap_operator(const std::filesystem::path& path, const RemapOperator& op) {
    if (const std::string problem = check_remap_operator(op); !problem.empty())
        throw std::invalid_argument("write_remap_operator: " + problem);
    ContainerWriter w(ContainerKind::remap_operator, op.dimension);
    w.set_metadata("identity", op.identity ? "yes" : "no");
    w.set_metadata("swept_cells", swept_cell_treatment_name(op.swept));
    w.set_metadata("from_id", id_text(op.from_id));
    w.set_metadata("to_id", id_text(op.to_id));
    const std::array<std::uint64_t, 4> meshes{op.from_id, op.to_id, op.from_cells, op.to_cells};
    w.add_array(meshes_section, std::span<const std::uint64_t>(meshes));
    StoredMatrix m; // the writer keeps views of its arrays until write()
    if (!op.identity) {
        m = stored_matrix(op);
        w.add_array("unit.runs", m.runs);
        w.add_array("rest.row", m.rest_row);
        w.add_array("rest.count", m.rest_count);
        w.add_array("rest.column", m.rest_column);
        w.add_array("rest.weight", m.rest_weight);
    }
    return w.write(path);
}

RemapOperator read_remap_operator(const std::filesystem::path& path, std::uint64_t expected_from_id,
                                  std::uint64_t expected_to_id) {
    const ContainerReader r(path, ContainerKind::remap_operator);
    const std::string file = path.string();
    RemapOperator op;
    op.dimension = r.dimension();
    const auto meshes = r.array<std::uint64_t>(meshes_section);
    if (meshes.size() != 4) throw InputError(fmt::format("{}: invalid meshes section", file));
    op.from_id = meshes[0];
    op.to_id = meshes[1];
    op.from_cells = meshes[2];
    op.to_cells = meshes[3];
    if (op.from_id != expected_from_id || op.to_id != expected_to_id) {
        const bool swapped = op.from_id == expected_to_id && op.to_id == expected_from_id;
        throw InputError(fmt::format(
            "{}: the operator maps mesh {} onto mesh {}, not {} onto {}{}", file,
            id_text(op.from_id), id_text(op.to_id), id_text(expected_from_id),
            id_text(expected_to_id),
            swapped ? " (it maps these meshes the other way round: step n+1 onto step n)"
                    : " (it was built for other meshes)"));
    }
    const std::string identity = r.metadata("identity");
    if (identity != "yes" && identity != "no")
        throw InputError(fmt::format("{}: missing or invalid identity metadata", file));
    op.identity = identity == "yes";
    const std::string swept = r.metadata("swept_cells");
    if (swept != "conservative" && swept != "paper")
        throw InputError(fmt::format("{}: missing or invalid swept_cells metadata", file));
    op.swept = swept == "paper" ? SweptCellTreatment::paper : SweptCellTreatment::conservative;
    if (!op.identity) {
        if (!r.has("unit.runs"))
            throw InputError(fmt::format("{}: no unit.runs section (an operator written before "
                                         "the run-length format: rebuild it with remap)",
                                         file));
        StoredMatrix m;
        m.runs = r.array<std::int64_t>("unit.runs");
        m.rest_row = r.array<std::int32_t>("rest.row");
        m.rest_count = r.array<std::uint32_t>("rest.count");
        m.rest_column = r.array<std::int32_t>("rest.column");
        m.rest_weight = r.array<double>("rest.weight");
        if (const std::string problem = expand_matrix(m, op); !problem.empty())
            throw InputError(fmt::format("{}: inconsistent operator: {}", file, problem));
    }
    if (const std::string problem = check_remap_operator(op); !problem.empty())
        throw InputError(fmt::format("{}: inconsistent operator: {}", file, problem));
    return op;
}

void apply_remap(const RemapOperator& op, std::span<const double> q, int vars,
                 std::span<double> out) {
    const auto v = static_cast<std::size_t>(vars);
    if (vars < 1 || q.size() != op.from_cells * v || out.size() != op.to_cells * v)
        throw std::invalid_argument(fmt::format(
            "apply_remap: {} values in, {} out for {} variables, but the operator maps {} cells "
            "onto {}",
            q.size(), out.size(), vars, op.from_cells, op.to_cells));
    if (op.identity) {
        std::copy(q.begin(), q.end(), out.begin());
        return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, op.to_cells, 4096),
                      [&](const tbb::blocked_range<std::size_t>& rows) {
                          for (std::size_t j = rows.begin(); j != rows.end(); ++j) {
                              double* o = out.data() + j * v;
                              std::fill(o, o + v, 0.0);
                              const auto first = static_cast<std::size_t>(op.row_start[j]);
                              const auto last = static_cast<std::size_t>(op.row_start[j + 1]);
                              for (std::size_t k = first; k < last; ++k) {
                                  const double w = op.weight[k];
                                  const double* in =
                                      q.data() + static_cast<std::size_t>(op.column[k]) * v;
                                  for (std::size_t c = 0; c < v; ++c) o[c] += w * in[c];
                              }
                          }
                      });
}

std::vector<double> conservation_defect(const RemapOperator& op,
                                        std::span<const double> from_volume,
                                        std::span<const double> to_volume,
                                        std::span<const double> q, int vars) {
    if (from_volume.size() != op.from_cells || to_volume.size() != op.to_cells)
        throw std::invalid_argument("conservation_defect: volumes do not match the operator");
    const auto v = static_cast<std::size_t>(vars);
    std::vector<double> qhat(op.to_cells * v);
    apply_remap(op, q, vars, qhat);
    std::vector<double> defect(v, 0.0);
    for (std::size_t c = 0; c < v; ++c) {
        CompensatedSum before, after, scale;
        for (std::size_t i = 0; i < op.from_cells; ++i) {
            before.add(from_volume[i] * q[i * v + c]);
            scale.add(from_volume[i] * std::abs(q[i * v + c]));
        }
        for (std::size_t j = 0; j < op.to_cells; ++j) after.add(to_volume[j] * qhat[j * v + c]);
        const double s = scale.value();
        defect[c] = s > 0 ? (after.value() - before.value()) / s : 0.0;
    }
    return defect;
}

double max_column_defect(const RemapOperator& op, std::span<const double> from_volume,
                         std::span<const double> to_volume) {
    if (from_volume.size() != op.from_cells || to_volume.size() != op.to_cells)
        throw std::invalid_argument("max_column_defect: volumes do not match the operator");
    if (op.identity) {
        double worst = 0.0;
        for (std::size_t i = 0; i < op.from_cells; ++i)
            worst = std::max(worst, std::abs(to_volume[i] / from_volume[i] - 1.0));
        return worst;
    }
    std::vector<CompensatedSum> sums(op.from_cells);
    for (std::size_t j = 0; j < op.to_cells; ++j)
        for (auto k = static_cast<std::size_t>(op.row_start[j]);
             k < static_cast<std::size_t>(op.row_start[j + 1]); ++k)
            sums[static_cast<std::size_t>(op.column[k])].add(to_volume[j] * op.weight[k]);
    double worst = 0.0;
    for (std::size_t i = 0; i < op.from_cells; ++i)
        worst = std::max(worst, std::abs(sums[i].value() / from_volume[i] - 1.0));
    return worst;
}

} // namespace cartwheel
