#pragma once
/// \file
/// Constant-rate roll of the whole domain about the body axis (frames and signs:
/// common/motion/frames.hpp).
///
/// phi(t) = phi0 + 360 f t degrees, f in Hz, positive counter-clockwise seen from the nose
/// (right-handed about -x). The roll axis is the body x axis through `axis_point` (only the
/// point's y and z matter). The solver's ALE flux uses frame_velocity().

#include "common/motion/frames.hpp"

namespace cartwheel {

/// The rotation body -> inertial at roll angle `phi_deg` (not wrapped; wrapped before the sines):
/// a right-handed turn by phi about -x. RollMotion::body_to_inertial and a free roll's state
/// (solver/unsteady/free_roll_coupling.hpp) both use it.
Mat3 roll_rotation(double phi_deg);

/// Rigid roll at a constant rate. Default-constructed: no roll (f = 0, phi0 = 0).
class RollMotion {
  public:
    /// No roll.
    RollMotion() = default;
    /// \param frequency_hz roll rate f in revolutions per second (any sign, finite)
    /// \param phi0_deg roll angle at t = 0, degrees
    /// \param axis_point a point of the roll axis (body frame, geometry units)
    RollMotion(double frequency_hz, double phi0_deg = 0.0, const Vec3& axis_point = Vec3::Zero());

    /// Roll rate f, Hz.
    double frequency_hz() const { return m_frequency; }
    /// Roll angle at t = 0, degrees.
    double phi0_deg() const { return m_phi0; }
    /// A point of the roll axis, body frame.
    const Vec3& axis_point() const { return m_axis_point; }

    /// Roll angle phi(t) = phi0 + 360 f t in degrees, not wrapped (t in seconds).
    double roll_deg(double t) const { return m_phi0 + 360.0 * m_frequency * t; }
    /// dphi/dt in deg/s.
    double roll_rate_deg_s() const { return 360.0 * m_frequency; }
    /// dphi/dt in rad/s (2 pi f).
    double roll_rate_rad_s() const;
    /// Time in seconds at which phi(t) = phi_deg (the unwrapped angle). Needs f != 0.
    double time_at_roll(double phi_deg) const;
    /// One revolution, seconds (1 / |f|). Needs f != 0.
    double period_s() const;

    /// Angular velocity vector, rad/s: -2 pi f e_x (same in body and inertial frames).
    Vec3 angular_velocity() const { return Vec3(-roll_rate_rad_s(), 0.0, 0.0); }
    /// Rotation matrix body -> inertial at time t: a right-handed turn by phi about -x.
    Mat3 body_to_inertial(double t) const;
    /// Rotation matrix inertial -> body at time t (the transpose of body_to_inertial).
    Mat3 inertial_to_body(double t) const { return body_to_inertial(t).transpose(); }
    /// Position in the inertial frame of the body-frame point `x_body` at time t.
    Vec3 to_inertial(const Vec3& x_body, double t) const;
    /// Position in the body frame of the inertial-frame point `x_inertial` at time t.
    Vec3 to_body(const Vec3& x_inertial, double t) const;
    /// Frame velocity u_Omega(x) = omega x (x - axis_point) in geometry units per second;
    /// x and the result in the same frame (either: the rotation is about the axis itself).
    Vec3 frame_velocity(const Vec3& x) const;

  private:
    double m_frequency = 0.0;
    double m_phi0 = 0.0;
    Vec3 m_axis_point = Vec3::Zero();
};

} // namespace cartwheel
