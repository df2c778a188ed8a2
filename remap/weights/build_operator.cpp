#include "remap/weights/build_operator.hpp"

#include "common/core/error.hpp"
#include "remap/weights/matching.hpp"
#include "remap/weights/swept_cells.hpp"

#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

using Triplet = Eigen::Triplet<double>;
using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <int Dim> bool identical_cells(const CartesianMesh<Dim>& a, const CartesianMesh<Dim>& b) {
    return a.morton == b.morton && a.level == b.level && a.region == b.region &&
           a.flags == b.flags && a.volume == b.volume;
}

bool is_cut(std::uint8_t flags) { return (flags & cell_cut) != 0; }

/// The pool weights of one group (rules of the header table): triplets (row, column, weight)
/// into `out`, the rule of each of its mesh n+1 rows into `rule`.
template <int Dim> void group_weights(const LeafGroup& g, const CartesianMesh<Dim>& from,
                                      const CartesianMesh<Dim>& to, const CellPools& pools,
                                      std::vector<Triplet>& out, std::vector<std::uint8_t>& rule) {
    const auto from_pool = [&](std::int32_t i) { return pools.from[static_cast<std::size_t>(i)]; };
    const auto to_pool = [&](std::int32_t j) { return pools.to[static_cast<std::size_t>(j)]; };
    const auto vf = [&](std::int32_t i) { return from.volume[static_cast<std::size_t>(i)]; };
    const auto vt = [&](std::int32_t j) { return to.volume[static_cast<std::size_t>(j)]; };
    const bool same = g.kind == GroupKind::same_leaf;

    // Pools whose few-side cell is a cell i of mesh n: one column, rows J.
    for (std::int32_t i = g.from_first; i < g.from_end; ++i) {
        const std::int64_t pool = from_pool(i);
        if (pool != 2 * static_cast<std::int64_t>(i)) continue;
        double total = 0.0;
        std::int32_t rows = 0, last = -1;
        for (std::int32_t j = g.to_first; j < g.to_end; ++j)
            if (to_pool(j) == pool) {
                total += vt(j);
                ++rows;
                last = j;
            }
        if (rows == 1) { // one cell each side: exactly V^n / V^{n+1}, one division
            RowRule r = row_fluid_volume;
            double w = vf(i) / vt(last);
            if (same && g.unchanged) {
                r = row_unchanged;
                w = 1.0;
            } else if (same) {
                r = is_cut(from.flags[static_cast<std::size_t>(i)]) &&
                            is_cut(to.flags[static_cast<std::size_t>(last)])
                        ? row_cut_both
                        : row_cut_once;
            }
            out.emplace_back(last, i, w);
            rule[static_cast<std::size_t>(last)] = r;
            continue;
        }
        const bool refined = g.unchanged && g.kind == GroupKind::from_coarser;
        const double w = refined ? 1.0 : vf(i) / total;
        for (std::int32_t j = g.to_first; j < g.to_end; ++j)
            if (to_pool(j) == pool) {
                out.emplace_back(j, i, w);
                rule[static_cast<std::size_t>(j)] = refined ? row_refined : row_fluid_volume;
            }
    }
    // Pools whose few-side cell is a cell j of mesh n+1: one row, columns I.
    for (std::int32_t j = g.to_first; j < g.to_end; ++j) {
        const std::int64_t pool = to_pool(j);
        if (pool != 2 * static_cast<std::int64_t>(j) + 1) continue;
        std::int32_t columns = 0, column = -1;
        for (std::int32_t i = g.from_first; i < g.from_end; ++i)
            if (from_pool(i) == pool) {
                out.emplace_back(j, i, vf(i) / vt(j));
                ++columns;
                column = i;
            }
        RowRule r = row_fluid_volume;
        if (g.unchanged && g.kind == GroupKind::to_coarser) r = row_coarsened;
        if (same && columns == 1) // several regions at n+1, this one matched alone
            r = is_cut(from.flags[static_cast<std::size_t>(column)]) &&
                        is_cut(to.flags[static_cast<std::size_t>(j)])
                    ? row_cut_both
                    : row_cut_once;
        rule[static_cast<std::size_t>(j)] = r;
    }
}

