#pragma once
/// \file
/// A canard deflection as a periodic, piecewise-linear function of the body roll angle:
/// delta(phi). Because the roll rate is constant, delta is piecewise linear in time too, so
/// the deflection at any instant is exact (no time stepping); see canard_motion.hpp.
///
/// Knots (phi_i, delta_i) are strictly increasing in phi on [0, P), P the period in degrees
/// of roll (360 N for a schedule periodic over N revolutions). Between knots delta is linear;
/// past the last knot it runs linearly to (phi_0 + P, delta_0), i.e. the table wraps around.
/// Used both for a user's tabulated delta(phi) and for the output of the rate-limited
/// actuator (actuator.hpp), whose knots are its exact breakpoints.

#include <vector>

namespace cartwheel {

/// One knot of a deflection profile: roll angle (deg) and deflection (deg).
struct ProfileKnot {
    double roll_deg = 0.0;
    double deflection_deg = 0.0;
};

/// Periodic piecewise-linear delta(phi). Default-constructed: delta = 0 everywhere.
class DeflectionProfile {
  public:
    /// delta = 0 everywhere.
    DeflectionProfile() : DeflectionProfile(constant(0.0)) {}
    /// \param knots strictly increasing roll angles in [0, period_deg), at least one
    /// \param period_deg P > 0, degrees of roll
    /// Throws InputError naming the knot (0-based) that breaks these rules.
    DeflectionProfile(std::vector<ProfileKnot> knots, double period_deg);
    /// delta = deflection_deg for every roll angle (period 360).
    static DeflectionProfile constant(double deflection_deg);
    /// A user's table: linear interpolation of `points`, periodic over N revolutions
    /// (period 360 N; the points must lie in [0, 360 N)).
    static DeflectionProfile tabulated(std::vector<ProfileKnot> points, int period_revolutions);

    /// delta(phi) in degrees for any roll angle (reduced modulo the period).
    double deflection_deg(double roll_deg) const;
    /// d delta / d phi (degrees of deflection per degree of roll), the slope just after phi
    /// (the side time runs toward when the body rolls at a positive rate).
    double slope(double roll_deg) const;
    /// Roll angles of the breakpoints in [phi_lo, phi_hi] (unwrapped, ascending): where the
    /// slope may change.
    std::vector<double> breakpoints(double phi_lo, double phi_hi) const;

    /// Period P, degrees of roll.
    double period_deg() const { return m_period; }
    /// The knots, strictly increasing in roll on [0, P).
    const std::vector<ProfileKnot>& knots() const { return m_knots; }
    /// max |delta| over the period, degrees.
    double max_abs_deg() const;

  private:
    /// The linear piece holding `reduced` (in [0, P)), by its end points (may wrap).
    struct Segment {
        double phi_a, delta_a, phi_b, delta_b;
    };
    Segment segment(double reduced) const;
    double reduce(double roll_deg) const;

    std::vector<ProfileKnot> m_knots;
    double m_period = 360.0;
};

} // namespace cartwheel
