// Time scales of reference/rolling-missile.md: D / V_inf = 1.582e-4 s, omega D / V_inf =
// 0.0087 at 8.75 Hz, the actuator's 6.67 ms = 42.1 D / V_inf.
#include "common/core/error.hpp"
#include "common/motion/time_scale.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

TEST(TimeScale, SpeedOfSoundFromTemperature) {
    // sqrt(1.4 x 287.05 x 288.15) = sqrt(115798.8) = 340.29 m/s (sea level, ISA).
    EXPECT_NEAR(speed_of_sound(1.4, air_gas_constant, 288.15), 340.29, 0.01);
    EXPECT_THROW(speed_of_sound(1.0, air_gas_constant, 288.15), InputError);
    EXPECT_THROW(speed_of_sound(1.4, air_gas_constant, 0.0), InputError);
}

TEST(TimeScale, RollingMissileReferenceTimeImpliesDiameter) {
    // M 1.6 at a = 340.29 m/s: V_inf = 544.47 m/s. The quoted D / V_inf = 1.582e-4 s implies
    // D = 1.582e-4 x 544.47 = 0.08613 m (86.1 mm).
    const double a = speed_of_sound(1.4, air_gas_constant, 288.15);
    EXPECT_NEAR(1.6 * a, 544.47, 0.02);
    const double implied_d = 1.582e-4 * 1.6 * a;
    EXPECT_NEAR(implied_d, 0.08613, 1e-5);

    // And back: that diameter gives 1.582e-4 s (quoted to 4 figures: +-5e-8 s).
    const TimeScale scale(1.6, a, 0.08613);
    EXPECT_NEAR(scale.velocity_m_s(), 544.47, 0.02);
    EXPECT_NEAR(scale.reference_time_s(), 1.582e-4, 5e-8);
    EXPECT_NEAR(scale.to_seconds(scale.to_nondimensional(0.25)), 0.25, 1e-15);
}

TEST(TimeScale, ReducedRollRateBothWays) {
    const double a = speed_of_sound(1.4, air_gas_constant, 288.15);
    const TimeScale scale(1.6, a, 0.08613);
    // omega D / V = 2 pi 8.75 x 1.582e-4 = 54.978 x 1.582e-4 = 0.0086976 -> 0.0087.
    EXPECT_NEAR(scale.reduced_rate(two_pi * 8.75), 0.0087, 5e-5);
    // Twice the roll rate, twice the reduced rate: 0.0174 at 17.5 Hz.
    EXPECT_NEAR(scale.reduced_rate(two_pi * 17.5), 0.0174, 1e-4);
    // Inverse: 0.0087 -> omega = 0.0087 / 1.582e-4 = 54.99 rad/s = 8.75 Hz.
    EXPECT_NEAR(scale.angular_rate(0.0087) / two_pi, 8.75, 0.05);
    EXPECT_NEAR(scale.angular_rate(scale.reduced_rate(3.0)), 3.0, 1e-12);

    // The reference's two figures alone: D / V = Sr_D / omega = 0.0087 / 54.978 = 1.5825e-4,
    // i.e. 1.582e-4 to the figures given.
    EXPECT_NEAR(0.0087 / (two_pi * 8.75), 1.582e-4, 1e-7);
}

TEST(TimeScale, ActuatorTravelInReferenceTimes) {
    // 21 deg of roll at 8.75 Hz = 21 / 3150 s = 1/150 s = 6.667 ms = 42.1 D / V_inf.
    const TimeScale scale(1.6, speed_of_sound(1.4, air_gas_constant, 288.15), 0.08613);
    const double travel_s = 21.0 / (360.0 * 8.75);
    EXPECT_NEAR(travel_s, 6.667e-3, 1e-6);
    EXPECT_NEAR(scale.to_nondimensional(travel_s), 42.1, 0.05);
    // The same 1/150 s at 17.5 Hz: 6300 deg/s x 1/150 s = 42 deg of roll.
    EXPECT_NEAR(360.0 * 17.5 * travel_s, 42.0, 1e-12);
}

TEST(TimeScale, ReducedFrequencyOfAgardCt5) {
    // CT5: k = omega c / (2 V) = 0.0814 at 62.5 Hz: c / V = 2 k / omega = 0.1628 / 392.70
    // = 4.1457e-4 s. For a 0.1 m chord at M 0.755: V = 241.21 m/s, a = 319.49 m/s.
    const TimeScale scale(0.755, 319.49, 0.1);
    EXPECT_NEAR(scale.reference_time_s(), 4.1457e-4, 1e-8);
    EXPECT_NEAR(scale.reduced_frequency(two_pi * 62.5), 0.0814, 1e-5);
    EXPECT_NEAR(scale.angular_frequency(0.0814) / two_pi, 62.5, 0.01);
}

TEST(TimeScale, RejectsNonPositiveInputs) {
    EXPECT_THROW(TimeScale(0.0, 340.0, 1.0), InputError);
    EXPECT_THROW(TimeScale(1.6, -1.0, 1.0), InputError);
    EXPECT_THROW(TimeScale(1.6, 340.0, 0.0), InputError);
}

} // namespace
} // namespace cartwheel
