#include "solver/session/pseudo_time_iteration.hpp"

#include "solver/session/flow_session.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

namespace cartwheel {

double orders_dropped(double reference, double residual) {
    return residual > 0.0 && reference > 0.0 ? std::log10(reference / residual)
                                             : std::numeric_limits<double>::infinity();
}

std::vector<std::string> residual_column_names(int dim) {
    std::vector<std::string> c{"res_rho"};
    const char* axes[] = {"x", "y", "z"};
    for (int d = 0; d < dim; ++d) c.push_back(fmt::format("res_rho_u{}", axes[d]));
    c.push_back("res_rho_E");
    return c;
}

template <int Dim> std::string cell_location(const FlowLevel<Dim>& level, std::size_t cell) {
    const Vec<Dim>& x = level.centroid[cell];
    return fmt::format("cell {} at ({:.6g})", cell,
                       fmt::join(std::vector<double>(x.data(), x.data() + Dim), ", "));
}

template <int Dim>
PseudoTimeIteration<Dim>::PseudoTimeIteration(Multigrid<Dim>& multigrid, const FlowLevel<Dim>& fine,
                                              const PseudoTimeCriteria& criteria,
                                              double reference_residual)
    : m_multigrid(multigrid), m_fine(fine), m_criteria(criteria), m_reference(reference_residual),
      m_settling(criteria.loads_window, criteria.loads_tolerance) {}

template <int Dim> const Conserved<Dim>& PseudoTimeIteration<Dim>::cycle() {
    m_multigrid.discretization(0).reset_positivity_fallbacks();
    m_multigrid.cycle(0);
    m_norms = residual_norms<Dim>(m_multigrid.residual(0), m_fine);
    // Diverged: a value or the norm is not finite, or the norm grew far above the reference
    // (the steady [time] divergence_orders; RM-1 at M 3 without the positivity floor ran 115
    // cycles at 1e12 to 1e50).
    const bool grew = m_criteria.divergence_orders && m_reference > 0.0 &&
                      m_norms[0] > m_reference * std::pow(10.0, *m_criteria.divergence_orders);
    m_failure.reset();
    if (!m_norms.allFinite() || grew) {
        CycleFailure f;
        f.non_finite_cell = first_non_finite<Dim>(m_multigrid.solution(), m_multigrid.residual(0));
        f.cell = f.non_finite_cell >= 0 ? static_cast<std::size_t>(f.non_finite_cell)
                                        : worst_residual_cell<Dim>(m_multigrid.residual(0), m_fine);
        f.grew = grew;
        m_failure = f;
        return m_norms;
    }
    if (m_reference == 0.0) m_reference = m_norms[0];
    return m_norms;
}

template <int Dim> bool PseudoTimeIteration<Dim>::residual_converged() const {
    return orders() >= m_criteria.residual_drop || m_norms[0] <= m_criteria.residual_floor;
}

template std::string cell_location(const FlowLevel<2>&, std::size_t);
template std::string cell_location(const FlowLevel<3>&, std::size_t);
template class PseudoTimeIteration<2>;
template class PseudoTimeIteration<3>;

} // namespace cartwheel
