#pragma once
/// \file
/// Backward-difference formulas for the physical-time derivative of dual time:
///   dQ/dt at t_{n+1} ~ a0 Q^{n+1} + a1 Q^n + a2 Q^{n-1}.
/// BDF1 (backward Euler): a0 = 1/dt, a1 = -1/dt. BDF2 with a variable step, r = dt / dt_prev
/// (dt = t_{n+1} - t_n, dt_prev = t_n - t_{n-1}):
///   a0 = (1 + 2r) / ((1 + r) dt),  a1 = -(1 + r) / dt,  a2 = r^2 / ((1 + r) dt),
/// exact for quadratics in t; r = 1 gives (3, -4, 1) / (2 dt). The coefficients sum to zero, so
/// a state constant in time has no time derivative.

namespace cartwheel {

struct BdfCoefficients {
    double a0 = 0.0; ///< of Q^{n+1}
    double a1 = 0.0; ///< of Q^n
    double a2 = 0.0; ///< of Q^{n-1}
};

/// The coefficients of order `order` (1 or 2) for the step `dt` (> 0) after a step
/// `dt_previous`; order 2 without an earlier step (dt_previous <= 0) is BDF1.
inline BdfCoefficients bdf_coefficients(int order, double dt, double dt_previous) {
    if (order < 2 || !(dt_previous > 0.0)) return {1.0 / dt, -1.0 / dt, 0.0};
    const double r = dt / dt_previous;
    return {(1.0 + 2.0 * r) / ((1.0 + r) * dt), -(1.0 + r) / dt, r * r / ((1.0 + r) * dt)};
}

} // namespace cartwheel
