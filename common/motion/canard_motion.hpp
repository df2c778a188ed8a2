#pragma once
/// \file
/// Canards deflecting about their hinge line while the body rolls (frames and signs:
/// common/motion/frames.hpp).
///
/// delta(t) = profile(phi(t)): the deflection is tied to the body roll angle phi(t) (with
/// phi0 != 0 the schedule's roll 0 is met at t = -phi0 / (360 f)), and is piecewise linear in
/// t because phi is. Positive delta turns the canard nose up at phi = 0: a right-handed
/// rotation about the hinge axis (+y for the RM-1 canards spanning +-y) through the hinge
/// point. Positions and velocities here are in the body frame; the canards' roll with the
/// body is RollMotion's.

#include "common/motion/deflection_profile.hpp"
#include "common/motion/frames.hpp"
#include "common/motion/roll.hpp"

#include <vector>

namespace cartwheel {

/// The hinge line of the canards, body frame.
struct CanardHinge {
    Vec3 point = Vec3::Zero();       ///< a point of the line, geometry units
    Vec3 axis = Vec3(0.0, 1.0, 0.0); ///< direction (normalised by CanardMotion)
};

/// Roll + deflection profile + hinge: where the canards are at any time. Default-constructed:
/// no roll, delta = 0.
class CanardMotion {
  public:
    /// No roll, no deflection.
    CanardMotion() = default;
    /// Throws InputError if the hinge axis is zero or not finite.
    CanardMotion(RollMotion roll, DeflectionProfile profile, CanardHinge hinge);

    /// The body's roll (the schedule's clock).
    const RollMotion& roll() const { return m_roll; }
    /// delta(phi), degrees of deflection against degrees of roll.
    const DeflectionProfile& profile() const { return m_profile; }
    /// The hinge line, body frame, unit axis.
    const CanardHinge& hinge() const { return m_hinge; }

    /// delta(t), degrees (t in seconds).
    double deflection_deg(double t) const;
    /// d delta / dt just after t, deg/s.
    double deflection_rate_deg_s(double t) const;
    /// Times in [t0, t1] (seconds, ascending) where d delta / dt may change (breakpoints of
    /// the profile). Needs a positive roll rate unless the profile is constant.
    std::vector<double> breakpoint_times(double t0, double t1) const;

    /// Rotation about the hinge axis by delta(t) (right-handed), body frame.
    Mat3 hinge_rotation(double t) const;
    /// Body-frame position at time t of the canard point given at delta = 0.
    Vec3 deflected(const Vec3& x_undeflected, double t) const;
    /// Velocity of the canard surface point at body-frame position x relative to the body
    /// frame (geometry units per second): (d delta / dt) axis x (x - hinge point).
    Vec3 hinge_velocity(const Vec3& x, double t) const;

  private:
    RollMotion m_roll;
    DeflectionProfile m_profile;
    CanardHinge m_hinge;
};

} // namespace cartwheel
