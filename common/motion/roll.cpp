#include "common/motion/roll.hpp"

#include "common/core/error.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace cartwheel {

RollMotion::RollMotion(double frequency_hz, double phi0_deg, const Vec3& axis_point)
    : m_frequency(frequency_hz), m_phi0(phi0_deg), m_axis_point(axis_point) {
    if (!std::isfinite(frequency_hz))
        throw InputError(fmt::format("roll frequency {} Hz: must be finite", frequency_hz));
    if (!std::isfinite(phi0_deg))
        throw InputError(fmt::format("initial roll angle {} deg: must be finite", phi0_deg));
    if (!axis_point.allFinite()) throw InputError("roll axis point: must be finite");
}

double RollMotion::roll_rate_rad_s() const { return 2.0 * std::numbers::pi * m_frequency; }

double RollMotion::time_at_roll(double phi_deg) const {
    if (m_frequency == 0.0) throw std::logic_error("RollMotion::time_at_roll: no roll (f = 0)");
    return (phi_deg - m_phi0) / (360.0 * m_frequency);
}

double RollMotion::period_s() const {
    if (m_frequency == 0.0) throw std::logic_error("RollMotion::period_s: no roll (f = 0)");
    return 1.0 / std::abs(m_frequency);
}

Mat3 roll_rotation(double phi_deg) {
    // Wrapping first keeps the angle small, so sin and cos stay accurate after many turns.
    return rotation_about(Vec3(-1.0, 0.0, 0.0), deg_to_rad(wrap_degrees(phi_deg)));
}

Mat3 RollMotion::body_to_inertial(double t) const { return roll_rotation(roll_deg(t)); }

Vec3 RollMotion::to_inertial(const Vec3& x_body, double t) const {
    return m_axis_point + body_to_inertial(t) * (x_body - m_axis_point);
}

Vec3 RollMotion::to_body(const Vec3& x_inertial, double t) const {
    return m_axis_point + inertial_to_body(t) * (x_inertial - m_axis_point);
}

Vec3 RollMotion::frame_velocity(const Vec3& x) const {
    return angular_velocity().cross(x - m_axis_point);
}

} // namespace cartwheel
