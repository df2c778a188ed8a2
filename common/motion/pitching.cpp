#include "common/motion/pitching.hpp"

#include "common/core/error.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace cartwheel {

PitchingMotion::PitchingMotion(double mean_deg, double amplitude_deg, double omega_rad_s,
                               const Vec3& pitch_point)
    : m_mean(mean_deg), m_amplitude(amplitude_deg), m_omega(omega_rad_s), m_point(pitch_point) {
    if (!std::isfinite(mean_deg) || !std::isfinite(amplitude_deg))
        throw InputError("pitching mean and amplitude: must be finite");
    if (!(std::isfinite(omega_rad_s) && omega_rad_s >= 0.0))
        throw InputError(
            fmt::format("pitching angular frequency {} rad/s: must be >= 0", omega_rad_s));
    if (!pitch_point.allFinite()) throw InputError("pitch point: must be finite");
}

PitchingMotion PitchingMotion::from_frequency(double mean_deg, double amplitude_deg,
                                              double frequency_hz, const Vec3& pitch_point) {
    return PitchingMotion(mean_deg, amplitude_deg, 2.0 * std::numbers::pi * frequency_hz,
                          pitch_point);
}

PitchingMotion PitchingMotion::from_reduced_frequency(double mean_deg, double amplitude_deg,
                                                      double reduced_frequency,
                                                      const TimeScale& scale,
                                                      const Vec3& pitch_point) {
    return PitchingMotion(mean_deg, amplitude_deg, scale.angular_frequency(reduced_frequency),
                          pitch_point);
}

double PitchingMotion::frequency_hz() const { return m_omega / (2.0 * std::numbers::pi); }

double PitchingMotion::period_s() const {
    if (m_omega == 0.0) throw std::logic_error("PitchingMotion::period_s: no oscillation");
    return 2.0 * std::numbers::pi / m_omega;
}

double PitchingMotion::alpha_deg(double t) const {
    return m_mean + m_amplitude * std::sin(m_omega * t);
}

double PitchingMotion::alpha_rate_deg_s(double t) const {
    return m_amplitude * m_omega * std::cos(m_omega * t);
}

Vec3 PitchingMotion::angular_velocity(double t) const {
    return Vec3(0.0, deg_to_rad(alpha_rate_deg_s(t)), 0.0);
}

Mat3 PitchingMotion::body_to_inertial(double t) const {
    return rotation_about(Vec3(0.0, 1.0, 0.0), deg_to_rad(alpha_deg(t)));
}

Mat2 PitchingMotion::body_to_inertial_2d(double t) const {
    // The (x, z) block of the 3D rotation about +y: 2D y is 3D z.
    const double a = deg_to_rad(alpha_deg(t));
    Mat2 r;
    r << std::cos(a), std::sin(a), -std::sin(a), std::cos(a);
    return r;
}

Vec3 PitchingMotion::to_inertial(const Vec3& x_body, double t) const {
    return m_point + body_to_inertial(t) * (x_body - m_point);
}

Vec2 PitchingMotion::to_inertial(const Vec2& x_body, double t) const {
    return point_2d() + body_to_inertial_2d(t) * (x_body - point_2d());
}

Vec3 PitchingMotion::frame_velocity(const Vec3& x, double t) const {
    return angular_velocity(t).cross(x - m_point);
}

Vec2 PitchingMotion::frame_velocity(const Vec2& x, double t) const {
    // omega e_y x (r_x, 0, r_z) = omega (r_z, 0, -r_x); 2D y is 3D z.
    const double w = deg_to_rad(alpha_rate_deg_s(t));
    const Vec2 r = x - point_2d();
    return Vec2(w * r.y(), -w * r.x());
}

} // namespace cartwheel
