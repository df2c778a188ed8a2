// Tabulated periodic delta(phi): linear interpolation that wraps around the period.
#include "common/core/error.hpp"
#include "common/motion/deflection_profile.hpp"

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

TEST(DeflectionProfile, TableInterpolatesAndWraps) {
    const DeflectionProfile p =
        DeflectionProfile::tabulated({{0.0, 0.0}, {90.0, 10.0}, {180.0, 0.0}, {270.0, -10.0}}, 1);
    EXPECT_DOUBLE_EQ(p.period_deg(), 360.0);
    EXPECT_DOUBLE_EQ(p.deflection_deg(45.0), 5.0);
    EXPECT_DOUBLE_EQ(p.deflection_deg(90.0), 10.0);
    // Past the last point: from (270, -10) to (360, 0): -5 at 315.
    EXPECT_DOUBLE_EQ(p.deflection_deg(315.0), -5.0);
    EXPECT_DOUBLE_EQ(p.deflection_deg(-45.0), -5.0);
    EXPECT_DOUBLE_EQ(p.deflection_deg(405.0), 5.0);
    EXPECT_DOUBLE_EQ(p.slope(10.0), 10.0 / 90.0);
    EXPECT_DOUBLE_EQ(p.slope(300.0), 10.0 / 90.0);
    EXPECT_DOUBLE_EQ(p.max_abs_deg(), 10.0);
}

TEST(DeflectionProfile, TableNotStartingAtZero) {
    // (30, 10) and (300, -8): at 0 we are 60 of the 90 degrees from (-60, -8) to (30, 10):
    // -8 + (60/90) 18 = 4; at 330, 30 of 90 from (300, -8) to (390, 10): -8 + 6 = -2.
    const DeflectionProfile p = DeflectionProfile::tabulated({{30.0, 10.0}, {300.0, -8.0}}, 1);
    EXPECT_NEAR(p.deflection_deg(0.0), 4.0, 1e-13);
    EXPECT_NEAR(p.deflection_deg(330.0), -2.0, 1e-13);
    EXPECT_NEAR(p.deflection_deg(165.0), 1.0, 1e-13); // halfway from 30 to 300
}

TEST(DeflectionProfile, TwoRevolutionTableAndBreakpoints) {
    const DeflectionProfile p = DeflectionProfile::tabulated({{0.0, 0.0}, {400.0, 8.0}}, 2);
    EXPECT_DOUBLE_EQ(p.period_deg(), 720.0);
    EXPECT_DOUBLE_EQ(p.deflection_deg(200.0), 4.0);
    EXPECT_DOUBLE_EQ(p.deflection_deg(560.0), 4.0); // (400, 8) -> (720, 0)
    const std::vector<double> b = p.breakpoints(-10.0, 1500.0);
    // 0, 400, then one period on 720, 1120, and 1440 (<= 1500).
    ASSERT_EQ(b.size(), 5u);
    EXPECT_DOUBLE_EQ(b[0], 0.0);
    EXPECT_DOUBLE_EQ(b[1], 400.0);
    EXPECT_DOUBLE_EQ(b[2], 720.0);
    EXPECT_DOUBLE_EQ(b[3], 1120.0);
    EXPECT_DOUBLE_EQ(b[4], 1440.0);
}

TEST(DeflectionProfile, Validation) {
    EXPECT_THROW(DeflectionProfile::tabulated({}, 1), InputError);
    EXPECT_THROW(DeflectionProfile::tabulated({{10.0, 0.0}, {10.0, 1.0}}, 1), InputError);
    EXPECT_THROW(DeflectionProfile::tabulated({{20.0, 0.0}, {10.0, 1.0}}, 1), InputError);
    EXPECT_THROW(DeflectionProfile::tabulated({{360.0, 0.0}}, 1), InputError);
    EXPECT_THROW(DeflectionProfile::tabulated({{0.0, 0.0}}, 0), InputError);
    EXPECT_DOUBLE_EQ(DeflectionProfile().deflection_deg(123.0), 0.0);
    EXPECT_DOUBLE_EQ(DeflectionProfile::constant(15.0).deflection_deg(-1e6), 15.0);
}

} // namespace
} // namespace cartwheel
