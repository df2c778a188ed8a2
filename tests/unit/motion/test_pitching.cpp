// PitchingMotion with the AGARD CT5 oscillation: M 0.755, alpha = 0.016 + 2.51 sin(omega t)
// deg, k = omega c / (2 V_inf) = 0.0814 (62.5 Hz in the test), quarter-chord pitch axis.
#include "common/core/error.hpp"
#include "common/motion/pitching.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// c = 0.1 m with a = 319.49 m/s makes k = 0.0814 the test's 62.5 Hz (test_time_scale.cpp).
PitchingMotion ct5() {
    const TimeScale scale(0.755, 319.49, 0.1);
    return PitchingMotion::from_reduced_frequency(0.016, 2.51, 0.0814, scale, Vec3(0.25, 0.0, 0.0));
}

TEST(PitchingMotion, Ct5FrequencyAndIncidence) {
    const PitchingMotion p = ct5();
    EXPECT_NEAR(p.frequency_hz(), 62.5, 0.01);
    const double period = p.period_s();
    EXPECT_NEAR(period, 1.0 / 62.5, 1e-6);
    // alpha(0) = a0; a quarter period on: a0 + a1 = 2.526; three quarters: a0 - a1 = -2.494.
    EXPECT_NEAR(p.alpha_deg(0.0), 0.016, 1e-14);
    EXPECT_NEAR(p.alpha_deg(0.25 * period), 2.526, 1e-12);
    EXPECT_NEAR(p.alpha_deg(0.75 * period), -2.494, 1e-12);
    // d alpha/dt at t = 0: a1 omega = 2.51 x 2 pi 62.5 = 985.67 deg/s; zero at the peak.
    EXPECT_NEAR(p.alpha_rate_deg_s(0.0), 2.51 * p.angular_frequency_rad_s(), 1e-12);
    EXPECT_NEAR(p.alpha_rate_deg_s(0.0), 985.67, 0.2);
    EXPECT_NEAR(p.alpha_rate_deg_s(0.25 * period), 0.0, 1e-9);

    // The same motion given in Hz.
    const PitchingMotion hz = PitchingMotion::from_frequency(0.016, 2.51, 62.5, Vec3(0.25, 0, 0));
    EXPECT_NEAR(hz.angular_frequency_rad_s(), two_pi * 62.5, 1e-12);
    EXPECT_NEAR(hz.alpha_deg(0.003), p.alpha_deg(0.003), 1e-3);
}

TEST(PitchingMotion, PositiveAlphaIsNoseUp) {
    const PitchingMotion p = ct5();
    const double t = 0.25 * p.period_s(); // alpha = 2.526 deg
    const double a = 2.526 * std::numbers::pi / 180.0;
    // The leading edge (0, 0) sits 0.25 ahead of the pitch point: nose up lifts it.
    const Vec2 le = p.to_inertial(Vec2(0.0, 0.0), t);
    EXPECT_NEAR(le.x(), 0.25 - 0.25 * std::cos(a), 1e-12);
    EXPECT_NEAR(le.y(), 0.25 * std::sin(a), 1e-12);
    EXPECT_GT(le.y(), 0.0);
    // 3D: the same point as (x, 0, z), and the trailing edge goes down.
    const Vec3 le3 = p.to_inertial(Vec3(0.0, 0.0, 0.0), t);
    EXPECT_NEAR(le3.x(), le.x(), 1e-15);
    EXPECT_NEAR(le3.z(), le.y(), 1e-15);
    EXPECT_NEAR(le3.y(), 0.0, 1e-15);
    EXPECT_LT(p.to_inertial(Vec2(1.0, 0.0), t).y(), 0.0);
    EXPECT_NEAR(p.body_to_inertial(t).determinant(), 1.0, 1e-14);
}

TEST(PitchingMotion, FrameVelocityIsTheTimeDerivativeOfPosition) {
    const PitchingMotion p = ct5();
    const double t = 0.0031, h = 1e-8;
    const Vec2 xb(0.9, 0.03);
    const Vec2 d2 = (p.to_inertial(xb, t + h) - p.to_inertial(xb, t - h)) / (2.0 * h);
    EXPECT_LE((p.frame_velocity(p.to_inertial(xb, t), t) - d2).norm(), 1e-5 * d2.norm());
    const Vec3 xb3(0.9, 0.4, 0.03);
    const Vec3 d3 = (p.to_inertial(xb3, t + h) - p.to_inertial(xb3, t - h)) / (2.0 * h);
    EXPECT_LE((p.frame_velocity(p.to_inertial(xb3, t), t) - d3).norm(), 1e-5 * d3.norm());
    // 2D and 3D agree on the plane y = 0.
    const Vec3 u3 = p.frame_velocity(Vec3(0.9, 0.0, 0.03), t);
    const Vec2 u2 = p.frame_velocity(xb, t);
    EXPECT_NEAR(u3.x(), u2.x(), 1e-12);
    EXPECT_NEAR(u3.z(), u2.y(), 1e-12);
}

TEST(PitchingMotion, RejectsNegativeFrequency) {
    EXPECT_THROW(PitchingMotion(0.0, 1.0, -1.0, Vec3::Zero()), InputError);
}

} // namespace
} // namespace cartwheel
