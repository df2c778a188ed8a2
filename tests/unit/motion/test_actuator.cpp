// The rate-limited actuator on the dither schedules of reference/rolling-missile.md, with
// values computed by hand.
//
// Actuator: max 15 deg, full travel (30 deg) in 21 deg of roll at 8.75 Hz, i.e.
// 21 / (360 x 8.75) = 21 / 3150 s = 1/150 s; rate 30 x 150 = 4500 deg/s.
// At 8.75 Hz (3150 deg/s of roll) that is 4500 / 3150 = 10/7 deg per degree of roll (a full
// travel spans 21 deg of roll); at 17.5 Hz (6300 deg/s) 5/7 deg per degree (42 deg of roll).
#include "common/core/error.hpp"
#include "common/motion/actuator.hpp"

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

constexpr double travel_s = 1.0 / 150.0;
constexpr double exact = 1e-12; // the profile is closed form: only round-off remains

DitherActuator actuator(std::vector<DitherEvent> events, double f_hz, int revolutions = 1,
                        std::optional<double> initial = std::nullopt) {
    DitherSchedule s;
    s.events = std::move(events);
    s.period_revolutions = revolutions;
    s.initial_deg = initial;
    return DitherActuator(s, ActuatorLimits{15.0, travel_s}, 360.0 * f_hz);
}

// Schedule 0: start -15, +15 at 79.5, -15 at 259.5.
const std::vector<DitherEvent> schedule_0 = {{79.5, 15.0}, {259.5, -15.0}};
// Schedule 1: start +15, -15 at 55, +15 at 190, -15 at 200, +15 at 235.
const std::vector<DitherEvent> schedule_1 = {
    {55.0, -15.0}, {190.0, 15.0}, {200.0, -15.0}, {235.0, 15.0}};

void expect_periodic(const DitherActuator& a, const DeflectionProfile& p) {
    const double start = a.periodic_start();
    EXPECT_NEAR(a.period_map(start), start, exact) << "state at the end of a period";
    const auto [lo, hi] = a.periodic_starts();
    EXPECT_NEAR(lo, hi, 1e-6) << "periodic start not unique";
    for (double phi = 0.0; phi < p.period_deg(); phi += 7.25) {
        EXPECT_NEAR(p.deflection_deg(phi + p.period_deg()), p.deflection_deg(phi), exact);
        EXPECT_NEAR(p.deflection_deg(phi - p.period_deg()), p.deflection_deg(phi), exact);
    }
    // Just before the end of the period the deflection is (continuously) the start's.
    EXPECT_NEAR(p.deflection_deg(p.period_deg() - 1e-9), start, 1e-8);
}

TEST(DitherActuator, Schedule0At8p75Hz) {
    const DitherActuator a = actuator(schedule_0, 8.75, 1, -15.0);
    EXPECT_NEAR(a.rate_per_roll_deg(), 10.0 / 7.0, exact);
    const DeflectionProfile p = a.profile();
    // Holds -15 until 79.5; travels 30 deg in 21 deg of roll: +15 at 100.5; holds until
    // 259.5; back to -15 at 280.5; holds through 360 + 79.5.
    EXPECT_NEAR(p.deflection_deg(0.0), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(79.4), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(79.5), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(80.5), -15.0 + 10.0 / 7.0, exact);       // -13.5714
    EXPECT_NEAR(p.deflection_deg(90.0), 0.0, exact);                      // 10.5 x 10/7 = 15
    EXPECT_NEAR(p.deflection_deg(100.4), 15.0 - 0.1 * 10.0 / 7.0, 1e-11); // 14.857
    EXPECT_NEAR(p.deflection_deg(100.5), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(101.0), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(259.5), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(270.0), 0.0, exact);
    EXPECT_NEAR(p.deflection_deg(280.5), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(300.0), -15.0, exact);
    EXPECT_NEAR(p.slope(85.0), 10.0 / 7.0, exact);
    EXPECT_NEAR(p.slope(200.0), 0.0, exact);
    EXPECT_NEAR(p.slope(275.0), -10.0 / 7.0, exact);
    expect_periodic(a, p);
    // The breakpoints: 0 (period start), 79.5, 100.5, 259.5, 280.5.
    ASSERT_EQ(p.knots().size(), 5u);
    EXPECT_NEAR(p.knots()[2].roll_deg, 100.5, exact);
    EXPECT_NEAR(p.knots()[4].roll_deg, 280.5, exact);
}

TEST(DitherActuator, Schedule0At17p5HzEveryRevolution) {
    const DeflectionProfile p = actuator(schedule_0, 17.5, 1, -15.0).profile();
    // 5/7 deg per roll degree: 79.5 -> 79.5 + 42 = 121.5; 259.5 -> 301.5.
    EXPECT_NEAR(p.deflection_deg(79.5), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(80.5), -15.0 + 5.0 / 7.0, exact); // -14.2857
    EXPECT_NEAR(p.deflection_deg(100.5), 0.0, exact);              // 21 x 5/7 = 15
    EXPECT_NEAR(p.deflection_deg(121.4), 15.0 - 0.1 * 5.0 / 7.0, 1e-11);
    EXPECT_NEAR(p.deflection_deg(121.5), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(280.5), 0.0, exact);
    EXPECT_NEAR(p.deflection_deg(301.5), -15.0, exact);
    expect_periodic(actuator(schedule_0, 17.5, 1, -15.0), p);
}