/// Copies a row-major Eigen matrix into the operator's CSR arrays, the rows in `changed`
/// replacing its own (exact zeros dropped).
void to_csr(const RowMatrix& w, const std::vector<std::pair<std::int32_t, SparseRow>>& changed,
            RemapOperator& op) {
    op.row_start.assign(static_cast<std::size_t>(w.rows()) + 1, 0);
    op.column.clear();
    op.weight.clear();
    op.column.reserve(static_cast<std::size_t>(w.nonZeros()));
    op.weight.reserve(static_cast<std::size_t>(w.nonZeros()));
    const auto push = [&](std::int32_t c, double v) {
        if (v == 0.0) return;
        op.column.push_back(c);
        op.weight.push_back(v);
    };
    auto next = changed.begin();
    for (Eigen::Index j = 0; j < w.rows(); ++j) {
        if (next != changed.end() && next->first == j) {
            for (const auto& [c, v] : next->second) push(c, v);
            ++next;
        } else { // setFromTriplets leaves the columns of a row sorted
            for (RowMatrix::InnerIterator it(w, j); it; ++it)
                push(static_cast<std::int32_t>(it.col()), it.value());
        }
        op.row_start[static_cast<std::size_t>(j) + 1] = static_cast<std::int64_t>(op.weight.size());
    }
}

template <int Dim> void check_conservation(const CartesianMesh<Dim>& from,
                                           const CartesianMesh<Dim>& to, const RemapOperator& op,
                                           RemapSummary& s) {
    const std::vector<double> uniform = remap_uniform_state<Dim>(from.cell_count());
    s.uniform_defect = conservation_defect(op, from.volume, to.volume, uniform, Dim + 2);
    s.field_defect =
        conservation_defect(op, from.volume, to.volume, remap_test_field(from), Dim + 2);
    s.max_column_defect = max_column_defect(op, from.volume, to.volume);
    s.nonzeros = op.nonzeros();
    if (op.identity) {
        s.min_weight = s.max_weight = s.min_row_sum = s.max_row_sum = 1.0;
        return;
    }
    if (!op.weight.empty()) {
        const auto [lo, hi] = std::minmax_element(op.weight.begin(), op.weight.end());
        s.min_weight = *lo;
        s.max_weight = *hi;
    }
    s.min_row_sum = std::numeric_limits<double>::infinity();
    s.max_row_sum = -s.min_row_sum;
    for (std::size_t j = 0; j < op.to_cells; ++j) {
        double sum = 0.0;
        for (auto k = static_cast<std::size_t>(op.row_start[j]);
             k < static_cast<std::size_t>(op.row_start[j + 1]); ++k)
            sum += op.weight[k];
        s.min_row_sum = std::min(s.min_row_sum, sum);
        if (sum < 0.1 || sum > 10.0) ++s.strong_volume_change;
        s.max_row_sum = std::max(s.max_row_sum, sum);
    }
}

} // namespace

