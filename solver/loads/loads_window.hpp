#pragma once
/// \file
/// When loads have settled: a Cauchy criterion on the total load coefficients, like SU2's
/// (CONV_CAUCHY_ELEMS, CONV_CAUCHY_EPS). A steady run uses it over its cycles ([time]
/// loads_window, loads_tolerance), a dual-time run over each physical step's inner cycles
/// ([time] inner_loads_window, inner_loads_tolerance). Settled means every coefficient's
/// largest minus its smallest value over the last `cycles` cycles is at most `tolerance`, in
/// coefficient units: an absolute span, where SU2 averages relative changes, because a side
/// force or a yawing moment near zero has no useful relative change. It says the loads stopped
/// moving, not that the residual converged (docs/solver.md, "Stopping on settled loads").

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

namespace cartwheel {

class LoadsWindow {
  public:
    /// `cycles` 0: never settled (the criterion is off); otherwise at least 2.
    LoadsWindow(std::size_t cycles, double tolerance) : m_cycles(cycles), m_tolerance(tolerance) {}

    /// Adds one cycle's coefficients (always the same count); true once `cycles` of them are
    /// held and each coefficient spans at most `tolerance` over them. A window holding a value
    /// that is not finite has not settled.
    bool add_and_check(std::vector<double> coefficients) {
        if (m_cycles == 0) return false;
        m_rows.push_back(std::move(coefficients));
        if (m_rows.size() > m_cycles) m_rows.pop_front();
        if (m_rows.size() < m_cycles) return false;
        for (std::size_t j = 0; j < m_rows.front().size(); ++j) {
            double low = m_rows.front()[j], high = low;
            for (const std::vector<double>& row : m_rows) {
                if (!std::isfinite(row[j])) return false;
                low = std::min(low, row[j]);
                high = std::max(high, row[j]);
            }
            if (high - low > m_tolerance) return false;
        }
        return true;
    }

  private:
    std::size_t m_cycles;
    double m_tolerance;
    std::deque<std::vector<double>> m_rows;
};

} // namespace cartwheel
