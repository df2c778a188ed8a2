#include "common/motion/canard_motion.hpp"

#include "common/core/error.hpp"

#include <stdexcept>

namespace cartwheel {

CanardMotion::CanardMotion(RollMotion roll, DeflectionProfile profile, CanardHinge hinge)
    : m_roll(roll), m_profile(std::move(profile)), m_hinge(hinge) {
    if (!hinge.point.allFinite() || !hinge.axis.allFinite() || hinge.axis.norm() == 0.0)
        throw InputError("canard hinge: the point and a non-zero axis must be finite");
    m_hinge.axis.normalize();
}

double CanardMotion::deflection_deg(double t) const {
    return m_profile.deflection_deg(m_roll.roll_deg(t));
}

double CanardMotion::deflection_rate_deg_s(double t) const {
    return m_profile.slope(m_roll.roll_deg(t)) * m_roll.roll_rate_deg_s();
}

std::vector<double> CanardMotion::breakpoint_times(double t0, double t1) const {
    std::vector<double> out;
    if (m_profile.knots().size() == 1) return out; // a single knot is a constant deflection
    if (!(m_roll.roll_rate_deg_s() > 0.0))
        throw std::logic_error("CanardMotion::breakpoint_times: needs a positive roll rate");
    for (double phi : m_profile.breakpoints(m_roll.roll_deg(t0), m_roll.roll_deg(t1)))
        out.push_back(m_roll.time_at_roll(phi));
    return out;
}

Mat3 CanardMotion::hinge_rotation(double t) const {
    return rotation_about(m_hinge.axis, deg_to_rad(deflection_deg(t)));
}

Vec3 CanardMotion::deflected(const Vec3& x_undeflected, double t) const {
    return m_hinge.point + hinge_rotation(t) * (x_undeflected - m_hinge.point);
}

Vec3 CanardMotion::hinge_velocity(const Vec3& x, double t) const {
    const double rate = deg_to_rad(deflection_rate_deg_s(t));
    return (rate * m_hinge.axis).cross(x - m_hinge.point);
}

} // namespace cartwheel