TEST(DitherActuator, Schedule0At17p5HzEverySecondRevolution) {
    // Events in the first revolution of a two-revolution period; the second holds -15.
    const DitherActuator a = actuator(schedule_0, 17.5, 2, -15.0);
    const DeflectionProfile p = a.profile();
    EXPECT_DOUBLE_EQ(p.period_deg(), 720.0);
    EXPECT_NEAR(p.deflection_deg(100.5), 0.0, exact);
    EXPECT_NEAR(p.deflection_deg(121.5), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(301.5), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(360.0 + 100.5), -15.0, exact); // no event this revolution
    EXPECT_NEAR(p.deflection_deg(360.0 + 280.5), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(720.0 + 100.5), 0.0, exact); // the next period
    expect_periodic(a, p);
}

TEST(DitherActuator, Schedule1At8p75HzWithReversal) {
    const DitherActuator a = actuator(schedule_1, 8.75, 1, 15.0);
    const DeflectionProfile p = a.profile();
    // +15 until 55; down 30 deg in 21 deg of roll: -15 at 76 (0 at 65.5).
    EXPECT_NEAR(p.deflection_deg(54.9), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(55.0), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(65.5), 0.0, exact);
    EXPECT_NEAR(p.deflection_deg(76.0), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(76.1), -15.0, exact);
    // +15 commanded at 190: up 10/7 per degree for 10 degrees, to -15 + 100/7 = -5/7.
    EXPECT_NEAR(p.deflection_deg(190.0), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(195.0), -15.0 + 50.0 / 7.0, exact); // -7.857
    // The turning point: -15 commanded at 200 before +15 is reached.
    EXPECT_NEAR(p.deflection_deg(200.0), -5.0 / 7.0, exact); // -0.714286
    EXPECT_LT(p.deflection_deg(199.9), p.deflection_deg(200.0));
    EXPECT_LT(p.deflection_deg(200.1), p.deflection_deg(200.0));
    EXPECT_NEAR(p.slope(199.0), 10.0 / 7.0, exact);
    EXPECT_NEAR(p.slope(201.0), -10.0 / 7.0, exact);
    // Back down: 100/7 deg at 10/7 per degree = 10 degrees: -15 at 210.
    EXPECT_NEAR(p.deflection_deg(205.0), -5.0 / 7.0 - 50.0 / 7.0, exact); // -7.857
    EXPECT_NEAR(p.deflection_deg(210.0), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(220.0), -15.0, exact);
    // +15 at 235: 0 at 245.5, +15 at 256, held through 360 + 55.
    EXPECT_NEAR(p.deflection_deg(235.0), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(245.5), 0.0, exact);
    EXPECT_NEAR(p.deflection_deg(256.0), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(359.0), 15.0, exact);
    expect_periodic(a, p);
}

TEST(DitherActuator, Schedule1At17p5HzEveryRevolution) {
    const DitherActuator a = actuator(schedule_1, 17.5, 1, 15.0);
    const DeflectionProfile p = a.profile();
    // 5/7 per degree: 55 -> -15 at 97 (0 at 76).
    EXPECT_NEAR(p.deflection_deg(76.0), 0.0, exact);
    EXPECT_NEAR(p.deflection_deg(97.0), -15.0, exact);
    // 190 -> 200: up 50/7 to -55/7 = -7.857 (turning point), back down 10 deg to -15 at 210.
    EXPECT_NEAR(p.deflection_deg(200.0), -55.0 / 7.0, exact);
    EXPECT_NEAR(p.deflection_deg(205.0), -55.0 / 7.0 - 25.0 / 7.0, exact); // -11.43
    EXPECT_NEAR(p.deflection_deg(210.0), -15.0, exact);
    // 235 -> +15 at 277 (0 at 256).
    EXPECT_NEAR(p.deflection_deg(256.0), 0.0, exact);
    EXPECT_NEAR(p.deflection_deg(277.0), 15.0, exact);
    expect_periodic(a, p);
}

TEST(DitherActuator, Schedule1At17p5HzEverySecondRevolution) {
    const DitherActuator a = actuator(schedule_1, 17.5, 2, 15.0);
    const DeflectionProfile p = a.profile();
    EXPECT_NEAR(p.deflection_deg(200.0), -55.0 / 7.0, exact);
    EXPECT_NEAR(p.deflection_deg(277.0), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(360.0 + 76.0), 15.0, exact); // held through revolution 2
    EXPECT_NEAR(p.deflection_deg(360.0 + 200.0), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(720.0 + 200.0), -55.0 / 7.0, exact);
    expect_periodic(a, p);
}

