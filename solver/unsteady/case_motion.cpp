#include "solver/unsteady/case_motion.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cartwheel {

namespace {

/// The 2D restriction of a 3D rotation about y: its (x, z) block, the 2D (x, y) plane.
template <int Dim> Rotation<Dim> restricted(const Mat3& r) {
    if constexpr (Dim == 3) {
        return r;
    } else {
        Rotation<2> m;
        m << r(0, 0), r(0, 2), r(2, 0), r(2, 2);
        return m;
    }
}

/// A 3D rigid rotation (rad/s about a point) in solver units and the case's dimension.
template <int Dim> RigidRotation<Dim> rotation_of(const Vec3& omega_rad_s, const Vec3& point,
                                                  double seconds_per_unit) {
    RigidRotation<Dim> r;
    const Vec3 omega = omega_rad_s * seconds_per_unit;
    if constexpr (Dim == 3) {
        r.angular_velocity = omega;
        r.pivot = point;
    } else {
        r.angular_velocity[0] = -omega.y(); // the 2D plane (x, z) has the normal -y
        r.pivot = Vec2(point.x(), point.z());
    }
    return r;
}

/// The 2D embedding (x, y, 0) of a 2D rotation, for the loads' 3D vectors.
Eigen::Matrix3d embedded(const Rotation<2>& r) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    m.block<2, 2>(0, 0) = r;
    return m;
}

} // namespace

template <int Dim>
CaseMotion<Dim>::CaseMotion(const Case& c, const std::vector<Component>& components)
    : m_case(c), m_canard(components.size(), 0), m_pitching(components.size(), 0) {
    const MotionSettings& m = c.motion;
    if (m.time_dependent() && !c.time_scale)
        throw InputError(c.info.file.string() +
                         ": a moving case needs the time scale (freestream speed of sound or "
                         "temperature, and reference.length_m)");
    if (c.time_scale)
        m_seconds_per_unit =
            c.time_scale->reference_time_s() * c.freestream.mach / c.reference.length;
    auto mark = [&](const std::vector<std::string>& names, std::vector<int>& flags) {
        for (std::size_t k = 0; k < components.size(); ++k)
            if (std::find(names.begin(), names.end(), components[k].name) != names.end())
                flags[k] = 1;
    };
    if (m.canards) mark(m.canards->components, m_canard);
    if (m.pitching && m.pitching->treatment == PitchingSettings::Treatment::relative)
        mark(m.pitching->components, m_pitching);
}

template <int Dim>
MotionState<Dim> CaseMotion<Dim>::at(double t, double dt, const RollState* roll) const {
    const MotionSettings& m = m_case.motion;
    MotionState<Dim> s;
    s.time = t;
    s.incidence_deg = m_case.freestream.alpha_deg;
    s.components.assign(m_canard.size(), std::nullopt);
    const double ts = t * m_seconds_per_unit;
    const double dts = dt * m_seconds_per_unit;
    if (m.roll && m.free_roll) {
        if (!roll) throw std::logic_error("CaseMotion::at: a free roll needs the run's roll state");
        s.roll_deg = roll->phi_deg;
        s.roll_rate_hz = roll->rate_deg_s / 360.0;
        const Mat3 r = roll_rotation(roll->phi_deg);
        s.body_to_inertial = restricted<Dim>(r);
        s.domain = rotation_of<Dim>(Vec3(-deg_to_rad(roll->rate_deg_s), 0.0, 0.0),
                                    m.roll->axis_point(), m_seconds_per_unit);
        s.loads_frame = r;
    } else if (m.roll) {
        s.roll_deg = m.roll->roll_deg(ts);
        s.roll_rate_hz = m.roll->frequency_hz();
        const Mat3 r = m.roll->body_to_inertial(ts);
        s.body_to_inertial = restricted<Dim>(r);
        s.domain =
            rotation_of<Dim>(m.roll->angular_velocity(), m.roll->axis_point(), m_seconds_per_unit);
        s.loads_frame = r;
    }
    if (m.pitching) {
        const PitchingMotion& p = m.pitching->motion;
        s.pitch_deg = p.alpha_deg(ts);
        s.incidence_deg += s.pitch_deg;
        const Mat3 r = p.body_to_inertial(ts);
        if (m.pitching->treatment == PitchingSettings::Treatment::domain) {
            s.body_to_inertial = restricted<Dim>(r);
            s.domain =
                rotation_of<Dim>(p.angular_velocity(ts), p.pitch_point(), m_seconds_per_unit);
        } else {
            // The pitching components turn through the fixed mesh at the step's mean rate (the
            // rate that carries the wall from its place on mesh n to its place on mesh n+1).
            const double rate_deg_s =
                dts > 0.0 ? (s.pitch_deg - p.alpha_deg(ts - dts)) / dts : p.alpha_rate_deg_s(ts);
            const RigidRotation<Dim> turn = rotation_of<Dim>(Vec3(0.0, deg_to_rad(rate_deg_s), 0.0),
                                                             p.pitch_point(), m_seconds_per_unit);
            for (std::size_t k = 0; k < m_pitching.size(); ++k)
                if (m_pitching[k]) s.components[k] = turn;
            if constexpr (Dim == 3)
                s.loads_frame = r.transpose();
            else
                s.loads_frame = embedded(restricted<2>(r).transpose());
        }
    }
    if (m.canards) {
        const CanardMotion& cm = m.canards->motion;
        s.deflection_deg = cm.deflection_deg(ts);
        const double rate_deg_s = dts > 0.0 ? (s.deflection_deg - cm.deflection_deg(ts - dts)) / dts
                                            : cm.deflection_rate_deg_s(ts);
        if (rate_deg_s != 0.0) {
            const RigidRotation<Dim> turn =
                rotation_of<Dim>(Vec3(deg_to_rad(rate_deg_s) * cm.hinge().axis), cm.hinge().point,
                                 m_seconds_per_unit);
            for (std::size_t k = 0; k < m_canard.size(); ++k)
                if (m_canard[k]) s.components[k] = turn;
        }
    }
    return s;
}

template <int Dim> void turn_momentum(std::vector<Conserved<Dim>>& q,
                                      const Rotation<Dim>& from_body_to_inertial,
                                      const Rotation<Dim>& to_body_to_inertial) {
    const Rotation<Dim> turn = to_body_to_inertial.transpose() * from_body_to_inertial;
    if (turn == Rotation<Dim>::Identity()) return;
    for (auto& cell : q) cell.template segment<Dim>(1) = turn * cell.template segment<Dim>(1);
}

template class CaseMotion<2>;
template class CaseMotion<3>;
template void turn_momentum<2>(std::vector<Conserved<2>>&, const Rotation<2>&, const Rotation<2>&);
template void turn_momentum<3>(std::vector<Conserved<3>>&, const Rotation<3>&, const Rotation<3>&);

} // namespace cartwheel
