#include "solver/multigrid/multigrid.hpp"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <stdexcept>

namespace cartwheel {

namespace {

/// f(i) for every cell, in chunks of at least 1024 cells: a coarse level of a few hundred cells
/// runs as one task (split finer, TBB's scheduling cost the 2D NACA 0012 case 27% of its
/// 2-thread wall time).
template <typename F> void for_cells(std::size_t n, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i) f(i);
                      });
}

} // namespace

template <int Dim>
Multigrid<Dim>::Multigrid(const std::vector<FlowLevel<Dim>>& levels, const Gas& gas,
                          const SpatialScheme& fine_scheme, const BoundaryData<Dim>& boundary,
                          const MultigridSettings& settings)
    : m_gas(gas), m_settings(settings) {
    SpatialScheme coarse = fine_scheme;
    coarse.order = 1;
    m_levels.resize(levels.size());
    for (std::size_t k = 0; k < levels.size(); ++k) {
        Level& L = m_levels[k];
        L.mesh = &levels[k];
        L.residual = std::make_unique<LevelResidual<Dim>>(levels[k], gas,
                                                          k == 0 ? fine_scheme : coarse, boundary);
        const std::size_t n = levels[k].cell_count();
        const State free = gas.conserved<Dim>(boundary.freestream);
        L.q.assign(n, free);
        L.r.assign(n, State::Zero());
        if (k > 0) {
            L.forcing.assign(n, State::Zero());
            L.q_restricted.assign(n, free);
        }
        if (settings.wall_cfl > 0.0 && settings.wall_cfl != settings.cfl) {
            L.walled.assign(n, 0);
            for (const std::int32_t cell : levels[k].wall_cell)
                L.walled[static_cast<std::size_t>(cell)] = 1;
        }
        if (k > 0 && settings.correction_smoothing > 0.0) {
            L.neighbours.assign(n, 0.0);
            for (const auto& cells : levels[k].face_cells) {
                L.neighbours[static_cast<std::size_t>(cells[0])] += 1.0;
                L.neighbours[static_cast<std::size_t>(cells[1])] += 1.0;
            }
        }
    }
}

template <int Dim> Multigrid<Dim>::~Multigrid() = default;

template <int Dim>
void Multigrid<Dim>::set_physical_time(double coefficient, std::vector<State> fine_source) {
    if (!(coefficient >= 0.0) ||
        (!fine_source.empty() && fine_source.size() != m_levels[0].q.size()))
        throw std::invalid_argument("Multigrid::set_physical_time: bad coefficient or source size");
    m_time_coefficient = coefficient;
    m_fine_source = !fine_source.empty();
    m_levels[0].forcing = std::move(fine_source);
}

template <int Dim> void Multigrid<Dim>::set_boundary(const BoundaryData<Dim>& boundary) {
    for (Level& L : m_levels) L.residual->set_boundary(boundary);
}

template <int Dim> void Multigrid<Dim>::set_face_motion(std::size_t k, FaceMotion<Dim> motion) {
    m_levels.at(k).residual->set_face_motion(std::move(motion));
}

template <int Dim> void Multigrid<Dim>::add_forcing_and_time_term(Level& L,
                                                                  const std::vector<State>& q,
                                                                  std::vector<State>& r) {
    if (L.forced) for_cells(r.size(), [&](std::size_t i) { r[i] += L.forcing[i]; });
    if (m_time_coefficient > 0.0) {
        const double c = m_time_coefficient;
        const auto& volume = L.mesh->volume;
        for_cells(r.size(), [&](std::size_t i) { r[i] += (c * volume[i]) * q[i]; });
    }
}

template <int Dim> void Multigrid<Dim>::evaluate_residual(std::size_t k) {
    Level& L = m_levels[k];
    L.residual->residual(L.q, L.r, true);
    add_forcing_and_time_term(L, L.q, L.r);
}

template <int Dim> void Multigrid<Dim>::smooth(std::size_t k) {
    Level& L = m_levels[k];
    const std::size_t n = L.q.size();
    L.q_start = L.q;
    L.residual->spectral_radius(L.q, L.lambda);
    const auto& alphas = m_settings.rk_coefficients;
    tbb::combinable<std::size_t> guards([] { return std::size_t{0}; });
    const double c = m_time_coefficient;
    const auto& volume = L.mesh->volume;
    for (std::size_t stage = 0; stage < alphas.size(); ++stage) {
        L.residual->residual(L.q, L.r, stage == 0);
        const double step = alphas[stage] * m_settings.cfl;
        const double wall_step = alphas[stage] * m_settings.wall_cfl;
        for_cells(n, [&](std::size_t i) {
            State rate = L.r[i];
            if (L.forced) rate += L.forcing[i];
            const double tau = (L.walled.empty() || !L.walled[i] ? step : wall_step) / L.lambda[i];
            // Dual time: c V Q at the new stage value (Melson et al.), in the denominator.
            // One division per cell, not one per component (10% of an RM-1 W-cycle was this
            // loop's divisions).
            const State next =
                c > 0.0 ? State((L.q_start[i] - tau * rate) * (1.0 / (1.0 + tau * c * volume[i])))
                        : State(L.q_start[i] - tau * rate);
            if (is_physical<Dim>(next)) {
                L.q[i] = next;
            } else {
                L.q[i] = L.q_start[i];
                ++guards.local();
            }
        });
    }
    m_guards += guards.combine(std::plus<>());
}