TEST(DitherActuator, PeriodMapForgetsTheStartOnceTheActuatorRests) {
    // Schedule 0 at 8.75 Hz from 0 deg: -15 (in force since 259.5) reached at 15 / (10/7)
    // = 10.5 deg of roll, so the period ends at -15 whatever the start.
    const DitherActuator a = actuator(schedule_0, 8.75);
    const DitherActuator::PeriodRun run = a.run_period(0.0);
    EXPECT_TRUE(run.rested);
    EXPECT_NEAR(run.knots[1].roll_deg, 10.5, exact);
    EXPECT_NEAR(run.end_deg, -15.0, exact);
    EXPECT_NEAR(a.periodic_start(), -15.0, exact); // no initial deflection needed
}

TEST(DitherActuator, TravelAcrossRollZeroSetsThePeriodicStart) {
    // -15 at 170, +15 at 350 (8.75 Hz): at 360 the canards are 10 deg of roll into their
    // travel: -15 + 10 x 10/7 = -5/7; +15 at 371 = 11 deg; -15 at 191.
    const DitherActuator a = actuator({{170.0, -15.0}, {350.0, 15.0}}, 8.75);
    EXPECT_NEAR(a.periodic_start(), -5.0 / 7.0, exact);
    const DeflectionProfile p = a.profile();
    EXPECT_NEAR(p.deflection_deg(0.0), -5.0 / 7.0, exact);
    EXPECT_NEAR(p.deflection_deg(5.0), -5.0 / 7.0 + 50.0 / 7.0, exact); // 6.43
    EXPECT_NEAR(p.deflection_deg(11.0), 15.0, exact);
    EXPECT_NEAR(p.deflection_deg(191.0), -15.0, exact);
    EXPECT_NEAR(p.deflection_deg(355.0), -15.0 + 50.0 / 7.0, exact);
    expect_periodic(a, p);

    // Starting at -15 instead cannot be periodic: an error that gives the periodic start.
    const DitherActuator wrong = actuator({{170.0, -15.0}, {350.0, 15.0}}, 8.75, 1, -15.0);
    try {
        (void)wrong.profile();
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("-0.714285714"), std::string::npos) << e.what();
    }
}

TEST(DitherActuator, NonUniquePeriodicStateNeedsTheInitialDeflection) {
    // +15 at 0, -15 at 180, an actuator 24 times slower than the roll (1/24 deg per degree):
    // 180 degrees of roll move the canards 7.5 deg only, so they never arrive. Every start d
    // in [-15, 7.5] returns to itself (up 7.5, down 7.5); above 7.5 the +15 limit clips.
    DitherSchedule s;
    s.events = {{0.0, 15.0}, {180.0, -15.0}};
    const double roll_rate = 3150.0, rate = roll_rate / 24.0; // 131.25 deg/s
    const ActuatorLimits slow{15.0, 30.0 / rate};
    const DitherActuator a(s, slow, roll_rate);
    const auto [lo, hi] = a.periodic_starts();
    EXPECT_NEAR(lo, -15.0, 1e-9);
    EXPECT_NEAR(hi, 7.5, 1e-9);
    EXPECT_NEAR(a.period_map(10.0), 7.5, exact);
    EXPECT_THROW((void)a.periodic_start(), InputError);

    s.initial_deg = -3.0;
    const DeflectionProfile p = DitherActuator(s, slow, roll_rate).profile();
    EXPECT_NEAR(p.deflection_deg(0.0), -3.0, exact);
    EXPECT_NEAR(p.deflection_deg(180.0), 4.5, exact);
    EXPECT_NEAR(p.deflection_deg(270.0), 0.75, exact);
    EXPECT_NEAR(p.deflection_deg(360.0), -3.0, exact);

    s.initial_deg = 10.0; // the limit would clip the first period: not periodic
    EXPECT_THROW((void)DitherActuator(s, slow, roll_rate).profile(), InputError);
}

TEST(DitherActuator, Validation) {
    // A command beyond the actuator's limit names the event.
    try {
        (void)actuator({{10.0, 15.0}, {20.0, -20.0}}, 8.75);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("event 1"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)actuator({{20.0, 15.0}, {20.0, -15.0}}, 8.75), InputError);
    EXPECT_THROW((void)actuator({{360.0, 15.0}}, 8.75), InputError);
    EXPECT_NO_THROW((void)actuator({{360.0, 15.0}}, 8.75, 2));
    EXPECT_THROW((void)actuator({{-1.0, 15.0}}, 8.75), InputError);
    EXPECT_THROW((void)actuator({}, 8.75), InputError);
    EXPECT_THROW((void)actuator(schedule_0, 0.0), InputError);
    EXPECT_THROW((void)actuator(schedule_0, 8.75, 1, 16.0), InputError);
    DitherSchedule s;
    s.events = schedule_0;
    EXPECT_THROW(DitherActuator(s, ActuatorLimits{15.0, 0.0}, 3150.0), InputError);
    EXPECT_THROW(DitherActuator(s, ActuatorLimits{0.0, travel_s}, 3150.0), InputError);
}

} // namespace
} // namespace cartwheel
