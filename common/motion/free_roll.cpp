#include "common/motion/free_roll.hpp"

#include <stdexcept>

namespace cartwheel {

FreeRollIntegrator::FreeRollIntegrator(const FreeRollLevel& now,
                                       const std::optional<FreeRollLevel>& before)
    : m_now(now), m_before(before) {
    if (m_before && !(m_before->time < m_now.time))
        throw std::logic_error("FreeRollIntegrator: the level before is not earlier");
}

FreeRollLevel FreeRollIntegrator::predict(double dt) const {
    if (!(dt > 0.0)) throw std::logic_error("FreeRollIntegrator::predict: dt must be > 0");
    FreeRollLevel p;
    p.time = m_now.time + dt;
    if (m_before) {
        // Adams-Bashforth 2 with a variable step: the acceleration extrapolated linearly from
        // t_{n-1}, t_n and integrated over [t_n, t_n + dt].
        const double r = dt / (m_now.time - m_before->time);
        const double slope = m_now.acceleration - m_before->acceleration; // per previous step
        p.rate = m_now.rate + dt * (m_now.acceleration + 0.5 * r * slope);
        p.acceleration = m_now.acceleration + r * slope;
    } else {
        p.rate = m_now.rate + dt * m_now.acceleration;
        p.acceleration = m_now.acceleration;
    }
    p.phi = m_now.phi + 0.5 * dt * (m_now.rate + p.rate);
    return p;
}

const FreeRollLevel& FreeRollIntegrator::correct(double time, double acceleration) {
    if (!(time > m_now.time))
        throw std::logic_error("FreeRollIntegrator::correct: time must be after now()");
    const double dt = time - m_now.time;
    FreeRollLevel c;
    c.time = time;
    c.acceleration = acceleration;
    c.rate = m_now.rate + 0.5 * dt * (m_now.acceleration + acceleration);
    c.phi = m_now.phi + 0.5 * dt * (m_now.rate + c.rate);
    m_before = m_now;
    m_now = c;
    return m_now;
}

} // namespace cartwheel
