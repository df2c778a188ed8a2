// The two complete cases in tests/data/casefile: RM-1 with dither schedule 1 (3D, a shape
// part and a file part) and AGARD CT5 (2D, pitching).
#include "common/casefile/case.hpp"
#include "tests/support/test_paths.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

const std::filesystem::path data = cartwheel::test::test_data_dir() / "casefile";

TEST(LoadCase, RollingMissile3d) {
    const Case c = load_case(data / "rm1_schedule1.toml");
    EXPECT_EQ(c.info.name, "rm1-schedule1-8.75Hz");
    EXPECT_EQ(c.info.dimension, 3);
    EXPECT_EQ(c.info.folder, data.lexically_normal());

    // Geometry: the missile recipe and a file part whose tag 1 is named.
    ASSERT_EQ(c.geometry.parts.size(), 2u);
    const auto* recipe = std::get_if<ShapeRecipe>(&c.geometry.parts[0].source);
    ASSERT_NE(recipe, nullptr);
    EXPECT_EQ(recipe->kind(), "missile");
    const std::vector<std::string> names = c.geometry.parts[0].component_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "canard_left"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "body"), names.end());
    const auto* file = std::get_if<FilePart>(&c.geometry.parts[1].source);
    ASSERT_NE(file, nullptr);
    EXPECT_EQ(file->path, (data / "sting.tri").lexically_normal());
    EXPECT_EQ(file->names.at(1), "sting");
    EXPECT_NE(c.geometry.parts[1].where.find("rm1_schedule1.toml:15: geometry.part[1]"),
              std::string::npos)
        << c.geometry.parts[1].where;
    EXPECT_EQ(c.geometry.settings_for("canard_left").max_level, 12);
    EXPECT_EQ(c.geometry.settings_for("canard_left").min_level, 10);
    EXPECT_EQ(c.geometry.settings_for("canard_right").max_level, 12);
    EXPECT_EQ(c.geometry.settings_for("sting").max_level, 7);
    EXPECT_EQ(c.geometry.settings_for("body").max_level, 9); // [geometry] default

    // Domain: 64 x 32 x 32 in 4 x 2 x 2 root cells of 16.
    EXPECT_EQ(c.domain.lo, Vec3(-20.0, -16.0, -16.0));
    EXPECT_EQ(c.domain.hi, Vec3(44.0, 16.0, 16.0));
    EXPECT_EQ(c.domain.root_cells, (std::array<int, 3>{4, 2, 2}));
    EXPECT_EQ(c.domain.base_level, 1);
    EXPECT_DOUBLE_EQ(c.domain.root_cell_size(), 16.0);
    EXPECT_FALSE(c.domain.symmetry[4]);

    // Refinement: cone, shell (cell 1/16 of a 16 root cell: level log2(256) = 8), cylinder, box.
    ASSERT_EQ(c.refine.size(), 4u);
    const RefineRegion& cone = c.refine[0];
    EXPECT_EQ(cone.kind, RefineRegion::Kind::cone);
    EXPECT_TRUE(cone.contains(Vec3(10.0, 8.0, 0.0))); // s = 0.5: radius 1 + 0.5 x 15 = 8.5
    EXPECT_FALSE(cone.contains(Vec3(10.0, 0.0, 9.0)));
    EXPECT_FALSE(cone.contains(Vec3(-2.0, 0.0, 0.0)));
    const RefineRegion& shell = c.refine[1];
    EXPECT_EQ(shell.kind, RefineRegion::Kind::shell);
    EXPECT_EQ(shell.level, 8);
    ASSERT_TRUE(shell.cell_size.has_value());
    EXPECT_TRUE(shell.contains(Vec3(10.0, 0.0, 1.0)));
    EXPECT_FALSE(shell.contains(Vec3(10.0, 0.2, 0.0))); // inside the inner radius
    EXPECT_FALSE(shell.contains(Vec3(10.0, 1.6, 0.0)));
    EXPECT_EQ(c.refine[2].kind, RefineRegion::Kind::cylinder);
    EXPECT_EQ(c.refine[2].level, 7);
    EXPECT_EQ(c.refine[3].kind, RefineRegion::Kind::box);
    EXPECT_TRUE(c.refine[3].contains(Vec3(3.0, 1.0, -1.0)));

    // Freestream and reference; the time scale D / V_inf = 1.582e-4 s.
    EXPECT_DOUBLE_EQ(c.freestream.mach, 1.6);
    EXPECT_DOUBLE_EQ(c.freestream.gamma, 1.4);
    ASSERT_TRUE(c.freestream.speed_of_sound_m_s.has_value());
    EXPECT_NEAR(*c.freestream.speed_of_sound_m_s, 340.29, 0.01);
    const double a = 3.0 * std::numbers::pi / 180.0;
    EXPECT_LE((c.freestream.direction(3) - Vec3(std::cos(a), 0.0, std::sin(a))).norm(), 1e-15);
    EXPECT_NEAR(c.reference.area, std::numbers::pi / 4.0, 1e-15);
    EXPECT_EQ(c.reference.moment_centre, Vec3(10.0, 0.0, 0.0));
    ASSERT_TRUE(c.time_scale.has_value());
    EXPECT_NEAR(c.time_scale->reference_time_s(), 1.582e-4, 5e-8);

    // Motion: roll at 8.75 Hz, schedule 1 through the actuator: the turning point at 200 deg
    // is -15 + 10 x 10/7 = -5/7 deg (tests/unit/motion/test_actuator.cpp).
    ASSERT_TRUE(c.motion.roll.has_value());
    EXPECT_DOUBLE_EQ(c.motion.roll->frequency_hz(), 8.75);
    ASSERT_TRUE(c.motion.canards.has_value());
    const CanardSettings& canards = *c.motion.canards;
    EXPECT_EQ(canards.mode, CanardSettings::Mode::schedule);
    EXPECT_EQ(canards.components, (std::vector<std::string>{"canard_left", "canard_right"}));
    EXPECT_EQ(canards.schedule.events.size(), 4u);
    EXPECT_NEAR(canards.motion.deflection_deg(200.0 / 3150.0), -5.0 / 7.0, 1e-10);
    EXPECT_NEAR(canards.motion.deflection_deg(0.0), 15.0, 1e-12);
    EXPECT_TRUE(c.motion.time_dependent());

    // Time: 360 steps per revolution (1 deg of roll = 1/3150 s), 3 revolutions.
    EXPECT_EQ(c.time.mode, TimeSettings::Mode::unsteady);
    EXPECT_EQ(c.time.scheme, TimeSettings::Scheme::bdf2);
    ASSERT_TRUE(c.time.dt_s.has_value());
    EXPECT_NEAR(*c.time.dt_s, 1.0 / 3150.0, 1e-18);
    EXPECT_NEAR(c.time.dt_nd, (1.0 / 3150.0) / c.time_scale->reference_time_s(), 1e-12);
    EXPECT_NEAR(c.time.dt_nd, 2.007, 0.001); // 3.1746e-4 s / 1.582e-4 s
    EXPECT_EQ(c.time.steps, 1080);
    EXPECT_EQ(c.time.inner_cycles, 40);
    EXPECT_DOUBLE_EQ(c.time.inner_residual_drop, 2.5);

    EXPECT_EQ(c.output.folder, (data / "out" / "schedule1").lexically_normal());
    EXPECT_EQ(c.output.vtk_every, 10);
    EXPECT_EQ(c.output.frame, OutputSettings::Frame::inertial);
}

