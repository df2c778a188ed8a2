#include "solver/session/flow_session.hpp"

#include "solver/mesh/flow_levels.hpp"
#include "solver/mesh/small_cell_merging.hpp"
#include "solver/settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace cartwheel {

template <int Dim>
FlowSession<Dim>::FlowSession(const Case& c, const CartesianMesh<Dim>& mesh, int multigrid_levels,
                              CartesianMesh<Dim>* releasable)
    : m_case(c), m_gas{c.freestream.gamma},
      m_components(std::max<std::size_t>(mesh.components.size(), 1)) {
    m_levels =
        make_flow_levels(mesh, multigrid_levels >= 0 ? multigrid_levels : c.solver.multigrid_levels,
                         c.solver.small_cell_fraction.value_or(default_small_cell_fraction(Dim)));
    if (releasable) release_flow_geometry(*releasable);
    for (std::size_t k = 1; k < m_levels.size(); ++k) release_reconstruction_points(m_levels[k]);
    m_boundary = boundary_data_of<Dim>(c, m_gas);
    m_multigrid =
        std::make_unique<Multigrid<Dim>>(m_levels, m_gas, spatial_scheme_of(c.solver), m_boundary,
                                         multigrid_settings_of(c.solver, Dim));
    std::vector<std::size_t> level_cells;
    for (const auto& level : m_levels) level_cells.push_back(level.cell_count());
    spdlog::info("solver: {} cells, {} faces, {} walls; {} multigrid level(s) of {} cells",
                 m_levels[0].cell_count(), m_levels[0].face_count(), m_levels[0].wall_count(),
                 m_levels.size(), fmt::join(level_cells, ", "));
}

template <int Dim>
std::pair<ForceMoment, std::vector<ForceMoment>> FlowSession<Dim>::loads() const {
    const auto per_component =
        integrate_wall_loads(m_multigrid->discretization(0), m_boundary.freestream.p,
                             m_case.reference.moment_centre, m_components);
    ForceMoment total;
    for (const auto& l : per_component) total += l;
    return {total, per_component};
}

template <int Dim>
Conserved<Dim> residual_norms(const std::vector<Conserved<Dim>>& r, const FlowLevel<Dim>& level) {
    Conserved<Dim> sum = Conserved<Dim>::Zero();
    for (std::size_t i = 0; i < r.size(); ++i) sum += (r[i] / level.volume[i]).cwiseAbs2();
    return (sum / static_cast<double>(std::max<std::size_t>(r.size(), 1))).cwiseSqrt();
}

template <int Dim>
std::size_t worst_residual_cell(const std::vector<Conserved<Dim>>& r, const FlowLevel<Dim>& level) {
    std::size_t worst = 0;
    double largest = -1.0;
    for (std::size_t i = 0; i < r.size(); ++i)
        if (const double v = std::abs(r[i][0]) / level.volume[i]; v > largest) {
            largest = v;
            worst = i;
        }
    return worst;
}

template <int Dim> std::int64_t first_non_finite(const std::vector<Conserved<Dim>>& q,
                                                 const std::vector<Conserved<Dim>>& r) {
    for (std::size_t i = 0; i < q.size(); ++i)
        if (!q[i].allFinite() || !r[i].allFinite()) return static_cast<std::int64_t>(i);
    return -1;
}

template <int Dim> void release_flow_geometry(CartesianMesh<Dim>& mesh) {
    auto drop = [](auto& v) { std::remove_reference_t<decltype(v)>().swap(v); };
    drop(mesh.centroid);
    drop(mesh.face_cells);
    drop(mesh.face_axis);
    drop(mesh.face_area);
    drop(mesh.face_centroid);
    drop(mesh.wall_cell);
    drop(mesh.wall_component);
    drop(mesh.wall_area);
    drop(mesh.wall_centroid);
    drop(mesh.parent);
    drop(mesh.coarse_volume);
}

int solver_threads() {
    return static_cast<int>(std::min<std::size_t>(
        static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()),
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
}

template class FlowSession<2>;
template class FlowSession<3>;
template Conserved<2> residual_norms(const std::vector<Conserved<2>>&, const FlowLevel<2>&);
template Conserved<3> residual_norms(const std::vector<Conserved<3>>&, const FlowLevel<3>&);
template std::size_t worst_residual_cell(const std::vector<Conserved<2>>&, const FlowLevel<2>&);
template std::size_t worst_residual_cell(const std::vector<Conserved<3>>&, const FlowLevel<3>&);
template std::int64_t first_non_finite<2>(const std::vector<Conserved<2>>&,
                                          const std::vector<Conserved<2>>&);
template std::int64_t first_non_finite<3>(const std::vector<Conserved<3>>&,
                                          const std::vector<Conserved<3>>&);
template void release_flow_geometry(CartesianMesh<2>&);
template void release_flow_geometry(CartesianMesh<3>&);

} // namespace cartwheel
