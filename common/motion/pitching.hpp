#pragma once
/// \file
/// Sinusoidal pitching oscillation (frames and signs: common/motion/frames.hpp).
///
/// alpha(t) = a0 + a1 sin(omega t) degrees, positive nose up: a right-handed rotation about
/// +y through the pitch point (in 2D a clockwise turn of the (x, y) plane about it). alpha(t)
/// is the body's rotation from its meshed position; the incidence seen by the flow is the
/// freestream angle of attack plus alpha(t). omega comes from a frequency in Hz or from the
/// reduced frequency k = omega c / (2 V_inf) (AGARD CT5: M 0.755, a0 = 0.016 deg,
/// a1 = 2.51 deg, k = 0.0814, pitch point at the quarter chord).

#include "common/motion/frames.hpp"
#include "common/motion/time_scale.hpp"

namespace cartwheel {

/// Rigid pitching oscillation. Default-constructed: no motion (a0 = a1 = omega = 0).
class PitchingMotion {
  public:
    /// No motion.
    PitchingMotion() = default;
    /// \param mean_deg a0, degrees
    /// \param amplitude_deg a1, degrees
    /// \param omega_rad_s angular frequency omega, rad/s (>= 0)
    /// \param pitch_point the pitch axis's point, body frame (a 2D point (x, y) is given as
    ///        (x, 0, y)); the axis is parallel to y (3D).
    PitchingMotion(double mean_deg, double amplitude_deg, double omega_rad_s,
                   const Vec3& pitch_point);
    /// From a frequency f in Hz: omega = 2 pi f.
    static PitchingMotion from_frequency(double mean_deg, double amplitude_deg, double frequency_hz,
                                         const Vec3& pitch_point);
    /// From the reduced frequency k = omega c / (2 V_inf), c = scale's reference length.
    static PitchingMotion from_reduced_frequency(double mean_deg, double amplitude_deg,
                                                 double reduced_frequency, const TimeScale& scale,
                                                 const Vec3& pitch_point);

    /// a0, degrees.
    double mean_deg() const { return m_mean; }
    /// a1, degrees.
    double amplitude_deg() const { return m_amplitude; }
    /// omega, rad/s.
    double angular_frequency_rad_s() const { return m_omega; }
    /// omega / (2 pi), Hz.
    double frequency_hz() const;
    /// One oscillation, seconds. Needs omega > 0.
    double period_s() const;
    /// The pitch axis's point, body frame, 3D embedding (2D (x, y) is (x, 0, y)).
    const Vec3& pitch_point() const { return m_point; }

    /// alpha(t) in degrees (t in seconds).
    double alpha_deg(double t) const;
    /// d alpha / dt in deg/s.
    double alpha_rate_deg_s(double t) const;

    /// Angular velocity vector (3D), rad/s: (d alpha / dt) e_y.
    Vec3 angular_velocity(double t) const;
    /// Rotation body -> inertial at time t: right-handed about +y by alpha(t).
    Mat3 body_to_inertial(double t) const;
    /// The 2D rotation body -> inertial: clockwise by alpha(t) in the (x, y) plane.
    Mat2 body_to_inertial_2d(double t) const;
    /// Position in the inertial frame of the body-frame point at time t.
    Vec3 to_inertial(const Vec3& x_body, double t) const;
    Vec2 to_inertial(const Vec2& x_body, double t) const;
    /// Frame velocity u_Omega(x) = omega(t) x (x - pitch point), geometry units per second,
    /// x and the result in the same frame.
    Vec3 frame_velocity(const Vec3& x, double t) const;
    Vec2 frame_velocity(const Vec2& x, double t) const;

  private:
    Vec2 point_2d() const { return Vec2(m_point.x(), m_point.z()); }

    double m_mean = 0.0;
    double m_amplitude = 0.0;
    double m_omega = 0.0;
    Vec3 m_point = Vec3::Zero();
};

} // namespace cartwheel
