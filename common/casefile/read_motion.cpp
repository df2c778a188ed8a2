// [motion]: [motion.roll], [motion.canards], [motion.pitching].
#include "common/casefile/readers.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace cartwheel::casefile_detail {

namespace {

void require_time_scale(TomlTable& t, std::string_view key, const MotionContext& context) {
    if (!context.time_scale)
        t.fail(key,
               fmt::format("needs the dimensional time scale: give {}", context.time_scale_hint));
}

std::vector<std::string> read_components(TomlTable& t, std::string_view key,
                                         const MotionContext& context) {
    std::vector<std::string> names = t.strings(key);
    std::set<std::string> seen;
    for (const std::string& name : names) {
        if (!context.components.count(name))
            t.fail(key, fmt::format("no part produces a component named '{}'", name));
        if (!seen.insert(name).second) t.fail(key, fmt::format("'{}' listed twice", name));
    }
    return names;
}

/// [motion.roll]: the prescribed roll, or with free = true the roll at t = 0 and the inertia.
RollMotion read_roll(TomlTable& t, const TimeScale& scale, std::optional<FreeRollSettings>& free) {
    const bool is_free = t.boolean_or("free", false);
    if (t.has("inertia_nd") && !is_free)
        t.fail("inertia_nd", "only with free = true (a prescribed roll needs no inertia)");
    if (is_free) {
        if (!t.has("inertia_nd"))
            t.fail("", "missing key 'inertia_nd' (free = true: the roll inertia "
                       "I_xx / (rho_inf L_ref^5))");
        free = FreeRollSettings{t.number("inertia_nd", Range::positive())};
    }
    exclusive(t, "frequency_hz", "reduced_rate");
    double f = 0.0;
    if (t.has("frequency_hz"))
        f = t.number("frequency_hz");
    else if (t.has("reduced_rate")) // omega D / V_inf, omega = 2 pi f
        f = scale.angular_rate(t.number("reduced_rate")) / (2.0 * std::numbers::pi);
    else
        t.fail("", is_free ? "needs frequency_hz or reduced_rate (the initial rate; 0: from rest)"
                           : "needs frequency_hz or reduced_rate");
    if (f == 0.0 && !is_free)
        t.fail(t.has("frequency_hz") ? "frequency_hz" : "reduced_rate",
               "must not be 0 (leave out [motion.roll] for no roll)");
    const double phi0 = t.number_or("phi0_deg", 0.0, Range::between(-360.0, 360.0));
    const Vec3 axis_point = read_point_or(t, "axis_point", 3, Vec3::Zero());
    t.finish();
    return RollMotion(f, phi0, axis_point);
}

CanardSettings read_canards(TomlTable& t, const std::optional<RollMotion>& roll, bool free_roll,
                            const MotionContext& context) {
    CanardSettings c;
    c.components = read_components(t, "components", context);
    c.hinge.point = read_point(t, "hinge_point", 3);
    c.hinge.axis = read_point_or(t, "hinge_axis", 3, Vec3(0.0, 1.0, 0.0));
    if (c.hinge.axis.norm() == 0.0) t.fail("hinge_axis", "must not be zero");
    c.hinge.axis.normalize();
    c.actuator.max_deg = t.number("max_deg", Range{0.0, 90.0, true, false});
    c.actuator.travel_time_s = t.number_or("travel_time_s", 0.0, Range::positive());
    const double max = c.actuator.max_deg;
    auto deflection = [max](TomlTable& table, std::string_view key) {
        const double v = table.number(key);
        if (!(std::abs(v) <= max))
            table.fail(key,
                       fmt::format("beyond the actuator limit motion.canards.max_deg = {}", max));
        return v;
    };

    const int modes = static_cast<int>(t.has("fixed_deg")) + static_cast<int>(t.has("events")) +
                      static_cast<int>(t.has("table"));
    if (modes != 1) t.fail("", "give exactly one of fixed_deg, events, table");
    const std::string_view mode_key =
        t.has("fixed_deg") ? "fixed_deg" : (t.has("events") ? "events" : "table");
    if (t.has("initial_deg") && mode_key != "events") t.fail("initial_deg", "only with events");
    if (t.has("period_revolutions") && mode_key == "fixed_deg")
        t.fail("period_revolutions", "only with events or table");
    const int revolutions =
        static_cast<int>(t.integer_or("period_revolutions", 1, Range::between(1, 1000)));
    const Range roll_range{0.0, 360.0 * revolutions, false, true};

    if (mode_key == "fixed_deg") {
        c.mode = CanardSettings::Mode::fixed;
        c.fixed_deg = deflection(t, "fixed_deg");
        c.motion = CanardMotion(roll.value_or(RollMotion()),
                                DeflectionProfile::constant(c.fixed_deg), c.hinge);
        t.finish();
        return c;
    }
    // Schedules and tables are functions of the body roll angle, met in increasing order.
    if (!roll) t.fail(mode_key, "a dither schedule or table needs [motion.roll]");
    if (free_roll)
        t.fail(mode_key, "a schedule or table is premeshed along a roll known in advance, which a "
                         "free roll (motion.roll.free = true) is not: only fixed_deg");
    if (!(roll->frequency_hz() > 0.0))
        t.fail(mode_key, "needs a positive roll rate (motion.roll.frequency_hz > 0)");
    require_time_scale(t, mode_key, context);

    if (mode_key == "events") {
        c.mode = CanardSettings::Mode::schedule;
        if (!t.has("travel_time_s"))
            t.fail("", "missing key 'travel_time_s' (full actuator travel, seconds)");
        c.schedule.period_revolutions = revolutions;
        std::vector<TomlTable> events = t.tables("events");
        if (events.empty()) t.fail("events", "needs at least one event");
        for (TomlTable& e : events) {
            DitherEvent event;
            event.roll_deg = e.number("roll_deg", roll_range);
            if (!c.schedule.events.empty() && !(event.roll_deg > c.schedule.events.back().roll_deg))
                e.fail("roll_deg", fmt::format("must be greater than the previous event's {}",
                                               c.schedule.events.back().roll_deg));
            event.command_deg = deflection(e, "command_deg");
            e.finish();
            c.schedule.events.push_back(event);
        }
        if (t.has("initial_deg")) c.schedule.initial_deg = deflection(t, "initial_deg");
        try {
            const DitherActuator actuator(c.schedule, c.actuator, roll->roll_rate_deg_s());
            c.motion = CanardMotion(*roll, actuator.profile(), c.hinge);
        } catch (const InputError& error) {
            t.fail(t.has("initial_deg") ? "initial_deg" : "events", error.what());
        }
    } else {
        c.mode = CanardSettings::Mode::table;
        std::vector<ProfileKnot> points;
        std::vector<TomlTable> rows = t.tables("table");
        if (rows.empty()) t.fail("table", "needs at least one point");
        for (TomlTable& row : rows) {
            ProfileKnot k;
            k.roll_deg = row.number("roll_deg", roll_range);
            if (!points.empty() && !(k.roll_deg > points.back().roll_deg))
                row.fail("roll_deg", fmt::format("must be greater than the previous point's {}",
                                                 points.back().roll_deg));
            k.deflection_deg = deflection(row, "deflection_deg");
            row.finish();
            points.push_back(k);
        }
        c.motion = CanardMotion(*roll, DeflectionProfile::tabulated(points, revolutions), c.hinge);
    }
    t.finish();
    return c;
}

PitchingSettings read_pitching(TomlTable& t, const MotionContext& context) {
    PitchingSettings p;
    const double mean = t.number_or("mean_deg", 0.0, Range::between(-90.0, 90.0));
    const double amplitude = t.number("amplitude_deg", Range::between(0.0, 90.0));
    const Vec3 point = read_point(t, "pitch_point", context.dimension);
    // PitchingMotion works in 3D: a 2D point (x, y) is (x, 0, y) (motion/frames.hpp).
    const Vec3 point3 = context.dimension == 2 ? Vec3(point.x(), 0.0, point.y()) : point;
    exclusive(t, "frequency_hz", "reduced_frequency");
    if (t.has("frequency_hz"))
        p.motion = PitchingMotion::from_frequency(
            mean, amplitude, t.number("frequency_hz", Range::positive()), point3);
    else if (t.has("reduced_frequency"))
        p.motion = PitchingMotion::from_reduced_frequency(
            mean, amplitude, t.number("reduced_frequency", Range::positive()), *context.time_scale,
            point3);
    else
        t.fail("", "needs frequency_hz or reduced_frequency");
    const std::string treatment = t.choice_or("treatment", "domain", {"domain", "relative"});
    if (treatment == "relative") {
        p.treatment = PitchingSettings::Treatment::relative;
        p.components = read_components(t, "components", context);
    } else if (t.has("components")) {
        t.fail("components", "only with treatment = \"relative\" (a domain pitch moves all)");
    }
    t.finish();
    return p;
}

} // namespace

MotionSettings read_motion(TomlTable& t, const MotionContext& context) {
    MotionSettings m;
    if (t.has("roll")) {
        if (context.dimension == 2) t.fail("roll", "no roll in a 2D case");
        require_time_scale(t, "roll", context);
        TomlTable roll = t.table("roll");
        m.roll = read_roll(roll, *context.time_scale, m.free_roll);
    }
    if (t.has("pitching")) {
        require_time_scale(t, "pitching", context);
        TomlTable pitching = t.table("pitching");
        m.pitching = read_pitching(pitching, context);
        if (m.roll && m.pitching->treatment == PitchingSettings::Treatment::domain)
            t.fail("pitching", "the domain has one rigid motion: roll or a domain pitching, "
                               "not both");
        if (m.free_roll)
            t.fail("pitching", "a free roll (motion.roll.free = true) takes no pitching");
    }
    if (t.has("canards")) {
        if (context.dimension == 2) t.fail("canards", "no canards in a 2D case");
        TomlTable canards = t.table("canards");
        m.canards = read_canards(canards, m.roll, m.free_roll.has_value(), context);
    }
    t.finish();
    return m;
}

} // namespace cartwheel::casefile_detail