TEST(LoadCase, PitchingAirfoil2d) {
    const Case c = load_case(data / "ct5.toml");
    EXPECT_EQ(c.info.dimension, 2);
    ASSERT_EQ(c.geometry.parts.size(), 1u);
    const auto* recipe = std::get_if<ShapeRecipe>(&c.geometry.parts[0].source);
    ASSERT_NE(recipe, nullptr);
    EXPECT_EQ(recipe->dimension(), 2);

    EXPECT_EQ(c.domain.root_cells, (std::array<int, 3>{2, 2, 1}));
    EXPECT_EQ(c.domain.lo, Vec3(-20.0, -20.0, 0.0));
    // Root cells of 20; 0.01 needs 20 / 2^l <= 0.01: l = ceil(log2 2000) = ceil(10.97) = 11.
    ASSERT_EQ(c.refine.size(), 1u);
    EXPECT_EQ(c.refine[0].level, 11);
    EXPECT_DOUBLE_EQ(c.reference.area, 1.0); // 2D default: the reference length
    EXPECT_EQ(c.reference.moment_centre, Vec3(0.25, 0.0, 0.0));

    // k = 0.0814 with c / V = 0.1 / (0.755 x 319.49) s: 62.5 Hz.
    ASSERT_TRUE(c.motion.pitching.has_value());
    const PitchingMotion& p = c.motion.pitching->motion;
    EXPECT_EQ(c.motion.pitching->treatment, PitchingSettings::Treatment::domain);
    EXPECT_NEAR(p.frequency_hz(), 62.5, 0.01);
    EXPECT_DOUBLE_EQ(p.mean_deg(), 0.016);
    EXPECT_DOUBLE_EQ(p.amplitude_deg(), 2.51);
    EXPECT_EQ(p.pitch_point(), Vec3(0.25, 0.0, 0.0));
    EXPECT_NEAR(p.alpha_deg(0.25 * p.period_s()), 2.526, 1e-12);
    EXPECT_FALSE(c.motion.roll.has_value());

    // 100 steps per cycle, 3.5 cycles: 350 steps of T / 100.
    EXPECT_EQ(c.time.steps, 350);
    ASSERT_TRUE(c.time.dt_s.has_value());
    EXPECT_NEAR(*c.time.dt_s, p.period_s() / 100.0, 1e-18);
    EXPECT_EQ(c.output.folder, (data / "out").lexically_normal());
}

} // namespace
} // namespace cartwheel
