#pragma once
/// \file
/// The one-degree-of-freedom free roll of an airframe: the roll angle and rate integrated in
/// time from the rolling moment, I dp/dt = M_phi, dphi/dt = p (frames and signs:
/// common/motion/frames.hpp; phi and p positive in the roll sense, counter-clockwise seen from
/// the nose, and M_phi the moment about the roll axis in that sense, -M_x).
///
/// The scheme is a predictor-corrector pair fit for a loosely coupled flow solve, which gives
/// one moment per step, that of the flow solved with the motion it was handed:
/// - predict(dt): the rate at t + dt by the second-order Adams-Bashforth formula from the
///   accelerations a = M_phi / I of the two last levels (variable step; forward Euler on the
///   first step, where there is one level), the angle by the trapezoidal rule on the rates;
/// - correct(t + dt, a): with the acceleration of the flow solved with that prediction, the
///   rate and the angle by the trapezoidal rule (second-order Adams-Moulton):
///   p_{n+1} = p_n + dt (a_n + a_{n+1}) / 2, phi_{n+1} = phi_n + dt (p_n + p_{n+1}) / 2.
/// The acceleration a level keeps is the one it was corrected with, that of the predicted
/// motion (the flow is solved once a step): the pair runs in PEC mode. The corrected levels
/// and the predicted motion the flow sees are both second order in time
/// (tests/unit/motion/test_free_roll.cpp measures 2.00 on linear roll damping). On
/// dp/dt = -p / tau the PEC pair is stable for dt < tau / 2 only (the spectral radius of its
/// step reaches 1 at dt = tau / 2; PECE, which would evaluate the moment again at the
/// corrected motion, would reach 2 tau), and accurate for dt well below that.
///
/// Units are the caller's, used consistently: a time unit T, an angle unit A (the solver uses
/// solver time units and degrees), rates in A / T, accelerations in A / T^2.

#include <optional>

namespace cartwheel {

/// One time level of the free roll.
struct FreeRollLevel {
    double time = 0.0;         ///< T
    double phi = 0.0;          ///< roll angle, A, not wrapped
    double rate = 0.0;         ///< dphi/dt, A / T
    double acceleration = 0.0; ///< dp/dt = M_phi / I at this level, A / T^2
    bool operator==(const FreeRollLevel&) const = default;
};

/// The free roll's levels n (now) and n-1 (before) and the step between them.
class FreeRollIntegrator {
  public:
    /// Starts at `start` (its acceleration that of the initial state).
    explicit FreeRollIntegrator(const FreeRollLevel& start) : m_now(start) {}
    /// Resumes with the levels n and n-1 of an earlier run (a restart); `before` must be
    /// earlier than `now`.
    FreeRollIntegrator(const FreeRollLevel& now, const std::optional<FreeRollLevel>& before);

    /// Level n.
    const FreeRollLevel& now() const { return m_now; }
    /// Level n-1 (none before the first step).
    const std::optional<FreeRollLevel>& before() const { return m_before; }

    /// The predicted level at now().time + dt (dt > 0): rate by Adams-Bashforth 2 (Euler on
    /// the first step), angle by the trapezoidal rule; its acceleration is the extrapolation
    /// of the last two (the last one on the first step), a guess only.
    FreeRollLevel predict(double dt) const;
    /// Completes the step to `time` (> now().time) with the acceleration `acceleration` of the
    /// flow solved there (with the predicted motion): the trapezoidal rule for the rate and
    /// the angle. The new level becomes now(), the old one before(). Returns the new level.
    const FreeRollLevel& correct(double time, double acceleration);

  private:
    FreeRollLevel m_now;
    std::optional<FreeRollLevel> m_before;
};

} // namespace cartwheel
