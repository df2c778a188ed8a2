#include "solver/unsteady/remapped_states.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace cartwheel {

namespace {

/// Neumaier's compensated sum of V_i Q_i.
template <int Dim> Conserved<Dim> compensated_totals(const std::vector<double>& volume,
                                                     const std::vector<Conserved<Dim>>& q) {
    Conserved<Dim> sum = Conserved<Dim>::Zero(), carry = Conserved<Dim>::Zero();
    for (std::size_t i = 0; i < q.size(); ++i)
        for (int e = 0; e < Dim + 2; ++e) {
            const double x = volume[i] * q[i][e];
            const double t = sum[e] + x;
            carry[e] += std::abs(sum[e]) >= std::abs(x) ? (sum[e] - t) + x : (x - t) + sum[e];
            sum[e] = t;
        }
    return sum + carry;
}

/// Mixes the face neighbourhood of every extreme or non-physical control volume (see
/// remap_states); returns the number of mixings.
template <int Dim>
std::size_t redistribute_extremes(const FlowLevel<Dim>& level, std::vector<Conserved<Dim>>& q) {
    // Face neighbours of every volume, each once (merged volumes share several faces).
    const std::size_t n = level.cell_count();
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    pairs.reserve(2 * level.face_count());
    for (const auto& f : level.face_cells) {
        pairs.emplace_back(static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[1]));
        pairs.emplace_back(static_cast<std::size_t>(f[1]), static_cast<std::size_t>(f[0]));
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    std::vector<std::size_t> first(n + 1, 0), neighbour(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        ++first[pairs[k].first + 1];
        neighbour[k] = pairs[k].second;
    }
    for (std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
    const double r = remap_extreme_ratio;
    auto within = [r](double value, double mean) { return value <= r * mean && value * r >= mean; };
    std::size_t mixings = 0;
    for (int sweep = 0; sweep < 4; ++sweep) {
        std::size_t this_sweep = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (first[i] == first[i + 1]) continue; // no neighbour to mix with
            Conserved<Dim> content = level.volume[i] * q[i];
            double volume = level.volume[i];
            for (std::size_t k = first[i]; k < first[i + 1]; ++k) {
                content += level.volume[neighbour[k]] * q[neighbour[k]];
                volume += level.volume[neighbour[k]];
            }
            const Conserved<Dim> mean = content / volume;
            const bool extreme = !is_physical<Dim>(q[i]) || !within(q[i][0], mean[0]) ||
                                 !within(internal_energy<Dim>(q[i]), internal_energy<Dim>(mean));
            if (!extreme || !is_physical<Dim>(mean)) continue;
            q[i] = mean;
            for (std::size_t k = first[i]; k < first[i + 1]; ++k) q[neighbour[k]] = mean;
            ++this_sweep;
        }
        mixings += this_sweep;
        if (this_sweep == 0) break;
    }
    return mixings;
}

} // namespace

template <int Dim> std::vector<Conserved<Dim>>
states_of_mesh_cells(const FlowLevel<Dim>& fine, const std::vector<Conserved<Dim>>& q) {
    if (fine.control_volume.empty()) return q;
    std::vector<Conserved<Dim>> cells(fine.control_volume.size());
    for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = q[fine.control_volume_of(i)];
    return cells;
}

template <int Dim>
std::vector<Conserved<Dim>> states_of_control_volumes(const FlowLevel<Dim>& fine,
                                                      const std::vector<double>& cell_volume,
                                                      const std::vector<Conserved<Dim>>& q_cells) {
    if (fine.control_volume.empty()) return q_cells;
    std::vector<Conserved<Dim>> q(fine.cell_count(), Conserved<Dim>::Zero());
    for (std::size_t i = 0; i < q_cells.size(); ++i)
        q[fine.control_volume_of(i)] += cell_volume[i] * q_cells[i];
    for (std::size_t c = 0; c < q.size(); ++c) q[c] /= fine.volume[c];
    return q;
}

template <int Dim>
Conserved<Dim> conserved_totals(const FlowLevel<Dim>& level, const std::vector<Conserved<Dim>>& q) {
    return compensated_totals<Dim>(level.volume, q);
}

