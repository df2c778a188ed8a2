// RollMotion: phi(t), the sign of roll (counter-clockwise seen from the nose), rotations and
// the frame velocity used by the ALE flux.
#include "common/motion/roll.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double tol) {
    EXPECT_LE((a - b).norm(), tol)
        << "got (" << a.transpose() << "), expected (" << b.transpose() << ")";
}

TEST(RollMotion, AngleIsLinearInTime) {
    const RollMotion roll(8.75, 10.0);
    // phi = 10 + 360 x 8.75 x 0.01 = 10 + 31.5 = 41.5 deg.
    EXPECT_DOUBLE_EQ(roll.roll_deg(0.01), 41.5);
    EXPECT_DOUBLE_EQ(roll.roll_rate_deg_s(), 3150.0);
    EXPECT_DOUBLE_EQ(roll.roll_rate_rad_s(), 2.0 * std::numbers::pi * 8.75);
    EXPECT_DOUBLE_EQ(roll.time_at_roll(41.5), 0.01);
    EXPECT_DOUBLE_EQ(roll.period_s(), 1.0 / 8.75);
    // Not wrapped: three revolutions later the angle keeps growing.
    EXPECT_NEAR(roll.roll_deg(3.0 / 8.75), 10.0 + 1080.0, 1e-9);
}

TEST(RollMotion, PositiveRollIsCounterClockwiseSeenFromTheNose) {
    // Seen from the nose (looking aft along +x, z up) +y is on the viewer's left (9 o'clock)
    // and counter-clockwise takes 9 o'clock to 6 o'clock (-z), 12 o'clock (+z) to 9 (+y).
    const RollMotion roll(1.0); // phi = 90 deg at t = 0.25 s
    const Mat3 r = roll.body_to_inertial(0.25);
    expect_near(r * Vec3::UnitY(), -Vec3::UnitZ(), 1e-15);
    expect_near(r * Vec3::UnitZ(), Vec3::UnitY(), 1e-15);
    expect_near(r * Vec3::UnitX(), Vec3::UnitX(), 1e-15);
    // Right-handed about -x: the angular velocity points along -x.
    expect_near(roll.angular_velocity(), Vec3(-2.0 * std::numbers::pi, 0.0, 0.0), 1e-15);
}

TEST(RollMotion, RotationsAreInverseAndProper) {
    const RollMotion roll(17.5, 33.0, Vec3(0.0, 0.2, -0.1));
    const double t = 0.0123;
    const Mat3 r = roll.body_to_inertial(t);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
    EXPECT_LE((r * roll.inertial_to_body(t) - Mat3::Identity()).norm(), 1e-14);
    const Vec3 x(3.0, 0.8, -0.4);
    expect_near(roll.to_body(roll.to_inertial(x, t), t), x, 1e-14);
    // Points on the roll axis do not move.
    const Vec3 on_axis(7.0, 0.2, -0.1);
    expect_near(roll.to_inertial(on_axis, t), on_axis, 1e-14);
}

TEST(RollMotion, FrameVelocityIsTheTimeDerivativeOfPosition) {
    const RollMotion roll(8.75, 20.0, Vec3(0.0, 0.1, 0.3));
    const Vec3 x_body(4.0, 0.5, 0.25);
    const double t = 0.004, h = 1e-7;
    const Vec3 x_now = roll.to_inertial(x_body, t);
    const Vec3 derivative =
        (roll.to_inertial(x_body, t + h) - roll.to_inertial(x_body, t - h)) / (2.0 * h);
    // u_Omega evaluated in the inertial frame at the point's current position.
    expect_near(roll.frame_velocity(x_now), derivative, 1e-6);
    // Same formula in the body frame: the body-frame velocity, turned, is the inertial one.
    expect_near(roll.body_to_inertial(t) * roll.frame_velocity(x_body), roll.frame_velocity(x_now),
                1e-12);
    // |u| = omega r: r = |(0.5 - 0.1, 0.25 - 0.3)| in the y-z plane.
    const double radius = std::hypot(0.4, -0.05);
    EXPECT_NEAR(roll.frame_velocity(x_body).norm(), roll.roll_rate_rad_s() * radius, 1e-12);
}

TEST(RollMotion, DefaultIsNoRoll) {
    const RollMotion roll;
    EXPECT_EQ(roll.roll_deg(5.0), 0.0);
    expect_near(roll.frame_velocity(Vec3(1, 2, 3)), Vec3::Zero(), 0.0);
    EXPECT_THROW((void)roll.period_s(), std::logic_error);
}

} // namespace
} // namespace cartwheel
