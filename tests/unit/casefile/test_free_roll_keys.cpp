// [motion.roll] free = true (a 1-DOF free roll): the valid variants load (the initial rate,
// from rest with dt and steps), and every misuse is one line naming the key: the inertia
// missing, not positive or without free, a schedule or table with a free roll, a pitching, a
// revolution of a roll from rest, stop_when_periodic.
#include "common/casefile/case.hpp"
#include "common/core/error.hpp"
#include "tests/support/input_error.hpp"
#include "tests/unit/casefile/case_text.hpp"

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using test::edited;
using test::line_of;
using test::write_case;

/// The valid case's schedule replaced by canards fixed at 0.
const std::pair<std::string, std::string> fixed_canards{
    "initial_deg = 15.0\n"
    "events = [\n"
    "  { roll_deg = 55.0, command_deg = -15.0 },\n"
    "  { roll_deg = 190.0, command_deg = 15.0 },\n"
    "  { roll_deg = 200.0, command_deg = -15.0 },\n"
    "  { roll_deg = 235.0, command_deg = 15.0 },\n"
    "]\n",
    "fixed_deg = 0.0\n"};
const std::pair<std::string, std::string> no_travel_time{
    "travel_time_s = 0.006666666666666667   # 21 deg of roll at 8.75 Hz\n", ""};

/// The free roll's [motion.roll] lines in place of the case's.
std::pair<std::string, std::string> roll_lines(const std::string& lines) {
    return {"frequency_hz = 8.75\n", lines};
}

std::string load_error(const std::string& test, const std::string& text) {
    return test::input_error_of([&] { (void)load_case(write_case(test, text)); });
}

