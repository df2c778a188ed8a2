// [time] and [output].
#include "common/casefile/readers.hpp"

#include <cmath>
#include <initializer_list>

#include <fmt/format.h>

namespace cartwheel::casefile_detail {

namespace {

/// Fails on the first of `keys` present: they belong to the other mode.
void reject(TomlTable& t, std::initializer_list<std::string_view> keys, std::string_view mode) {
    for (std::string_view key : keys)
        if (t.has(key)) t.fail(key, fmt::format("only with mode = \"{}\"", mode));
}

/// Exactly one of `keys` must be present; returns it.
std::string_view one_of(TomlTable& t, std::initializer_list<std::string_view> keys) {
    std::string_view found;
    for (std::string_view key : keys) {
        if (!t.has(key)) continue;
        if (!found.empty()) t.fail(key, fmt::format("give either {} or {}, not both", found, key));
        found = key;
    }
    if (found.empty()) t.fail("", fmt::format("needs one of {}", fmt::join(keys, ", ")));
    return found;
}

/// The steady stopping rules (a steady [time], or an unsteady case's [time.static]).
TimeSettings::StaticSolve read_steady_stopping(TomlTable& t) {
    TimeSettings::StaticSolve s;
    s.cycles = static_cast<int>(t.integer_or("cycles", 2000, Range::between(1, 1e7)));
    s.residual_drop = t.number_or("residual_drop", 6.0, Range{0.0, 16.0, true, false});
    s.divergence_orders = t.number_or("divergence_orders", 8.0, Range{0.0, 300.0, true, false});
    if (t.has("loads_tolerance") && !t.has("loads_window"))
        t.fail("loads_tolerance", "needs loads_window (the cycles the loads must settle over)");
    s.loads_window = static_cast<int>(t.integer_or("loads_window", 0, Range::between(2, 1e6)));
    s.loads_tolerance = t.number_or("loads_tolerance", 1e-4, Range{0.0, 1.0, true, false});
    return s;
}

void read_unsteady(TomlTable& t, TimeSettings& s, const MotionSettings& motion,
                   const std::optional<TimeScale>& scale, const std::string& scale_hint) {
    reject(t, {"cycles", "residual_drop", "divergence_orders", "loads_window", "loads_tolerance"},
           "steady");
    s.scheme = t.choice_or("scheme", "bdf2", {"bdf1", "bdf2"}) == "bdf1"
                   ? TimeSettings::Scheme::bdf1
                   : TimeSettings::Scheme::bdf2;
    const std::string_view step_key =
        one_of(t, {"steps_per_revolution", "steps_per_cycle", "dt_s", "dt_nd"});
    // With a free roll a revolution is that of the initial rate, which must not be 0 then.
    auto needs_initial_rate = [&](std::string_view key) {
        if (motion.roll && motion.roll->frequency_hz() == 0.0)
            t.fail(key, "a free roll from rest has no revolution: give dt_s or dt_nd, and steps");
    };
    if (step_key == "steps_per_revolution") {
        if (!motion.roll) t.fail(step_key, "needs [motion.roll]");
        needs_initial_rate(step_key);
        const auto n = t.integer(step_key, Range::between(1, 1e7));
        s.dt_s = motion.roll->period_s() / static_cast<double>(n);
    } else if (step_key == "steps_per_cycle") {
        if (!motion.pitching) t.fail(step_key, "needs [motion.pitching]");
        const auto n = t.integer(step_key, Range::between(1, 1e7));
        s.dt_s = motion.pitching->motion.period_s() / static_cast<double>(n);
    } else if (step_key == "dt_s") {
        if (!scale) t.fail(step_key, fmt::format("needs the time scale: give {}", scale_hint));
        s.dt_s = t.number(step_key, Range::positive());
    } else {
        s.dt_nd = t.number(step_key, Range::positive());
        if (scale) s.dt_s = scale->to_seconds(s.dt_nd);
    }
    // Every motion needs the time scale (read_motion), so a dt in seconds always converts.
    if (step_key != "dt_nd") s.dt_nd = scale->to_nondimensional(*s.dt_s);

    const std::string_view length_key = one_of(t, {"steps", "revolutions", "oscillations"});
    if (length_key == "steps") {
        s.steps = t.integer(length_key, Range::between(1, 1e9));
    } else {
        double duration_s = 0.0;
        if (length_key == "revolutions") {
            if (!motion.roll) t.fail(length_key, "needs [motion.roll]");
            needs_initial_rate(length_key);
            duration_s = t.number(length_key, Range::positive()) * motion.roll->period_s();
        } else {
            if (!motion.pitching) t.fail(length_key, "needs [motion.pitching]");
            duration_s =
                t.number(length_key, Range::positive()) * motion.pitching->motion.period_s();
        }
        // Whole steps, rounded up; the tolerance keeps 2 revolutions x 360 steps at 720.
        const double steps = std::ceil(duration_s / *s.dt_s - 1e-9);
        if (steps > 1e9) t.fail(length_key, fmt::format("{} steps: too many", steps));
        s.steps = static_cast<std::int64_t>(steps);
    }
    s.inner_cycles = static_cast<int>(t.integer_or("inner_cycles", 50, Range::between(1, 1e6)));
    s.inner_residual_drop = t.number_or("inner_residual_drop", 3.0, Range{0.0, 16.0, true, false});
    if (t.has("inner_loads_tolerance") && !t.has("inner_loads_window"))
        t.fail("inner_loads_tolerance",
               "needs inner_loads_window (the inner cycles the loads must settle over)");
    s.inner_loads_window =
        static_cast<int>(t.integer_or("inner_loads_window", 0, Range::between(2, 1e6)));
    s.inner_loads_tolerance =
        t.number_or("inner_loads_tolerance", 1e-4, Range{0.0, 1.0, true, false});
    s.predictor = t.choice_or("predictor", "previous", {"previous", "linear"}) == "linear"
                      ? TimeSettings::Predictor::linear
                      : TimeSettings::Predictor::previous;
    s.after_remap = t.choice_or("after_remap", "bdf2", {"bdf2", "bdf1"}) == "bdf1"
                        ? TimeSettings::AfterRemap::bdf1
                        : TimeSettings::AfterRemap::bdf2;
    s.periodic_tolerance = t.number_or("periodic_tolerance", 1e-3, Range{0.0, 1.0, true, false});
    s.stop_when_periodic = t.boolean_or("stop_when_periodic", false);
    if (s.stop_when_periodic && motion.free_roll)
        t.fail("stop_when_periodic", "a free roll has no period known in advance");
    if (std::optional<TomlTable> statics = t.optional_table("static")) {
        s.static_solve = read_steady_stopping(*statics);
        statics->finish();
    }
}

} // namespace

TimeSettings read_time(std::optional<TomlTable>& table, const MotionSettings& motion,
                       const std::optional<TimeScale>& scale, const std::string& scale_hint) {
    TimeSettings s;
    if (!table) return s; // load_case checks that no motion needs [time]
    TomlTable& t = *table;
    const std::string mode = t.choice_or("mode", "steady", {"steady", "unsteady"});
    if (mode == "steady") {
        if (motion.time_dependent())
            t.fail(t.has("mode") ? "mode" : "", "the case's motion needs mode = \"unsteady\"");
        reject(t,
               {"scheme", "steps_per_revolution", "steps_per_cycle", "dt_s", "dt_nd", "steps",
                "revolutions", "oscillations", "inner_cycles", "inner_residual_drop",
                "inner_loads_window", "inner_loads_tolerance", "predictor", "after_remap",
                "periodic_tolerance", "stop_when_periodic"},
               "unsteady");
        if (t.has("static"))
            t.fail("static", "only with mode = \"unsteady\" (its sequential-static solves)");
        const TimeSettings::StaticSolve stopping = read_steady_stopping(t);
        s.cycles = stopping.cycles;
        s.residual_drop = stopping.residual_drop;
        s.divergence_orders = stopping.divergence_orders;
        s.loads_window = stopping.loads_window;
        s.loads_tolerance = stopping.loads_tolerance;
    } else {
        s.mode = TimeSettings::Mode::unsteady;
        read_unsteady(t, s, motion, scale, scale_hint);
    }
    t.finish();
    return s;
}

OutputSettings read_output(std::optional<TomlTable>& table, const CaseInfo& info) {
    OutputSettings o;
    o.folder = info.folder / "out";
    if (!table) return o;
    TomlTable& t = *table;
    if (t.has("folder")) {
        std::filesystem::path folder = t.string("folder");
        if (folder.empty()) t.fail("folder", "must not be empty");
        o.folder = (folder.is_relative() ? info.folder / folder : folder).lexically_normal();
    }
    o.vtk_every = static_cast<int>(t.integer_or("vtk_every", 0, Range::between(0, 1e9)));
    o.vtk_volume = t.boolean_or("vtk_volume", true);
    o.vtk_surface = t.boolean_or("vtk_surface", true);
    o.frame = t.choice_or("frame", "inertial", {"inertial", "body"}) == "body"
                  ? OutputSettings::Frame::body
                  : OutputSettings::Frame::inertial;
    o.restart_every = static_cast<int>(t.integer_or("restart_every", 0, Range::between(0, 1e9)));
    t.finish();
    return o;
}

} // namespace cartwheel::casefile_detail
