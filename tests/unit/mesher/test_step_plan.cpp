// The step plan (mesher/step_plan) and the placement of relatively pitching components
// (mesher/case_geometry): which steps share a mesh, which pairs need an operator, and where a
// 2D airfoil pitching through a fixed mesh sits at a step.
#include "mesher/case_geometry.hpp"
#include "mesher/step_plan.hpp"

#include "common/shapes/recipe.hpp"
#include "tests/support/fpe.hpp"
#include "tests/support/test_paths.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace cartwheel;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

fs::path source_dir() { return test::test_data_dir().parent_path().parent_path(); }

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A copy of case file `from` in scratch folder `scratch`, with `edits` (old -> new text).
fs::path edited_case(const fs::path& from, const std::string& scratch,
                     const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string s = slurp(from);
    for (const auto& [old_text, new_text] : edits) {
        const std::size_t at = s.find(old_text);
        EXPECT_NE(at, std::string::npos) << old_text;
        if (at != std::string::npos) s.replace(at, old_text.size(), new_text);
    }
    const fs::path out = test::scratch_dir(scratch) / from.filename();
    std::ofstream(out) << s;
    return out;
}

/// The number of distinct values of `v`, values within `tolerance` of the smallest of their
/// group counted once (sorted, greedy).
std::size_t distinct_within(std::vector<double> v, double tolerance) {
    std::sort(v.begin(), v.end());
    std::size_t groups = 0;
    double start = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (i == 0 || v[i] - start > tolerance) {
            ++groups;
            start = v[i];
        }
    return groups;
}

/// Checks the invariants every plan keeps, whatever the case.
void expect_consistent(const StepPlan& plan) {
    ASSERT_EQ(plan.step_mesh.size(), plan.steps.size());
    ASSERT_EQ(plan.mesh_step.size(), plan.mesh_uses.size());
    std::int64_t uses = 0;
    for (std::size_t m = 0; m < plan.mesh_step.size(); ++m) {
        // A mesh is built at its first step, and serves exactly the steps placed as that one.
        const auto rep = static_cast<std::size_t>(plan.mesh_step[m]);
        EXPECT_EQ(plan.step_mesh[rep], static_cast<std::int64_t>(m));
        for (std::size_t n = 0; n < rep; ++n)
            EXPECT_NE(plan.step_mesh[n], static_cast<std::int64_t>(m));
        uses += plan.mesh_uses[m];
    }
    EXPECT_EQ(uses, static_cast<std::int64_t>(plan.steps.size()));
    for (std::size_t a = 0; a < plan.steps.size(); ++a) {
        const StepPlacement& rep = plan.steps[static_cast<std::size_t>(
            plan.mesh_step[static_cast<std::size_t>(plan.step_mesh[a])])];
        EXPECT_TRUE(plan.steps[a].same_position(rep)) << "step " << a;
    }
    const std::size_t n = plan.steps.size();
    ASSERT_EQ(plan.pair_operator.size(), plan.periodic ? n : n - 1);
    for (std::size_t i = 0; i < plan.pair_operator.size(); ++i) {
        const std::int64_t from = plan.step_mesh[i], to = plan.step_mesh[(i + 1) % n];
        const std::int64_t k = plan.pair_operator[i];
        if (from == to) {
            EXPECT_EQ(k, -1) << "pair " << i << " maps a mesh to itself: no operator";
        } else {
            ASSERT_GE(k, 0);
            EXPECT_EQ(plan.operators[static_cast<std::size_t>(k)].from_mesh, from);
            EXPECT_EQ(plan.operators[static_cast<std::size_t>(k)].to_mesh, to);
        }
    }
}

} // namespace