template <int Dim> std::vector<Conserved<Dim>>
remap_states(const RemapOperator& op, const FlowLevel<Dim>& from,
             const std::vector<double>& from_cell_volume, const FlowLevel<Dim>& to,
             const std::vector<double>& to_cell_volume, const std::vector<Conserved<Dim>>& q,
             RemapRecord<Dim>& record) {
    if (op.from_cells != from_cell_volume.size() || op.to_cells != to_cell_volume.size())
        throw std::invalid_argument("remap_states: the operator is not between these meshes");
    record = RemapRecord<Dim>{};
    record.before = conserved_totals(from, q);
    const std::vector<Conserved<Dim>> cells =
        apply_remap<Dim + 2>(op, states_of_mesh_cells(from, q));
    std::vector<Conserved<Dim>> out = states_of_control_volumes(to, to_cell_volume, cells);

    double rho_max = 0.0, rho_min = std::numeric_limits<double>::infinity();
    record.non_physical = 0;
    for (const auto& s : q) {
        rho_max = std::max(rho_max, s[0]);
        rho_min = std::min(rho_min, s[0]);
    }
    double out_max = 0.0, out_min = std::numeric_limits<double>::infinity();
    for (const auto& state : out) {
        out_max = std::max(out_max, state[0]);
        out_min = std::min(out_min, state[0]);
        record.non_physical += is_physical<Dim>(state) ? 0 : 1;
    }
    record.largest_density_ratio = rho_max > 0.0 ? out_max / rho_max : 1.0;
    record.smallest_density_ratio = rho_min > 0.0 ? out_min / rho_min : 1.0;
    record.redistributed = redistribute_extremes<Dim>(to, out);
    double mixed_max = 0.0, mixed_min = std::numeric_limits<double>::infinity();
    for (const auto& state : out) {
        mixed_max = std::max(mixed_max, state[0]);
        mixed_min = std::min(mixed_min, state[0]);
    }
    record.mixed_largest_density_ratio = rho_max > 0.0 ? mixed_max / rho_max : 1.0;
    record.mixed_smallest_density_ratio = rho_min > 0.0 ? mixed_min / rho_min : 1.0;
    record.after = conserved_totals(to, out);
    Conserved<Dim> scale = Conserved<Dim>::Zero();
    for (std::size_t c = 0; c < q.size(); ++c) scale += from.volume[c] * q[c].cwiseAbs();
    for (int e = 0; e < Dim + 2; ++e)
        if (scale[e] > 0.0)
            record.relative_defect = std::max(
                record.relative_defect, std::abs(record.after[e] - record.before[e]) / scale[e]);
    return out;
}

template <int Dim> std::vector<Conserved<Dim>>
interpolated_states(const RemapOperator& op, const FlowLevel<Dim>& from, const FlowLevel<Dim>& to,
                    const std::vector<double>& to_cell_volume, const std::vector<Conserved<Dim>>& q,
                    const std::vector<Conserved<Dim>>& fallback) {
    const std::vector<Conserved<Dim>> source = states_of_mesh_cells(from, q);
    if (op.from_cells != source.size() || op.to_cells != to_cell_volume.size())
        throw std::invalid_argument(
            "interpolated_states: the operator is not between these meshes");
    if (op.identity) return states_of_control_volumes(to, to_cell_volume, source);
    std::vector<Conserved<Dim>> cells(static_cast<std::size_t>(op.to_cells));
    for (std::size_t j = 0; j < cells.size(); ++j) {
        Conserved<Dim> sum = Conserved<Dim>::Zero();
        double weights = 0.0;
        for (auto k = op.row_start[j]; k < op.row_start[j + 1]; ++k) {
            sum += op.weight[k] * source[static_cast<std::size_t>(op.column[k])];
            weights += op.weight[k];
        }
        cells[j] = weights > 0.0 ? Conserved<Dim>(sum / weights) : Conserved<Dim>::Zero();
    }
    std::vector<Conserved<Dim>> out = states_of_control_volumes(to, to_cell_volume, cells);
    if (fallback.size() != out.size())
        throw std::invalid_argument("interpolated_states: the fallback is not on these volumes");
    for (std::size_t c = 0; c < out.size(); ++c)
        if (!is_physical<Dim>(out[c])) out[c] = fallback[c];
    return out;
}

template std::vector<Conserved<2>> states_of_mesh_cells(const FlowLevel<2>&,
                                                        const std::vector<Conserved<2>>&);
template std::vector<Conserved<3>> states_of_mesh_cells(const FlowLevel<3>&,
                                                        const std::vector<Conserved<3>>&);
template std::vector<Conserved<2>> states_of_control_volumes(const FlowLevel<2>&,
                                                             const std::vector<double>&,
                                                             const std::vector<Conserved<2>>&);
template std::vector<Conserved<3>> states_of_control_volumes(const FlowLevel<3>&,
                                                             const std::vector<double>&,
                                                             const std::vector<Conserved<3>>&);
template Conserved<2> conserved_totals(const FlowLevel<2>&, const std::vector<Conserved<2>>&);
template Conserved<3> conserved_totals(const FlowLevel<3>&, const std::vector<Conserved<3>>&);
template std::vector<Conserved<2>> remap_states(const RemapOperator&, const FlowLevel<2>&,
                                                const std::vector<double>&, const FlowLevel<2>&,
                                                const std::vector<double>&,
                                                const std::vector<Conserved<2>>&, RemapRecord<2>&);
template std::vector<Conserved<3>> remap_states(const RemapOperator&, const FlowLevel<3>&,
                                                const std::vector<double>&, const FlowLevel<3>&,
                                                const std::vector<double>&,
                                                const std::vector<Conserved<3>>&, RemapRecord<3>&);
template std::vector<Conserved<2>> interpolated_states(const RemapOperator&, const FlowLevel<2>&,
                                                       const FlowLevel<2>&,
                                                       const std::vector<double>&,
                                                       const std::vector<Conserved<2>>&,
                                                       const std::vector<Conserved<2>>&);
template std::vector<Conserved<3>> interpolated_states(const RemapOperator&, const FlowLevel<3>&,
                                                       const FlowLevel<3>&,
                                                       const std::vector<double>&,
                                                       const std::vector<Conserved<3>>&,
                                                       const std::vector<Conserved<3>>&);

} // namespace cartwheel