template <int Dim> RemapBuild build_remap_operator(const CartesianMesh<Dim>& from,
                                                   const CartesianMesh<Dim>& to,
                                                   const RemapOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    if (!same_grid(from, to))
        throw InputError("the two meshes have different root boxes or root cells (an operator "
                         "maps between meshes of one domain)");
    RemapBuild b;
    RemapSummary& s = b.summary;
    s.dimension = Dim;
    s.from_cells = from.cell_count();
    s.to_cells = to.cell_count();
    s.swept = options.swept;
    b.row_rule.assign(to.cell_count(), row_unchanged);

    if (identical_cells(from, to)) {
        b.op = identity_operator(Dim, from.cell_count());
        b.op.swept = options.swept;
        s.identity = true;
        s.rows[row_unchanged] = to.cell_count();
        s.seconds = seconds_since(start);
        check_conservation(from, to, b.op, s);
        return b;
    }

    spdlog::debug("identity check: {:.3f} s", seconds_since(start));
    const std::vector<LeafGroup> groups = leaf_groups(from, to);
    spdlog::debug("leaf groups: {} in {:.3f} s", groups.size(), seconds_since(start));
    const CellPools pools = assign_pools(groups, from, to);
    s.groups = groups.size();
    s.matching_seconds = seconds_since(start);

    // Pool weights, groups in parallel chunks, concatenated in group order (deterministic).
    constexpr std::size_t chunk = 4096;
    const std::size_t chunks = (groups.size() + chunk - 1) / chunk;
    std::vector<std::vector<Triplet>> parts(chunks);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t k = range.begin(); k != range.end(); ++k)
                              for (std::size_t g = k * chunk;
                                   g < std::min(groups.size(), (k + 1) * chunk); ++g)
                                  group_weights(groups[g], from, to, pools, parts[k], b.row_rule);
                      });
    spdlog::debug("pool weights: {:.3f} s", seconds_since(start));
    const SweptTransfers swept = swept_transfers(from, to, groups, pools, options.swept,
                                                 options.max_rings, options.debit_ratio);
    std::vector<Triplet> w0_entries;
    std::size_t count = swept.gifts.size();
    for (const auto& p : parts) count += p.size();
    w0_entries.reserve(count);
    for (auto& p : parts) {
        w0_entries.insert(w0_entries.end(), p.begin(), p.end());
        std::vector<Triplet>().swap(p);
    }
    w0_entries.insert(w0_entries.end(), swept.gifts.begin(), swept.gifts.end());

    const auto rows = static_cast<Eigen::Index>(to.cell_count());
    const auto columns = static_cast<Eigen::Index>(from.cell_count());
    RowMatrix w(rows, columns);
    spdlog::debug("swept cells: {:.3f} s", seconds_since(start));
    w.setFromTriplets(w0_entries.begin(), w0_entries.end());
    std::vector<Triplet>().swap(w0_entries);
    w.makeCompressed();
    const std::vector<std::pair<std::int32_t, SparseRow>> drawn =
        draw_appearing(swept, w, to.volume, options.swept);
    b.op.dimension = Dim;
    b.op.from_cells = from.cell_count();
    b.op.to_cells = to.cell_count();
    b.op.swept = options.swept;
    to_csr(w, drawn, b.op);
    spdlog::debug("assembly: {:.3f} s", seconds_since(start));

    // Row rules of the swept cells and the rows they changed.
    for (std::int32_t j : swept.appearing) b.row_rule[static_cast<std::size_t>(j)] = row_appearing;
    for (const Triplet& t : swept.gifts)
        b.row_rule[static_cast<std::size_t>(t.row())] |= row_swept_neighbour;
    for (const auto& [j, row] : drawn)
        if (b.row_rule[static_cast<std::size_t>(j)] != row_appearing)
            b.row_rule[static_cast<std::size_t>(j)] |= row_swept_neighbour;
    for (std::uint8_t r : b.row_rule) {
        ++s.rows[r & ~row_swept_neighbour];
        if (r & row_swept_neighbour) ++s.swept_neighbours;
    }
    s.vanishing = swept.vanishing.size();
    s.stranded = swept.stranded_vanishing + swept.stranded_appearing;
    s.seconds = seconds_since(start);
    check_conservation(from, to, b.op, s);
    return b;
}

template <int Dim> std::vector<double> remap_test_field(const CartesianMesh<Dim>& mesh) {
    constexpr int vars = Dim + 2;
    std::vector<double> q(mesh.cell_count() * vars);
    for (std::size_t i = 0; i < mesh.cell_count(); ++i) {
        std::array<double, Dim> s{};
        for (int a = 0; a < Dim; ++a)
            s[a] = (mesh.centroid[i][a] - mesh.lo[a]) / (mesh.hi[a] - mesh.lo[a]);
        for (int v = 0; v < vars; ++v) {
            double phase = 0.37 * (v + 1);
            for (int a = 0; a < Dim; ++a) phase += (a + 1 + v) * std::numbers::pi * s[a];
            q[i * vars + static_cast<std::size_t>(v)] =
                1.0 + 0.5 * std::sin(3.0 * phase) * std::cos(5.0 * s[0] + v);
        }
    }
    return q;
}

