#include "common/motion/actuator.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cartwheel {

namespace {

/// |g(d)| below this (degrees) counts as periodic: g is exact up to rounding (~1e-13).
constexpr double fixed_point_tolerance = 1e-10;
/// A set of periodic starts narrower than this (degrees) is one point.
constexpr double unique_width = 1e-6;
/// How far (degrees) a user's initial deflection may sit from the periodic start.
constexpr double initial_tolerance = 1e-6;

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

} // namespace

DitherActuator::DitherActuator(DitherSchedule schedule, ActuatorLimits limits,
                               double roll_rate_deg_s)
    : m_schedule(std::move(schedule)), m_limits(limits) {
    if (!positive_finite(limits.max_deg))
        throw InputError(fmt::format("actuator: max {} deg: must be > 0", limits.max_deg));
    if (!positive_finite(limits.travel_time_s))
        throw InputError(
            fmt::format("actuator: travel time {} s: must be > 0", limits.travel_time_s));
    if (!positive_finite(roll_rate_deg_s))
        throw InputError(fmt::format("dither schedule: roll rate {} deg/s: must be > 0 (the "
                                     "events are met in increasing roll angle)",
                                     roll_rate_deg_s));
    if (m_schedule.period_revolutions < 1)
        throw InputError(fmt::format("dither schedule: period of {} revolutions: must be >= 1",
                                     m_schedule.period_revolutions));
    if (m_schedule.events.empty())
        throw InputError("dither schedule: needs at least one event (a constant deflection is "
                         "not a schedule)");
    const double period = period_deg();
    const auto& events = m_schedule.events;
    for (std::size_t i = 0; i < events.size(); ++i) {
        const DitherEvent& e = events[i];
        if (!(e.roll_deg >= 0.0 && e.roll_deg < period))
            throw InputError(fmt::format("dither schedule: event {}: roll {} deg: must be in "
                                         "[0, {})",
                                         i, e.roll_deg, period));
        if (i > 0 && !(e.roll_deg > events[i - 1].roll_deg))
            throw InputError(fmt::format("dither schedule: event {}: roll {} deg: must be greater "
                                         "than the previous event's {} deg",
                                         i, e.roll_deg, events[i - 1].roll_deg));
        if (!(std::abs(e.command_deg) <= limits.max_deg))
            throw InputError(fmt::format("dither schedule: event {}: command {} deg: beyond the "
                                         "actuator limit +-{} deg",
                                         i, e.command_deg, limits.max_deg));
    }
    if (m_schedule.initial_deg && !(std::abs(*m_schedule.initial_deg) <= limits.max_deg))
        throw InputError(fmt::format("dither schedule: initial deflection {} deg: beyond the "
                                     "actuator limit +-{} deg",
                                     *m_schedule.initial_deg, limits.max_deg));
    m_rate = limits.rate_deg_s() / roll_rate_deg_s;
}

DitherActuator::PeriodRun DitherActuator::run_period(double start_deg) const {
    PeriodRun out;
    const auto& events = m_schedule.events;
    double d = start_deg;
    // Periodic: at roll 0 the command in force is the previous period's last one.
    double command = events.back().command_deg;
    out.knots.push_back({0.0, d});

    // Drive toward `command` over the roll interval [a, b): closed form, no stepping.
    auto advance = [&](double a, double b) {
        if (d == command) {
            out.rested = true;
            return;
        }
        const double needed = std::abs(command - d) / m_rate; // degrees of roll to arrive
        if (needed <= b - a) {
            const double reach = a + needed;
            d = command;
            out.rested = true;
            if (reach < b) out.knots.push_back({reach, d});
        } else {
            const double step = m_rate * (b - a);
            d = command > d ? std::min(d + step, command) : std::max(d - step, command);
        }
    };

    double a = 0.0;
    for (const DitherEvent& e : events) {
        advance(a, e.roll_deg);
        if (e.roll_deg > out.knots.back().roll_deg) out.knots.push_back({e.roll_deg, d});
        command = e.command_deg;
        a = e.roll_deg;
    }
    advance(a, period_deg());
    out.end_deg = d;
    return out;
}

std::pair<double, double> DitherActuator::periodic_starts() const {
    const double max = m_limits.max_deg;
    auto g = [this](double d) { return period_map(d) - d; };
    // g is non-increasing on [-max, max]: bisect for its first and last zero.
    double a = -max;
    if (g(-max) > fixed_point_tolerance) {
        double lo = -max, hi = max;
        for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
            const double mid = 0.5 * (lo + hi);
            (g(mid) > fixed_point_tolerance ? lo : hi) = mid;
        }
        a = hi;
    }
    double b = max;
    if (g(max) < -fixed_point_tolerance) {
        double lo = -max, hi = max;
        for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
            const double mid = 0.5 * (lo + hi);
            (g(mid) < -fixed_point_tolerance ? hi : lo) = mid;
        }
        b = lo;
    }
    if (a > b) a = b = 0.5 * (a + b); // bisection round-off around a single zero
    return {a, b};
}

double DitherActuator::periodic_start() const {
    const auto [a, b] = periodic_starts();
    const bool unique = b - a <= unique_width;
    // At a unique periodic start P is flat (slope 0), so one more period run lands on it
    // exactly rather than within the bisection tolerance.
    const double periodic = unique ? period_map(0.5 * (a + b)) : 0.0;
    if (!m_schedule.initial_deg) {
        if (!unique)
            throw InputError(fmt::format(
                "dither schedule: the actuator never comes to rest on a command, so every start "
                "deflection in [{:.9g}, {:.9g}] deg is periodic: give the initial deflection",
                a, b));
        return periodic;
    }
    const double initial = *m_schedule.initial_deg;
    if (unique) {
        if (std::abs(initial - periodic) > initial_tolerance)
            throw InputError(fmt::format("dither schedule: initial deflection {} deg cannot be "
                                         "periodic: the periodic deflection at roll 0 is {:.9g} "
                                         "deg (omit the initial deflection to use it)",
                                         initial, periodic));
        return periodic;
    }
    if (initial < a - initial_tolerance || initial > b + initial_tolerance)
        throw InputError(fmt::format("dither schedule: initial deflection {} deg cannot be "
                                     "periodic: the periodic starts are [{:.9g}, {:.9g}] deg",
                                     initial, a, b));
    return initial;
}

DeflectionProfile DitherActuator::profile() const {
    return DeflectionProfile(run_period(periodic_start()).knots, period_deg());
}

} // namespace cartwheel
