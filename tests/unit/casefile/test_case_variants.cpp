// Variants of the valid 3D case that must load: the other canard modes, the 17.5 Hz
// two-revolution schedule, the reduced roll rate, a non-dimensional time step; and the errors
// peculiar to schedules and tables.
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

const std::string schedule_1_events = "initial_deg = 15.0\n"
                                      "events = [\n"
                                      "  { roll_deg = 55.0, command_deg = -15.0 },\n"
                                      "  { roll_deg = 190.0, command_deg = 15.0 },\n"
                                      "  { roll_deg = 200.0, command_deg = -15.0 },\n"
                                      "  { roll_deg = 235.0, command_deg = 15.0 },\n"
                                      "]\n";

TEST(CaseVariants, Schedule1At17p5HzEverySecondRevolution) {
    const Case c = load_case(write_case(
        "second_revolution", edited({{"frequency_hz = 8.75", "frequency_hz = 17.5"},
                                     {"initial_deg = 15.0", "initial_deg = 15.0\n"
                                                            "period_revolutions = 2"}})));
    const CanardMotion& m = c.motion.canards->motion;
    EXPECT_DOUBLE_EQ(m.profile().period_deg(), 720.0);
    // 6300 deg/s of roll; the same actuator spans 42 deg of roll: 5/7 deg per degree.
    EXPECT_NEAR(m.deflection_deg(76.0 / 6300.0), 0.0, 1e-10);          // mid-travel
    EXPECT_NEAR(m.deflection_deg(200.0 / 6300.0), -55.0 / 7.0, 1e-10); // turning point
    EXPECT_NEAR(m.deflection_deg(560.0 / 6300.0), 15.0, 1e-10);        // revolution 2 holds
    EXPECT_NEAR(m.deflection_deg(920.0 / 6300.0), -55.0 / 7.0, 1e-10); // next period
    EXPECT_NEAR(*c.time.dt_s, 1.0 / 6300.0, 1e-18);
    EXPECT_EQ(c.time.steps, 1080);
}

TEST(CaseVariants, TabulatedDeflection) {
    const Case c = load_case(write_case(
        "table", edited(schedule_1_events, "table = [\n"
                                           "  { roll_deg = 0.0, deflection_deg = 0.0 },\n"
                                           "  { roll_deg = 90.0, deflection_deg = 10.0 },\n"
                                           "  { roll_deg = 270.0, deflection_deg = -10.0 },\n"
                                           "]\n")));
    const CanardSettings& canards = *c.motion.canards;
    EXPECT_EQ(canards.mode, CanardSettings::Mode::table);
    // 3150 deg/s of roll: 45 deg is halfway to (90, 10); 315 halfway from (270, -10) to 360.
    EXPECT_NEAR(canards.motion.deflection_deg(45.0 / 3150.0), 5.0, 1e-10);
    EXPECT_NEAR(canards.motion.deflection_deg(315.0 / 3150.0), -5.0, 1e-10);
}

TEST(CaseVariants, FixedDeflection) {
    const Case c = load_case(write_case("fixed", edited(schedule_1_events, "fixed_deg = 15.0\n")));
    EXPECT_EQ(c.motion.canards->mode, CanardSettings::Mode::fixed);
    EXPECT_DOUBLE_EQ(c.motion.canards->motion.deflection_deg(0.123), 15.0);
    EXPECT_TRUE(c.motion.time_dependent()); // the roll still is
}

TEST(CaseVariants, ReducedRollRate) {
    // omega D / V = 0.0087 with D / V = 0.08613 / 544.47 = 1.58191e-4 s: f = 8.753 Hz.
    const Case c = load_case(
        write_case("reduced_rate", edited("frequency_hz = 8.75", "reduced_rate = 0.0087")));
    EXPECT_NEAR(c.motion.roll->frequency_hz(), 8.75, 0.01);
}

TEST(CaseVariants, NonDimensionalTimeStep) {
    // dt = 2 D / V = 3.1638e-4 s; 3 revolutions = 3 / 8.75 s = 0.342857 s: 1083.7 -> 1084.
    const Case c =
        load_case(write_case("dt_nd", edited("steps_per_revolution = 360", "dt_nd = 2.0")));
    EXPECT_DOUBLE_EQ(c.time.dt_nd, 2.0);
    EXPECT_NEAR(*c.time.dt_s, 2.0 * c.time_scale->reference_time_s(), 1e-18);
    EXPECT_EQ(c.time.steps, 1084);
}