template <int Dim> std::vector<double> remap_uniform_state(std::size_t cells) {
    constexpr double gamma = 1.4, mach = 2.0;
    const double a = 5.0 * std::numbers::pi / 180.0, b = 3.0 * std::numbers::pi / 180.0;
    std::array<double, Dim + 2> q{};
    q[0] = 1.0;
    if constexpr (Dim == 3) {
        q[1] = mach * std::cos(a) * std::cos(b);
        q[2] = -mach * std::sin(b);
        q[3] = mach * std::sin(a) * std::cos(b);
    } else {
        q[1] = mach * std::cos(a);
        q[2] = mach * std::sin(a);
    }
    q[Dim + 1] = 1.0 / gamma / (gamma - 1.0) + 0.5 * mach * mach;
    std::vector<double> out(cells * (Dim + 2));
    for (std::size_t i = 0; i < cells; ++i)
        std::copy(q.begin(), q.end(), out.begin() + static_cast<std::ptrdiff_t>(i * (Dim + 2)));
    return out;
}

void log_remap_summary(const RemapSummary& s) {
    const auto defects = [](const std::vector<double>& d) {
        std::string text;
        for (double x : d) text += fmt::format(" {:.2e}", x);
        return text;
    };
    spdlog::info("cells: {} at step n, {} at step n+1 ({}D)", s.from_cells, s.to_cells,
                 s.dimension);
    if (s.identity) {
        spdlog::info("identical meshes: the identity (no matrix stored)");
    } else {
        const auto& r = s.rows;
        spdlog::info("rows: {} unchanged (weight 1), volume-weighted {} exact ({} refined, {} "
                     "coarsened) + {} by fluid volume, {} cut at both (V^n/V^n+1), {} cut at "
                     "one step",
                     r[row_unchanged], r[row_refined] + r[row_coarsened], r[row_refined],
                     r[row_coarsened], r[row_fluid_volume], r[row_cut_both], r[row_cut_once]);
        spdlog::info("swept cells ({}): {} vanishing, {} appearing, {} rows of neighbours "
                     "changed, {} stranded",
                     swept_cell_treatment_name(s.swept), s.vanishing, r[row_appearing],
                     s.swept_neighbours, s.stranded);
        spdlog::info(
            "operator: {} non-zeros ({:.3f} per row), weights in [{:.6g}, {:.6g}], row "
            "sums (Qhat/Q of a constant) in [{:.6g}, {:.6g}] ({} outside [0.1, 10]), {} leaf "
            "groups",
            s.nonzeros, s.to_cells ? double(s.nonzeros) / double(s.to_cells) : 0.0, s.min_weight,
            s.max_weight, s.min_row_sum, s.max_row_sum, s.strong_volume_change, s.groups);
        if (s.min_row_sum <= 0.0)
            spdlog::warn("a row sum is not positive: a positive state may not stay positive");
    }
    spdlog::info("built in {:.3f} s (matching {:.3f} s)", s.seconds, s.matching_seconds);
    spdlog::info("conservation, relative defect per variable: uniform freestream{}; test "
                 "field{}; worst column {:.2e}",
                 defects(s.uniform_defect), defects(s.field_defect), s.max_column_defect);
    if (s.swept == SweptCellTreatment::paper)
        spdlog::info("--paper-swept-cells: the defects above are the paper approximation's");
}

template RemapBuild build_remap_operator(const CartesianMesh<2>&, const CartesianMesh<2>&,
                                         const RemapOptions&);
template RemapBuild build_remap_operator(const CartesianMesh<3>&, const CartesianMesh<3>&,
                                         const RemapOptions&);
template std::vector<double> remap_test_field(const CartesianMesh<2>&);
template std::vector<double> remap_test_field(const CartesianMesh<3>&);
template std::vector<double> remap_uniform_state<2>(std::size_t);
template std::vector<double> remap_uniform_state<3>(std::size_t);

} // namespace cartwheel