template <int Dim> void Multigrid<Dim>::restrict_solution(std::size_t k) {
    Level& fine = m_levels[k];
    Level& coarse = m_levels[k + 1];
    const auto& parent = fine.mesh->parent;
    for (auto& q : coarse.q) q.setZero();
    for (std::size_t i = 0; i < fine.q.size(); ++i)
        coarse.q[static_cast<std::size_t>(parent[i])] += fine.mesh->volume[i] * fine.q[i];
    for (std::size_t p = 0; p < coarse.q.size(); ++p) coarse.q[p] /= coarse.mesh->volume[p];
}

template <int Dim> void Multigrid<Dim>::prolong_solution(std::size_t k) {
    Level& fine = m_levels[k];
    const Level& coarse = m_levels[k + 1];
    const auto& parent = fine.mesh->parent;
    for_cells(fine.q.size(),
              [&](std::size_t i) { fine.q[i] = coarse.q[static_cast<std::size_t>(parent[i])]; });
}

template <int Dim> void Multigrid<Dim>::cycle(std::size_t top) {
    for (std::size_t k = 0; k < m_levels.size(); ++k)
        m_levels[k].forced = k > top || (k == 0 && m_fine_source);
    cycle_from(top);
}

template <int Dim> void Multigrid<Dim>::cycle_from(std::size_t k) {
    Level& L = m_levels[k];
    const bool coarsest = k + 1 == m_levels.size();
    const int steps = coarsest ? m_settings.coarsest_smoothing : m_settings.pre_smoothing;
    for (int s = 0; s < steps; ++s) smooth(k);
    // The residual at the smoothed state, with the gradients and limiters of the last step's
    // first stage (frozen, as in its later stages): at convergence the same R(Q), and the
    // fine level's costliest part (the limiter) is not computed a third time per cycle.
    L.residual->residual(L.q, L.r, false);
    add_forcing_and_time_term(L, L.q, L.r);
    if (coarsest) return;

    // Restrict the state and the residual; the forcing makes the coarse problem reproduce the
    // fine residual at the restricted state.
    Level& C = m_levels[k + 1];
    restrict_solution(k);
    C.q_restricted = C.q;
    const auto& parent = L.mesh->parent;
    for (auto& f : C.forcing) f.setZero();
    for (std::size_t i = 0; i < L.r.size(); ++i)
        C.forcing[static_cast<std::size_t>(parent[i])] += L.r[i];
    C.residual->residual(C.q, C.r_restricted, true);
    if (m_time_coefficient > 0.0) { // the coarse operator's own c V Q at the restricted state
        const double c = m_time_coefficient;
        for_cells(C.q.size(),
                  [&](std::size_t p) { C.r_restricted[p] += (c * C.mesh->volume[p]) * C.q[p]; });
    }
    for_cells(C.q.size(), [&](std::size_t p) { C.forcing[p] -= C.r_restricted[p]; });
    C.forced = true;

    const int visits = (m_settings.w_cycle && k + 2 < m_levels.size()) ? 2 : 1;
    for (int v = 0; v < visits; ++v) cycle_from(k + 1);

    correct_from_coarse(k);
    for (int s = 0; s < m_settings.post_smoothing; ++s) smooth(k);
}

template <int Dim> void Multigrid<Dim>::correct_from_coarse(std::size_t k) {
    Level& L = m_levels[k];
    const Level& C = m_levels[k + 1];
    const auto& parent = L.mesh->parent;
    const std::size_t n = L.q.size();
    auto injected = [&](std::size_t i) {
        const auto p = static_cast<std::size_t>(parent[i]);
        return State(m_settings.correction_damping * (C.q[p] - C.q_restricted[p]));
    };
    const double eps = m_settings.correction_smoothing;
    const bool smoothed = k > 0 && eps > 0.0;
    // The smoothed correction of each cell, in q_start (free outside smooth()): Jacobi sweeps
    // on (1 + eps n_i) c_i - eps sum_j c_j = injected c_i.
    std::vector<State>& correction = L.q_start;
    if (smoothed) {
        correction.resize(n);
        for_cells(n, [&](std::size_t i) { correction[i] = injected(i); });
        for (int sweep = 0; sweep < m_settings.correction_smoothing_sweeps; ++sweep) {
            L.residual->sum_over_neighbours(correction, L.neighbour_sum);
            for_cells(n, [&](std::size_t i) {
                correction[i] =
                    (injected(i) + eps * L.neighbour_sum[i]) / (1.0 + eps * L.neighbours[i]);
            });
        }
    }
    // A correction that would make a cell non-positive is dropped there.
    tbb::combinable<std::size_t> rejected([] { return std::size_t{0}; });
    for_cells(n, [&](std::size_t i) {
        const State next = L.q[i] + (smoothed ? correction[i] : injected(i));
        if (is_physical<Dim>(next))
            L.q[i] = next;
        else
            ++rejected.local();
    });
    m_rejected += rejected.combine(std::plus<>());
}

template class Multigrid<2>;
template class Multigrid<3>;

} // namespace cartwheel
