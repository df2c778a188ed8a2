#include "common/motion/deflection_profile.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cartwheel {

DeflectionProfile::DeflectionProfile(std::vector<ProfileKnot> knots, double period_deg)
    : m_knots(std::move(knots)), m_period(period_deg) {
    if (!(std::isfinite(period_deg) && period_deg > 0.0))
        throw InputError(fmt::format("deflection profile: period {} deg: must be > 0", period_deg));
    if (m_knots.empty()) throw InputError("deflection profile: needs at least one point");
    for (std::size_t i = 0; i < m_knots.size(); ++i) {
        const ProfileKnot& k = m_knots[i];
        if (!std::isfinite(k.deflection_deg))
            throw InputError(
                fmt::format("deflection profile: point {}: deflection must be finite", i));
        if (!(k.roll_deg >= 0.0 && k.roll_deg < period_deg))
            throw InputError(fmt::format("deflection profile: point {}: roll {} deg: must be in "
                                         "[0, {})",
                                         i, k.roll_deg, period_deg));
        if (i > 0 && !(k.roll_deg > m_knots[i - 1].roll_deg))
            throw InputError(fmt::format("deflection profile: point {}: roll {} deg: must be "
                                         "greater than the previous point's {} deg",
                                         i, k.roll_deg, m_knots[i - 1].roll_deg));
    }
}

DeflectionProfile DeflectionProfile::constant(double deflection_deg) {
    return DeflectionProfile({{0.0, deflection_deg}}, 360.0);
}

DeflectionProfile DeflectionProfile::tabulated(std::vector<ProfileKnot> points,
                                               int period_revolutions) {
    if (period_revolutions < 1)
        throw InputError(fmt::format("deflection table: period of {} revolutions: must be >= 1",
                                     period_revolutions));
    return DeflectionProfile(std::move(points), 360.0 * period_revolutions);
}

double DeflectionProfile::reduce(double roll_deg) const {
    double r = std::fmod(roll_deg, m_period);
    if (r < 0.0) r += m_period;
    if (r >= m_period) r -= m_period;
    return r;
}

DeflectionProfile::Segment DeflectionProfile::segment(double reduced) const {
    // First knot with roll > reduced; the segment starts one before it (wrapping).
    auto it = std::upper_bound(m_knots.begin(), m_knots.end(), reduced,
                               [](double v, const ProfileKnot& k) { return v < k.roll_deg; });
    const ProfileKnot& first = m_knots.front();
    const ProfileKnot& last = m_knots.back();
    if (it == m_knots.begin()) // before the first knot: from the last knot of the previous period
        return {last.roll_deg - m_period, last.deflection_deg, first.roll_deg,
                first.deflection_deg};
    if (it == m_knots.end()) // after the last knot: toward the first knot of the next period
        return {last.roll_deg, last.deflection_deg, first.roll_deg + m_period,
                first.deflection_deg};
    const ProfileKnot& a = *(it - 1);
    return {a.roll_deg, a.deflection_deg, it->roll_deg, it->deflection_deg};
}

double DeflectionProfile::deflection_deg(double roll_deg) const {
    const double r = reduce(roll_deg);
    const Segment s = segment(r);
    if (s.delta_a == s.delta_b) return s.delta_a; // holds exactly, no rounding
    const double w = (r - s.phi_a) / (s.phi_b - s.phi_a);
    return s.delta_a + w * (s.delta_b - s.delta_a);
}

double DeflectionProfile::slope(double roll_deg) const {
    const Segment s = segment(reduce(roll_deg));
    return (s.delta_b - s.delta_a) / (s.phi_b - s.phi_a);
}

std::vector<double> DeflectionProfile::breakpoints(double phi_lo, double phi_hi) const {
    std::vector<double> out;
    if (!(phi_hi >= phi_lo)) return out;
    const double first_period = std::floor(phi_lo / m_period);
    for (double n = first_period; n * m_period <= phi_hi; n += 1.0) {
        for (const ProfileKnot& k : m_knots) {
            const double phi = n * m_period + k.roll_deg;
            if (phi >= phi_lo && phi <= phi_hi) out.push_back(phi);
        }
    }
    return out;
}

double DeflectionProfile::max_abs_deg() const {
    double m = 0.0;
    for (const ProfileKnot& k : m_knots) m = std::max(m, std::abs(k.deflection_deg));
    return m;
}

} // namespace cartwheel
