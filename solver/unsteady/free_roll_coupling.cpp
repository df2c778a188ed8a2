#include "solver/unsteady/free_roll_coupling.hpp"

#include "common/core/error.hpp"
#include "common/motion/frames.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace cartwheel {

namespace {

/// Level 0 of case `c`: t = 0, phi0, the initial rate in deg per solver time unit.
FreeRollLevel initial_level(const Case& c, double seconds_per_unit) {
    if (!c.motion.roll || !c.motion.free_roll)
        throw std::logic_error("FreeRollCoupling: the case has no free roll");
    FreeRollLevel level;
    level.phi = c.motion.roll->phi0_deg();
    level.rate = c.motion.roll->roll_rate_deg_s() * seconds_per_unit;
    return level;
}

constexpr std::size_t values_per_level = 4;

void append(std::vector<double>& out, const FreeRollLevel& l) {
    for (double v : {l.time, l.phi, l.rate, l.acceleration}) out.push_back(v);
}

FreeRollLevel level_at(const std::vector<double>& v, std::size_t k) {
    const std::size_t o = k * values_per_level;
    return FreeRollLevel{v[o], v[o + 1], v[o + 2], v[o + 3]};
}

} // namespace

FreeRollCoupling::FreeRollCoupling(const Case& c, double seconds_per_unit)
    : m_moment_centre(c.reference.moment_centre),
      m_axis_point(c.motion.roll ? c.motion.roll->axis_point() : Vec3::Zero()),
      m_inertia(c.motion.free_roll
                    ? c.motion.free_roll->inertia_nd * std::pow(c.reference.length, 5)
                    : 0.0),
      m_seconds_per_unit(seconds_per_unit), m_roll(initial_level(c, seconds_per_unit)) {
    const LoadReference reference = load_reference(c, c.freestream.alpha_deg);
    m_moment_scale = reference.dynamic_pressure * reference.area * reference.length;
}

double FreeRollCoupling::acceleration_of(const ForceMoment& loads) {
    // About the roll axis: M_a = M_c + (c - a) x F; only its x component drives the roll, and
    // M_phi = -M_x (phi is right-handed about -x).
    const Vec3 moment = loads.moment + (m_moment_centre - m_axis_point).cross(loads.force);
    const double m_phi = -moment.x();
    m_rolling_moment_coefficient = m_phi / m_moment_scale;
    return rad_to_deg(m_phi / m_inertia);
}

void FreeRollCoupling::start(const ForceMoment& loads) {
    FreeRollLevel level = m_roll.now();
    level.acceleration = acceleration_of(loads);
    m_roll = FreeRollIntegrator(level);
}

void FreeRollCoupling::resume(const std::vector<double>& record, const std::string& file) {
    const bool one = record.size() == values_per_level;
    if (!one && record.size() != 2 * values_per_level)
        throw InputError(
            fmt::format("{}: malformed restart (free roll: {} values)", file, record.size()));
    for (double v : record)
        if (!std::isfinite(v))
            throw InputError(fmt::format("{}: malformed restart (free roll: not finite)", file));
    const FreeRollLevel now = level_at(record, 0);
    std::optional<FreeRollLevel> before;
    if (!one) before = level_at(record, 1);
    if (before && !(before->time < now.time))
        throw InputError(fmt::format("{}: malformed restart (free roll: times)", file));
    m_roll = FreeRollIntegrator(now, before);
}

std::vector<double> FreeRollCoupling::record() const {
    std::vector<double> out;
    append(out, m_roll.now());
    if (m_roll.before()) append(out, *m_roll.before());
    return out;
}

RollState FreeRollCoupling::predict(double dt) {
    const RollState s = state_of(m_roll.predict(dt));
    m_predicted_rate_hz = s.rate_deg_s / 360.0;
    return s;
}

void FreeRollCoupling::correct(double time, const ForceMoment& loads) {
    m_roll.correct(time, acceleration_of(loads));
}

std::optional<RollState> FreeRollCoupling::before() const {
    if (!m_roll.before()) return std::nullopt;
    return state_of(*m_roll.before());
}

RollState FreeRollCoupling::state_of(const FreeRollLevel& level) const {
    return RollState{level.phi, level.rate / m_seconds_per_unit};
}

} // namespace cartwheel