TEST(CaseVariants, SequentialStaticStoppingRules) {
    const Case defaults = load_case(write_case("static_defaults", edited({})));
    EXPECT_EQ(defaults.time.static_solve.cycles, 2000); // a steady case's defaults
    EXPECT_DOUBLE_EQ(defaults.time.static_solve.residual_drop, 6.0);
    EXPECT_EQ(defaults.time.static_solve.loads_window, 0);
    const Case c = load_case(
        write_case("static_rules", edited({}) + "\n[time.static]\ncycles = 300\nresidual_drop = 4\n"
                                                "divergence_orders = 5\nloads_window = 20\n"
                                                "loads_tolerance = 1e-5\n"));
    EXPECT_EQ(c.time.static_solve.cycles, 300);
    EXPECT_DOUBLE_EQ(c.time.static_solve.residual_drop, 4.0);
    EXPECT_DOUBLE_EQ(c.time.static_solve.divergence_orders, 5.0);
    EXPECT_EQ(c.time.static_solve.loads_window, 20);
    EXPECT_DOUBLE_EQ(c.time.static_solve.loads_tolerance, 1e-5);
    EXPECT_EQ(c.time.inner_cycles, defaults.time.inner_cycles); // the dual-time keys untouched
}

std::string error_of(const std::string& test, const std::string& text) {
    return test::input_error_of([&] { (void)load_case(write_case(test, text)); });
}

TEST(CaseVariants, TableDeflectionBeyondActuatorLimit) {
    const std::string text =
        edited(schedule_1_events, "table = [\n"
                                  "  { roll_deg = 0.0, deflection_deg = 0.0 },\n"
                                  "  { roll_deg = 90.0, deflection_deg = 16.0 },\n"
                                  "]\n");
    const std::string message = error_of("table_limit", text);
    const std::string where =
        "case.toml:" + std::to_string(line_of(text, "deflection_deg = 16.0")) +
        ": motion.canards.table[1].deflection_deg";
    EXPECT_NE(message.find(where), std::string::npos) << message;
    EXPECT_NE(message.find("beyond the actuator limit"), std::string::npos) << message;
}

TEST(CaseVariants, EventsOutOfOrder) {
    const std::string text = edited("{ roll_deg = 200.0,", "{ roll_deg = 180.0,");
    const std::string message = error_of("events_order", text);
    const std::string where = "case.toml:" + std::to_string(line_of(text, "roll_deg = 180.0")) +
                              ": motion.canards.events[2].roll_deg";
    EXPECT_NE(message.find(where), std::string::npos) << message;
    EXPECT_NE(message.find("greater than the previous event's 190"), std::string::npos) << message;
}

TEST(CaseVariants, TwoDimensionalCrossChecks) {
    const std::string ct5 = test::read_text(test::casefile_data() / "ct5.toml");
    auto with = [&ct5](const std::string& from, const std::string& to) {
        std::string text = ct5;
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
        return text;
    };
    // A 3-number point in a 2D case.
    std::string text = with("moment_centre = [0.25, 0.0]", "moment_centre = [0.25, 0.0, 0.0]");
    std::string message = error_of("ct5_vector", text);
    EXPECT_NE(message.find("case.toml:" + std::to_string(line_of(text, "moment_centre")) +
                           ": reference.moment_centre"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("expected 2 numbers"), std::string::npos) << message;
    // A roll in a 2D case.
    text = with("[motion.pitching]", "[motion.roll]\nfrequency_hz = 10.0\n\n[motion.pitching]");
    message = error_of("ct5_roll", text);
    EXPECT_NE(message.find("case.toml:" + std::to_string(line_of(text, "[motion.roll]")) +
                           ": motion.roll"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("no roll in a 2D case"), std::string::npos) << message;
    // A 3D shape in a 2D case.
    text = with("shape = \"naca4\"\ndigits = \"0012\"\nchord = 1.0", "shape = \"sphere\"");
    message = error_of("ct5_shape", text);
    EXPECT_NE(message.find("geometry.part[0].shape"), std::string::npos) << message;
    EXPECT_NE(message.find("a 3D shape in a 2D case"), std::string::npos) << message;
}

} // namespace
} // namespace cartwheel
