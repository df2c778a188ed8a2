// CanardMotion: delta(t) from the roll angle, the hinge rotation's sign, surface velocity.
#include "common/motion/actuator.hpp"
#include "common/motion/canard_motion.hpp"

#include <numbers>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

// Schedule 0 at 8.75 Hz (test_actuator.cpp): travel from -15 at 79.5 deg to +15 at 100.5.
CanardMotion schedule_0(double phi0_deg) {
    DitherSchedule s;
    s.events = {{79.5, 15.0}, {259.5, -15.0}};
    const RollMotion roll(8.75, phi0_deg);
    const DitherActuator a(s, ActuatorLimits{15.0, 1.0 / 150.0}, roll.roll_rate_deg_s());
    return CanardMotion(roll, a.profile(), CanardHinge{Vec3(3.0, 0.0, 0.0), Vec3(0.0, 2.0, 0.0)});
}

TEST(CanardMotion, DeflectionIsExactInTime) {
    const CanardMotion c = schedule_0(0.0);
    // phi = 3150 t: 90 deg (mid-travel, delta = 0) at t = 90 / 3150 s.
    EXPECT_NEAR(c.deflection_deg(90.0 / 3150.0), 0.0, 1e-11);
    EXPECT_NEAR(c.deflection_deg(100.5 / 3150.0), 15.0, 1e-11);
    // The actuator's own rate while travelling: 2 x 15 / (1/150 s) = 4500 deg/s.
    EXPECT_NEAR(c.deflection_rate_deg_s(85.0 / 3150.0), 4500.0, 1e-9);
    EXPECT_NEAR(c.deflection_rate_deg_s(150.0 / 3150.0), 0.0, 1e-12);
    // One revolution later (1/8.75 s) the same.
    EXPECT_NEAR(c.deflection_deg(90.0 / 3150.0 + 1.0 / 8.75), 0.0, 1e-10);
    // Breakpoints in time: 79.5, 100.5, 259.5, 280.5 deg -> / 3150 s (and 0).
    const std::vector<double> t = c.breakpoint_times(1e-6, 1.0 / 8.75 - 1e-6);
    ASSERT_EQ(t.size(), 4u);
    EXPECT_NEAR(t[0], 79.5 / 3150.0, 1e-15);
    EXPECT_NEAR(t[3], 280.5 / 3150.0, 1e-15);
}

TEST(CanardMotion, ScheduleIsTiedToTheRollAngle) {
    // Starting at phi0 = 90 the canards are mid-travel at t = 0.
    const CanardMotion c = schedule_0(90.0);
    EXPECT_NEAR(c.deflection_deg(0.0), 0.0, 1e-11);
    EXPECT_NEAR(c.deflection_deg(10.5 / 3150.0), 15.0, 1e-11);
}

TEST(CanardMotion, PositiveDeflectionIsNoseUp) {
    const CanardMotion c = schedule_0(0.0);
    const double t = 100.5 / 3150.0; // delta = +15
    // The canard's leading edge (ahead of the hinge, smaller x) rises; its trailing edge drops.
    const Vec3 le = c.deflected(Vec3(2.5, 0.8, 0.0), t);
    const Vec3 te = c.deflected(Vec3(3.5, 0.8, 0.0), t);
    const double d = 15.0 * std::numbers::pi / 180.0;
    EXPECT_NEAR(le.z(), 0.5 * std::sin(d), 1e-14);
    EXPECT_NEAR(le.x(), 3.0 - 0.5 * std::cos(d), 1e-14);
    EXPECT_NEAR(le.y(), 0.8, 1e-14);
    EXPECT_LT(te.z(), 0.0);
    EXPECT_NEAR(c.hinge().axis.norm(), 1.0, 1e-15); // (0, 2, 0) normalised
}

TEST(CanardMotion, HingeVelocityIsTheTimeDerivativeOfPosition) {
    const CanardMotion c = schedule_0(0.0);
    const double t = 85.0 / 3150.0, h = 1e-9;
    const Vec3 x0(2.6, 0.7, 0.0);
    const Vec3 derivative = (c.deflected(x0, t + h) - c.deflected(x0, t - h)) / (2.0 * h);
    const Vec3 u = c.hinge_velocity(c.deflected(x0, t), t);
    EXPECT_LE((u - derivative).norm(), 1e-5 * derivative.norm());
    EXPECT_GT(u.z(), 0.0); // nose going up
}

} // namespace
} // namespace cartwheel