TEST(StepPlan, Schedule1SharesTheHeldDeflections) {
    // RM-1, schedule 1, 360 steps a revolution, 3 revolutions: one period of 360 steps.
    const Case c = load_case(test::test_data_dir() / "casefile/rm1_schedule1.toml");
    const StepPlan plan = make_step_plan(c);
    expect_consistent(plan);
    EXPECT_TRUE(plan.periodic);
    ASSERT_EQ(plan.steps.size(), 360u);
    EXPECT_EQ(plan.run_steps, 1080);
    // Independently: the distinct deflections of the motion at t_n = n dt (to 1e-9 deg).
    std::vector<double> deflections;
    std::set<double> bitwise;
    for (int n = 0; n < 360; ++n) {
        deflections.push_back(c.motion.canards->motion.deflection_deg(n * *c.time.dt_s));
        bitwise.insert(deflections.back() + 0.0);
    }
    EXPECT_EQ(plan.mesh_step.size(), distinct_within(deflections, position_tolerance_deg));
    // The holds at +-15 make most steps identity steps: far fewer meshes than steps; the
    // reversal reaches the first ramp's angles to a few ulps, so they share its meshes.
    EXPECT_EQ(plan.mesh_step.size(), 22u);
    EXPECT_EQ(bitwise.size(), 49u);
    // The base serves the most steps: the +15 hold (steps 0..55 and 256..359).
    EXPECT_EQ(*plan.steps[static_cast<std::size_t>(
                              plan.mesh_step[static_cast<std::size_t>(plan.base_mesh)])]
                   .canard_deg,
              15.0);
    // The wrap-around pair (359 -> 0) lies in the +15 hold: identity.
    EXPECT_EQ(plan.pair_operator.back(), -1);
}

TEST(StepPlan, SteadyAndRollOnlyCasesHaveOneMesh) {
    const StepPlan steady = make_step_plan(load_case(source_dir() / "cases/quickstart/case.toml"));
    expect_consistent(steady);
    EXPECT_EQ(steady.steps.size(), 1u);
    EXPECT_EQ(steady.mesh_step.size(), 1u);
    EXPECT_EQ(steady.motion_period_steps, 0); // nothing moves
    EXPECT_TRUE(steady.operators.empty());
    EXPECT_TRUE(steady.pair_operator.empty());

    // Fixed canards on a rolling body: nothing moves in the body frame.
    const fs::path fixed = edited_case(
        source_dir() / "cases/rm1-dither/case.toml", "step_plan_fixed",
        {{"events = [                             # schedule 1; starts (periodically) at +15\n"
          "  { roll_deg = 55.0, command_deg = -15.0 },\n"
          "  { roll_deg = 190.0, command_deg = 15.0 },\n"
          "  { roll_deg = 200.0, command_deg = -15.0 },\n"
          "  { roll_deg = 235.0, command_deg = 15.0 },\n]\n",
          "fixed_deg = 5.0\n"}});
    const StepPlan rolling = make_step_plan(load_case(fixed));
    expect_consistent(rolling);
    EXPECT_EQ(rolling.steps.size(), 1u);
    EXPECT_TRUE(rolling.periodic);
    EXPECT_EQ(rolling.mesh_step.size(), 1u);
    EXPECT_EQ(rolling.pair_operator, std::vector<std::int64_t>{-1});
    EXPECT_EQ(rolling.motion_period_steps, 360); // one mesh, but a revolution of 360 steps
}

TEST(StepPlan, ARunShorterThanThePeriodIsPlannedStepByStep) {
    const fs::path shortrun = edited_case(source_dir() / "cases/rm1-dither/case.toml",
                                          "step_plan_short", {{"revolutions = 3", "steps = 60"}});
    const StepPlan plan = make_step_plan(load_case(shortrun));
    expect_consistent(plan);
    EXPECT_FALSE(plan.periodic);
    EXPECT_EQ(plan.motion_period_steps, 360); // the motion's, not the run's
    EXPECT_EQ(plan.steps.size(), 61u);        // steps 0..60
    EXPECT_EQ(plan.pair_operator.size(), 60u);
}

TEST(StepPlan, RelativePitchingGivesAMeshPerDistinctAngle) {
    const Case c = load_case(source_dir() / "cases/agard-ct5/case.toml");
    const StepPlan plan = make_step_plan(c);
    expect_consistent(plan);
    EXPECT_TRUE(plan.periodic);
    EXPECT_EQ(plan.motion_period_steps, 72);
    ASSERT_EQ(plan.steps.size(), 72u);
    std::vector<double> angles;
    for (int n = 0; n < 72; ++n) {
        ASSERT_TRUE(plan.steps[static_cast<std::size_t>(n)].pitch_deg);
        EXPECT_FALSE(plan.steps[static_cast<std::size_t>(n)].canard_deg);
        angles.push_back(c.motion.pitching->motion.alpha_deg(n * *c.time.dt_s));
    }
    EXPECT_EQ(plan.mesh_step.size(), distinct_within(angles, position_tolerance_deg));
    // alpha(t) = alpha_0 + alpha_1 sin(omega t): the steps of the up and down strokes at one
    // angle (n and 36 - n, 36 + n and 72 - n) share a mesh: alpha_0 + alpha_1 {0,
    // +-sin(2 pi k / 72), k = 1..18}, 37 meshes.
    EXPECT_EQ(plan.mesh_step.size(), 37u);
    EXPECT_NEAR(*plan.steps[18].pitch_deg, 0.016 + 2.51, 1e-9); // a quarter period
}