void expect_names(const std::string& message, int line, const std::string& key,
                  const std::string& reason) {
    const std::string where = "case.toml:" + std::to_string(line) + ": " + key;
    EXPECT_NE(message.find(where), std::string::npos) << "want '" << where << "' in: " << message;
    EXPECT_NE(message.find(reason), std::string::npos) << "want '" << reason << "' in: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

TEST(FreeRollKeys, AFreeRollWithFixedCanardsLoadsWithItsInitialRate) {
    const Case c = load_case(
        write_case("free_roll",
                   edited({fixed_canards, no_travel_time,
                           roll_lines("frequency_hz = 8.75\nfree = true\ninertia_nd = 25.0\n")})));
    ASSERT_TRUE(c.motion.free_roll.has_value());
    EXPECT_DOUBLE_EQ(c.motion.free_roll->inertia_nd, 25.0);
    EXPECT_DOUBLE_EQ(c.motion.roll->frequency_hz(), 8.75);
    // steps_per_revolution and revolutions are those of the initial rate.
    EXPECT_NEAR(*c.time.dt_s, 1.0 / (360.0 * 8.75), 1e-18);
    EXPECT_EQ(c.time.steps, 1080);
    // A prescribed roll has none.
    const Case prescribed =
        load_case(write_case("prescribed_roll", edited({fixed_canards, no_travel_time})));
    EXPECT_FALSE(prescribed.motion.free_roll.has_value());
}

TEST(FreeRollKeys, AFreeRollMayStartFromRestWithATimeStepAndSteps) {
    const Case c = load_case(write_case(
        "free_roll_rest",
        edited({fixed_canards,
                no_travel_time,
                roll_lines("frequency_hz = 0.0\nfree = true\ninertia_nd = 25.0\n"),
                {"steps_per_revolution = 360\nrevolutions = 3\n", "dt_nd = 0.01\nsteps = 50\n"}})));
    EXPECT_EQ(c.motion.roll->frequency_hz(), 0.0);
    EXPECT_EQ(c.time.steps, 50);
}

TEST(FreeRollKeys, TheInertiaIsRequiredPositiveAndOnlyWithFree) {
    const std::string missing =
        edited({fixed_canards, no_travel_time, roll_lines("frequency_hz = 8.75\nfree = true\n")});
    expect_names(load_error("free_no_inertia", missing), line_of(missing, "[motion.roll]"),
                 "motion.roll", "missing key 'inertia_nd'");
    for (const char* value : {"0.0", "-2.0"}) {
        const std::string bad =
            edited({fixed_canards, no_travel_time,
                    roll_lines(std::string("frequency_hz = 8.75\nfree = true\ninertia_nd = ") +
                               value + "\n")});
        expect_names(load_error("free_bad_inertia", bad), line_of(bad, "inertia_nd"),
                     "motion.roll.inertia_nd", "must be > 0");
    }
    const std::string not_free = edited(
        {fixed_canards, no_travel_time, roll_lines("frequency_hz = 8.75\ninertia_nd = 2.0\n")});
    expect_names(load_error("inertia_not_free", not_free), line_of(not_free, "inertia_nd"),
                 "motion.roll.inertia_nd", "only with free = true");
    const std::string free_false =
        edited({fixed_canards, no_travel_time,
                roll_lines("frequency_hz = 8.75\nfree = false\ninertia_nd = 2.0\n")});
    expect_names(load_error("inertia_free_false", free_false), line_of(free_false, "inertia_nd"),
                 "motion.roll.inertia_nd", "only with free = true");
}

TEST(FreeRollKeys, AScheduleOrTableIsRefusedWithAFreeRoll) {
    const std::string schedule =
        edited({roll_lines("frequency_hz = 8.75\nfree = true\ninertia_nd = 25.0\n")});
    expect_names(load_error("free_schedule", schedule), line_of(schedule, "events = ["),
                 "motion.canards.events", "only fixed_deg");
    const std::string table =
        edited({{fixed_canards.first, "table = [ { roll_deg = 0.0, deflection_deg = 0.0 } ]\n"},
                no_travel_time,
                roll_lines("frequency_hz = 8.75\nfree = true\ninertia_nd = 25.0\n")});
    expect_names(load_error("free_table", table), line_of(table, "table = ["),
                 "motion.canards.table", "only fixed_deg");
}

TEST(FreeRollKeys, APitchingIsRefusedWithAFreeRoll) {
    const std::string text = edited(
        {fixed_canards, no_travel_time,
         roll_lines("frequency_hz = 8.75\nfree = true\ninertia_nd = 25.0\n\n[motion.pitching]\n"
                    "amplitude_deg = 1.0\nfrequency_hz = 5.0\npitch_point = [10.0, 0.0, 0.0]\n"
                    "treatment = \"relative\"\ncomponents = [\"sting\"]\n")});
    expect_names(load_error("free_pitching", text), line_of(text, "[motion.pitching]"),
                 "motion.pitching", "takes no pitching");
}

TEST(FreeRollKeys, ARollFromRestHasNoRevolution) {
    const std::string text =
        edited({fixed_canards, no_travel_time,
                roll_lines("frequency_hz = 0.0\nfree = true\ninertia_nd = 25.0\n")});
    expect_names(load_error("free_rest_revolution", text), line_of(text, "steps_per_revolution"),
                 "time.steps_per_revolution", "from rest has no revolution");
    const std::string revolutions =
        edited({fixed_canards,
                no_travel_time,
                roll_lines("frequency_hz = 0.0\nfree = true\ninertia_nd = 25.0\n"),
                {"steps_per_revolution = 360\n", "dt_nd = 0.01\n"}});
    expect_names(load_error("free_rest_revolutions", revolutions),
                 line_of(revolutions, "revolutions = 3"), "time.revolutions",
                 "from rest has no revolution");
    // A prescribed roll still must not be 0.
    const std::string prescribed = edited("frequency_hz = 8.75", "frequency_hz = 0.0");
    expect_names(load_error("rest_prescribed", prescribed), line_of(prescribed, "frequency_hz"),
                 "motion.roll.frequency_hz", "must not be 0");
}

TEST(FreeRollKeys, AFreeRollHasNoPeriodToStopAt) {
    const std::string text =
        edited({fixed_canards,
                no_travel_time,
                roll_lines("frequency_hz = 8.75\nfree = true\ninertia_nd = 25.0\n"),
                {"inner_cycles = 40\n", "inner_cycles = 40\nstop_when_periodic = true\n"}});
    expect_names(load_error("free_periodic", text), line_of(text, "stop_when_periodic"),
                 "time.stop_when_periodic", "no period known in advance");
}

} // namespace
} // namespace cartwheel
