#pragma once
/// \file
/// Canard dither schedules driven through a rate-limited actuator, solved exactly.
///
/// A schedule is a list of events (roll angle phi_k, commanded deflection c_k), periodic over
/// N revolutions (events on [0, 360 N)). From phi_k on, the actuator drives the deflection
/// toward c_k at its constant rate r = 2 max / travel_time (deg/s; full travel -max -> +max
/// takes travel_time) and holds it there. A command may arrive before the previous one is
/// reached: the actuator then turns around from where it is (schedule 1's reversal near
/// 200 deg). Because the roll rate is constant, the deflection is piecewise linear in phi
/// (and in t) with slopes 0 and +-r / (360 f) degrees per degree of roll; the breakpoints
/// (events, and the angles where a command is reached) are computed in closed form.
///
/// Periodicity (the state at the start of a period is the state at the end of the previous
/// one). Let P(d) be the deflection at the end of one period started at d. P is monotone and
/// piecewise linear with slopes 0 (the actuator came to rest on a command during the period)
/// and 1 (it never did). So g(d) = P(d) - d is non-increasing, g(-max) >= 0 >= g(+max), and
/// its zeros - the periodic starts - form one interval [a, b]. Iterating the period map from
/// a start d0 converges (monotonically) to the point of [a, b] nearest d0, so that point is
/// the periodic steady state reached from d0. We find a and b by bisection on g (each g is an
/// exact period run), and require the start to be periodic from t = 0:
/// - no initial deflection given: [a, b] must be a single point (it is whenever the actuator
///   rests at least once per period; otherwise the periodic state is not unique: error);
/// - initial deflection given: it must lie in [a, b] (error otherwise, naming the periodic
///   start), so the first period is already the periodic one.

#include "common/motion/deflection_profile.hpp"

#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cartwheel {

/// The canard actuator: travel limit and speed.
struct ActuatorLimits {
    double max_deg = 15.0;      ///< |delta| <= max_deg, degrees (> 0)
    double travel_time_s = 0.0; ///< time of a full travel -max -> +max, seconds (> 0)
    /// Actuator rate 2 max / travel_time, deg/s. Throws std::logic_error if no travel time
    /// was given (fixed or tabulated deflections have no rate).
    double rate_deg_s() const {
        if (!(travel_time_s > 0.0)) throw std::logic_error("actuator travel time not set");
        return 2.0 * max_deg / travel_time_s;
    }
};

/// One command: from roll angle `roll_deg` on, drive toward `command_deg`.
struct DitherEvent {
    double roll_deg = 0.0;    ///< degrees, in [0, 360 N)
    double command_deg = 0.0; ///< degrees, |command| <= ActuatorLimits::max_deg
};

/// A periodic command schedule.
struct DitherSchedule {
    std::vector<DitherEvent> events; ///< strictly increasing roll angles, at least one
    int period_revolutions = 1;      ///< N: the schedule repeats every 360 N degrees of roll
    /// Deflection at schedule roll angle 0 (degrees); optional: see the file comment.
    std::optional<double> initial_deg;
};

/// A schedule, an actuator and a roll rate: the exact periodic deflection history.
class DitherActuator {
  public:
    /// \param roll_rate_deg_s body roll rate 360 f, deg/s (> 0: the events are met in order)
    /// Throws InputError naming the event (0-based) or limit that is invalid: actuator
    /// limits not positive, commands or initial deflection beyond max_deg, events not
    /// strictly increasing in [0, 360 N).
    DitherActuator(DitherSchedule schedule, ActuatorLimits limits, double roll_rate_deg_s);

    /// Deflection rate while travelling, degrees of deflection per degree of roll.
    double rate_per_roll_deg() const { return m_rate; }
    /// Period in degrees of roll (360 N).
    double period_deg() const { return 360.0 * m_schedule.period_revolutions; }

    /// One exact period from deflection `start_deg` at roll 0.
    struct PeriodRun {
        std::vector<ProfileKnot> knots; ///< breakpoints on [0, P), first at roll 0
        double end_deg = 0.0;           ///< deflection at roll P
        bool rested = false;            ///< true if some command was reached (slope 0 of P)
    };
    /// Runs one period exactly from `start_deg` at roll 0 (no periodicity imposed).
    PeriodRun run_period(double start_deg) const;
    /// The period map P(d) = run_period(d).end_deg.
    double period_map(double start_deg) const { return run_period(start_deg).end_deg; }

    /// The interval [a, b] of periodic starts (a == b when unique), degrees.
    std::pair<double, double> periodic_starts() const;
    /// The start deflection used: the unique periodic start, or the given initial deflection
    /// if it is periodic. Throws InputError if it cannot be periodic (see the file comment).
    double periodic_start() const;
    /// The periodic deflection profile from periodic_start().
    DeflectionProfile profile() const;

  private:
    DitherSchedule m_schedule;
    ActuatorLimits m_limits;
    double m_rate = 0.0;
};

} // namespace cartwheel