TEST(StepPlan, TheMakeFragmentNamesMeshesPairsAndOperators) {
    const Case c = load_case(test::test_data_dir() / "casefile/rm1_schedule1.toml");
    const StepPlan plan = make_step_plan(c);
    const fs::path dir = test::scratch_dir("step_plan_fragment");
    write_step_makefile(dir / "steps.mk", plan, c.info.file);
    write_plan_summary(dir / "plan.txt", plan);
    const std::string mk = slurp(dir / "steps.mk");
    EXPECT_THAT(mk, HasSubstr("PLAN_STEPS := 360\n"));
    EXPECT_THAT(mk, HasSubstr("PLAN_PERIODIC := yes\n"));
    EXPECT_THAT(mk, HasSubstr("PLAN_PERIOD_STEPS := 360\n"));
    EXPECT_THAT(mk, HasSubstr(fmt::format("PLAN_UNIQUE_MESHES := {}\n", plan.mesh_step.size())));
    EXPECT_THAT(mk, HasSubstr("PLAN_MESH_STEP.step_0000 := 0\n"));
    EXPECT_THAT(mk, HasSubstr("PLAN_BASE := step_0000\n"));
    const std::string op = operator_stem(plan, 0);
    EXPECT_THAT(mk, HasSubstr("PLAN_OPERATOR_FROM." + op + " := "));
    EXPECT_THAT(slurp(dir / "plan.txt"), HasSubstr("unique meshes  "));
}

TEST(RelativePitching, TurnsTheAirfoilAboutThePitchPointIn2D) {
    test::FpeTrapsOff traps; // check_surface runs CGAL's filters
    // A pitch point off the chord line (y = 0.1) shows the 2D (x, y) / 3D (x, 0, y) trap.
    const fs::path file =
        edited_case(source_dir() / "cases/agard-ct5/case.toml", "relative_pitching",
                    {{"pitch_point = [0.25, 0.0]", "pitch_point = [0.25, 0.1]"}});
    const Case c = load_case(file);
    const std::int64_t step = 18; // alpha = 0.016 + 2.51 deg, nose up
    const CaseSurface<2> placed = assemble_case_surface<2>(c, step);
    const double alpha = c.motion.pitching->motion.alpha_deg(step_time(c, step));
    EXPECT_NEAR(alpha, 2.526, 1e-9);
    EXPECT_EQ(placed.pitch_deg, alpha);
    const Polyline given = build_surface_2d(std::get<ShapeRecipe>(c.geometry.parts[0].source));
    ASSERT_EQ(given.vertex_count(), placed.surface.vertex_count());
    // Nose up is a clockwise turn of the (x, y) plane about (0.25, 0.1).
    const double a = alpha * std::numbers::pi / 180.0;
    for (std::size_t v = 0; v < given.vertex_count(); ++v) {
        const Vec2 d = given.vertices[v] - Vec2(0.25, 0.1);
        const Vec2 want(0.25 + std::cos(a) * d.x() + std::sin(a) * d.y(),
                        0.1 - std::sin(a) * d.x() + std::cos(a) * d.y());
        EXPECT_NEAR((placed.surface.vertices[v] - want).norm(), 0.0, 1e-14) << "vertex " << v;
    }
    // The trailing edge (the vertex furthest aft) goes down, the leading edge up.
    std::size_t te = 0, le = 0;
    for (std::size_t v = 0; v < given.vertex_count(); ++v) {
        if (given.vertices[v].x() > given.vertices[te].x()) te = v;
        if (given.vertices[v].x() < given.vertices[le].x()) le = v;
    }
    EXPECT_LT(placed.surface.vertices[te].y(), given.vertices[te].y());
    EXPECT_GT(placed.surface.vertices[le].y(), given.vertices[le].y());
    // The area is unchanged by a rigid turn.
    EXPECT_NEAR(enclosed_volume(placed.surface), enclosed_volume(given), 1e-12);
}
