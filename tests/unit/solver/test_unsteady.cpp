// Verification of the dual-time solver: the BDF formulas, the geometric conservation law of
// rigidly moving domains (uniform flow stays uniform to round-off while the mesh rolls or
// pitches), temporal order on a convected isentropic vortex, restarts.
#include "common/cli/program.hpp"
#include "common/core/error.hpp"
#include "mesher/build_mesh.hpp"
#include "solver/loads/loads.hpp"
#include "solver/mesh/flow_levels.hpp"
#include "solver/motion/face_motion.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/unsteady/bdf.hpp"
#include "solver/unsteady/case_motion.hpp"
#include "solver/unsteady/unsteady_solver.hpp"
#include "tests/support/fpe.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <iostream>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <sstream>

namespace cartwheel {
namespace {

using test::csv_columns;
using test::solver_case;

test::ValidationTable& table() {
    static test::ValidationTable rows("test_unsteady");
    return rows;
}

TEST(Bdf, VariableStepBdf2IsExactForQuadraticsAndBdf1ForLines) {
    auto f = [](double t) { return 3.0 - 2.0 * t + 0.7 * t * t; };
    auto df = [](double t) { return -2.0 + 1.4 * t; };
    for (double r : {0.5, 1.0, 2.0}) {
        const double t0 = 0.3, dt_prev = 0.2, dt = r * dt_prev;
        const double t1 = t0 + dt_prev, t2 = t1 + dt;
        const BdfCoefficients c = bdf_coefficients(2, dt, dt_prev);
        EXPECT_NEAR(c.a0 * f(t2) + c.a1 * f(t1) + c.a2 * f(t0), df(t2), 1e-12) << r;
        EXPECT_NEAR(c.a0 + c.a1 + c.a2, 0.0, 1e-12);
    }
    const BdfCoefficients e = bdf_coefficients(2, 0.1, 0.0); // no earlier level: BDF1
    EXPECT_DOUBLE_EQ(e.a0, 10.0);
    EXPECT_DOUBLE_EQ(e.a1, -10.0);
    EXPECT_EQ(e.a2, 0.0);
}

/// A body-less box refined in a region (refinement jumps), moving per `motion` (TOML).
template <int Dim>
Case moving_box_case(const std::string& name, const std::string& motion, const std::string& time) {
    return solver_case("unsteady_" + name, test::refined_box_text<Dim>(name, Dim == 3 ? 0.7 : 0.6,
                                                                       true, motion + time));
}

template <int Dim> CartesianMesh<Dim> body_less_mesh(const Case& c) {
    MeshOptions options;
    options.multigrid_levels = 4;
    MeshSummary summary;
    CartesianMesh<Dim> mesh = build_cut_cell_mesh<Dim>(c, Surface<Dim>{}, options, summary);
    mesh.case_name = c.info.name;
    return mesh;
}

const std::string roll_motion = R"(
[motion.roll]
frequency_hz = 400.0
)";
const std::string pitch_motion = R"(
[motion.pitching]
mean_deg = 5.0
amplitude_deg = 20.0
reduced_frequency = 0.5
pitch_point = [0.3, -0.2]
)";

/// Every level of a rolling (3D) or pitching (2D) box sweeps no net volume per cell, and a
/// fine face's rate is the exact omega x (x - p) . A at its centroid.
template <int Dim> void expect_swept_volumes_balance(const Case& c) {
    const CartesianMesh<Dim> mesh = body_less_mesh<Dim>(c);
    const auto levels = make_flow_levels(mesh, 0, 0.0);
    ASSERT_GE(levels.size(), 3u);
    const CaseMotion<Dim> motion(c, mesh.components);
    const MotionState<Dim> state = motion.at(1.3);
    ASSERT_FALSE(state.domain.at_rest());
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const FaceMotion<Dim> fm = face_motion_of(levels[k], state.domain);
        EXPECT_LT(worst_swept_volume_balance(levels[k], fm), 1e-13) << "level " << k;
    }
    double worst = 0.0, scale = 0.0;
    const FaceMotion<Dim> fm = face_motion_of(levels[0], state.domain);
    for (std::size_t f = 0; f < levels[0].face_count(); ++f) {
        const double exact =
            state.domain.velocity(levels[0].face_centroid[f]).dot(levels[0].face_area[f]);
        worst = std::max(worst, std::abs(fm.face[f] - exact));
        scale = std::max(scale, std::abs(exact));
    }
    EXPECT_LT(worst, 1e-14 * scale);
}

TEST(FaceMotion, RollingBoxSweepsNoNetVolumeOnAnyLevel) {
    expect_swept_volumes_balance<3>(moving_box_case<3>(
        "gcl-roll", roll_motion,
        "[time]\nmode = \"unsteady\"\nsteps_per_revolution = 36\nrevolutions = 1\n"));
}
TEST(FaceMotion, PitchingBoxSweepsNoNetVolumeOnAnyLevel) {
    expect_swept_volumes_balance<2>(moving_box_case<2>(
        "gcl-pitch", pitch_motion,
        "[time]\nmode = \"unsteady\"\nsteps_per_cycle = 36\noscillations = 1\n"));
}

/// Uniform flow in a box that rolls (3D) or pitches (2D) through 36 steps of a large angle stays
/// the freestream in the inertial frame to round-off.
template <int Dim> void expect_uniform_flow_kept(const Case& c, const std::string& what) {
    const CartesianMesh<Dim> mesh = body_less_mesh<Dim>(c);
    std::vector<Conserved<Dim>> q;
    UnsteadyOptions<Dim> options;
    const UnsteadyReport report = solve_unsteady<Dim>(c, mesh, options, &q);
    ASSERT_EQ(report.steps, 36);
    const Gas gas{c.freestream.gamma};
    const Conserved<Dim> free = gas.conserved<Dim>(freestream_state<Dim>(
        gas, c.freestream.mach, c.freestream.direction(Dim).template head<Dim>()));
    double worst = 0.0;
    for (const auto& cell : q) worst = std::max(worst, (cell - free).cwiseAbs().maxCoeff());
    EXPECT_TRUE(
        table().record(c.info.name, what + ": max |Q - Q_inf| after 36 steps", 0.0, worst, 1e-12))
        << worst;
}

TEST(DualTime, UniformFlowStaysUniformInARollingDomain) {
    // 10 deg of roll a step at 400 Hz (the faces move at up to 0.5 a_inf).
    expect_uniform_flow_kept<3>(
        moving_box_case<3>("uniform-roll", roll_motion,
                           "[time]\nmode = \"unsteady\"\nscheme = \"bdf2\"\nsteps_per_revolution = "
                           "36\nrevolutions = 1\ninner_cycles = 20\n"),
        "rolling 10 deg a step, BDF2");
}
TEST(DualTime, UniformFlowStaysUniformInAPitchingDomain) {
    expect_uniform_flow_kept<2>(
        moving_box_case<2>("uniform-pitch", pitch_motion,
                           "[time]\nmode = \"unsteady\"\nscheme = \"bdf2\"\nsteps_per_cycle = "
                           "36\noscillations = 1\ninner_cycles = 20\n"),
        "pitching 20 deg, BDF2");
}

/// The isentropic vortex (exact solution of the Euler equations: convected unchanged by the
/// freestream): tangential speed (eps / 2 pi) r exp((1 - r^2) / 2) about `centre`, a^2 =
/// 1 - (gamma - 1) (eps / 2 pi)^2 exp(1 - r^2) / 2, isentropic (p = rho^gamma / gamma), in the
/// solver's units (rho_inf = 1, a_inf = 1).
Conserved<2> vortex_state(const Vec2& x, const Vec2& centre, const Vec2& u_inf, double eps) {
    const double gamma = 1.4;
    const Vec2 d = x - centre;
    const double r2 = d.squaredNorm();
    const double k = eps / (2.0 * std::numbers::pi);
    const double a2 = 1.0 - 0.5 * (gamma - 1.0) * k * k * std::exp(1.0 - r2);
    Primitive<2> w;
    w.rho = std::pow(a2, 1.0 / (gamma - 1.0));
    w.p = w.rho * a2 / gamma;
    w.u = u_inf + k * std::exp(0.5 * (1.0 - r2)) * Vec2(-d.y(), d.x());
    return Gas{gamma}.conserved<2>(w);
}

/// The vortex convected at M 0.5 for 2 time units (one core radius) across a refinement jump
/// (levels 6 and 7), `steps` steps of `scheme`, second order in space without a limiter.
std::vector<Conserved<2>> convected_vortex(const std::string& scheme, int steps) {
    const double mach = 0.5;
    const double duration_nd = 2.0 * mach; // t V_inf / L_ref with L_ref = 1: 2 a_inf-units
    const std::string name = "vortex-" + scheme + "-" + std::to_string(steps);
    const Case c = solver_case("unsteady_" + name, R"(
[case]
name = ")" + name + R"("
dimension = 2
[geometry]
max_level = 7
[[geometry.part]]
shape = "circle"
radius = 0.1
[domain]
lo = [-6.0, -6.0]
hi = [6.0, 6.0]
root_cells = [1, 1]
base_level = 6
[[refine]]
kind = "box"
lo = [0.4, -2.5]
hi = [3.0, 2.5]
level = 7
[freestream]
mach = 0.5
alpha_deg = 10.0
[reference]
length = 1.0
moment_centre = [0.0, 0.0]
[solver]
limiter = "none"
[time]
mode = "unsteady"
scheme = ")" + scheme + R"("
dt_nd = )" + std::to_string(duration_nd / steps) + R"(
steps = )" + std::to_string(steps) + R"(
inner_cycles = 400
inner_residual_drop = 9.0
)");
    const CartesianMesh<2> mesh = body_less_mesh<2>(c);
    UnsteadyOptions<2> options;
    options.initial_state = [&](const Vec2& x) {
        const double alpha = 10.0 * std::numbers::pi / 180.0;
        return vortex_state(x, Vec2::Zero(), mach * Vec2(std::cos(alpha), std::sin(alpha)), 5.0);
    };
    std::vector<Conserved<2>> q;
    const UnsteadyReport report = solve_unsteady<2>(c, mesh, options, &q);
    EXPECT_EQ(report.steps, steps);
    for (const auto& s : report.step_reports)
        EXPECT_TRUE(s.converged) << name << " step " << s.step;
    return q;
}

/// L2 distance between two solutions on one mesh, density only, cell-count weighted.
double density_distance(const std::vector<Conserved<2>>& a, const std::vector<Conserved<2>>& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i][0] - b[i][0]) * (a[i][0] - b[i][0]);
    return std::sqrt(sum / static_cast<double>(a.size()));
}

/// Temporal order on a fixed mesh: the solutions with 8, 16, 32 and 64 steps; the differences
/// of successive ones fall by 2^p (the spatial error is the same in all and cancels).
void expect_temporal_order(const std::string& scheme, double expected, double tolerance) {
    std::vector<std::vector<Conserved<2>>> q;
    for (int steps : {8, 16, 32, 64}) q.push_back(convected_vortex(scheme, steps));
    const double e1 = density_distance(q[0], q[1]), e2 = density_distance(q[1], q[2]),
                 e3 = density_distance(q[2], q[3]);
    const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
    std::cout << scheme << ": differences " << e1 << " " << e2 << " " << e3 << ", orders " << p1
              << " " << p2 << "\n";
    EXPECT_TRUE(table().record("isentropic vortex " + scheme,
                               "observed order, 16/32 -> 32/64 steps", expected, p2, tolerance))
        << p1 << " " << p2;
    table().record("isentropic vortex " + scheme, "observed order, 8/16 -> 16/32 steps", expected,
                   p1, 1e9);
}

/// The circle of the pitching tests and its mesh (wall cells of 1/32 of its diameter).
const std::string circle_geometry = R"(
[geometry]
max_level = 10
[[geometry.part]]
shape = "circle"
radius = 0.5
segments = 1024
[domain]
lo = [-16.0, -16.0]
hi = [16.0, 16.0]
root_cells = [1, 1]
base_level = 4
[[refine]]
kind = "box"
lo = [-1.0, -1.0]
hi = [1.0, 1.0]
level = 8
)";

/// A circle (radius 0.5, wall cells of 1/32) at M 0.3 in a 32-wide square, the whole domain
/// pitching about the circle's centre by 10 deg at k = 0.5: the flow about a body turning about its
/// own axis of symmetry is the steady one, whatever the rate, if the moving faces are right.
Case pitching_circle_case(const std::string& name, const std::string& time) {
    return solver_case("unsteady_" + name, R"(
[case]
name = ")" + name + R"("
dimension = 2
)" + circle_geometry + R"([freestream]
mach = 0.3
alpha_deg = 5.0
temperature_k = 288.15
[reference]
length = 1.0
length_m = 1.0
moment_centre = [0.0, 0.0]
[motion.pitching]
amplitude_deg = 10.0
reduced_frequency = 0.5
pitch_point = [0.0, 0.0]
[time]
mode = "unsteady"
)" + time);
}

TEST(DualTime, ResumingFromARestartReproducesTheUninterruptedRunBitwise) {
    const Case c = pitching_circle_case("circle-restart",
                                        "steps_per_cycle = 36\nsteps = 6\ninner_cycles = 15\n");
    const CartesianMesh<2> mesh = test::mesh_of<2>(c);
    const auto folder = test::scratch_dir("unsteady_restart");
    UnsteadyOptions<2> whole;
    whole.output_folder = folder / "whole";
    std::vector<Conserved<2>> q_whole, q_resumed;
    solve_unsteady<2>(c, mesh, whole, &q_whole);

    UnsteadyOptions<2> first = whole;
    first.output_folder = folder / "split";
    first.max_steps = 3;
    solve_unsteady<2>(c, mesh, first, nullptr);
    UnsteadyOptions<2> second = first;
    second.max_steps = -1;
    second.restart_from = folder / "split" / "restart.cwr";
    const UnsteadyReport resumed = solve_unsteady<2>(c, mesh, second, &q_resumed);
    EXPECT_EQ(resumed.steps, 6);
    EXPECT_EQ(resumed.step_reports.size(), 3u);
    ASSERT_EQ(q_whole.size(), q_resumed.size());
    for (std::size_t i = 0; i < q_whole.size(); ++i) ASSERT_EQ(q_whole[i], q_resumed[i]) << i;
    auto read = [](const std::filesystem::path& p) {
        std::ifstream in(p);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(read(folder / "whole" / "forces.csv"), read(folder / "split" / "forces.csv"));
    EXPECT_EQ(read(folder / "whole" / "history.csv"), read(folder / "split" / "history.csv"));
    // Another mesh's restart is refused.
    UnsteadyOptions<2> wrong = second;
    wrong.mesh_id = 42;
    EXPECT_THROW(solve_unsteady<2>(c, mesh, wrong, nullptr), InputError);
}

/// A dual-time run that blows up (the pitching circle at a pseudo-time CFL of 60, no positivity
/// floor) stops in one line naming the step, the inner cycle, what failed and the cell, and keeps
/// the last finished step's restart.
TEST(DualTime, ADivergingStepStopsNamingStepCycleAndCellAfterSavingTheLastGoodStep) {
    const test::FpeTrapsOff traps_off; // the run is meant to overflow
    Case c = pitching_circle_case("circle-diverge",
                                  "steps_per_cycle = 36\nsteps = 3\ninner_cycles = 300\n"
                                  "inner_residual_drop = 12.0\n[solver]\ncfl = 60.0\n"
                                  "positivity_floor = 0.0\n");
    const CartesianMesh<2> mesh = test::mesh_of<2>(c);
    UnsteadyOptions<2> options;
    options.output_folder = test::scratch_dir("unsteady_diverge");
    std::string message;
    tbb::task_arena one_thread(1); // the traps are per thread (as the steady divergence test)
    one_thread.execute([&] {
        try {
            solve_unsteady<2>(c, mesh, options, nullptr);
            ADD_FAILURE() << "a CFL of 60 must diverge";
        } catch (const NumericalFailure& e) {
            message = e.what();
        }
    });
    EXPECT_THAT(message, testing::ContainsRegex(
                             "step [0-9]+, inner cycle [0-9]+: (non-finite solution|residual "
                             "overflow) in cell [0-9]+ at \\(.*; the state after step [0-9]+ is "
                             "in .*restart.cwr"));
    EXPECT_TRUE(std::filesystem::exists(options.output_folder / "restart.cwr"));
    std::cout << "diverging dual-time run: " << message << "\n";
}

/// time.inner_loads_window ends a step once its loads have settled. From the freestream the
/// first steps are a strong transient (the loads move by about 0.1 a step): every step must end
/// by the window, in fewer inner cycles than the residual drop needs, with loads close to those
/// of the run converged by the drop alone. Measured: 16.2 cycles a step against 66.7, loads
/// within 0.0018 (the difference grows by about 4e-4 a step: what the window leaves of a slowly
/// decaying error is carried on by BDF2).
TEST(DualTime, InnerLoadsWindowEndsEachStepOnceItsLoadsSettle) {
    const std::string steps = "steps_per_cycle = 36\nsteps = 6\ninner_cycles = 300\n"
                              "inner_residual_drop = 6.0\n";
    const Case deep = pitching_circle_case("circle-deep", steps);
    const Case settled = pitching_circle_case(
        "circle-settled", steps + "inner_loads_window = 4\ninner_loads_tolerance = 1e-4\n");
    const CartesianMesh<2> mesh = test::mesh_of<2>(deep);
    const UnsteadyReport d = solve_unsteady<2>(deep, mesh, UnsteadyOptions<2>{}, nullptr);
    const UnsteadyReport s = solve_unsteady<2>(settled, mesh, UnsteadyOptions<2>{}, nullptr);
    ASSERT_EQ(d.coefficients.size(), 6u);
    ASSERT_EQ(s.coefficients.size(), 6u);
    int deep_cycles = 0, settled_cycles = 0;
    double worst = 0.0, moved = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_FALSE(d.step_reports[k].loads_settled) << k;
        EXPECT_TRUE(d.step_reports[k].converged) << k;
        EXPECT_TRUE(s.step_reports[k].loads_settled) << k;
        EXPECT_GE(s.step_reports[k].inner_cycles, 4) << k;
        deep_cycles += d.step_reports[k].inner_cycles;
        settled_cycles += s.step_reports[k].inner_cycles;
        for (std::size_t j = 0; j < d.coefficients[k].size(); ++j) {
            worst = std::max(worst, std::abs(s.coefficients[k][j] - d.coefficients[k][j]));
            if (k > 0)
                moved = std::max(moved, std::abs(d.coefficients[k][j] - d.coefficients[k - 1][j]));
        }
    }
    EXPECT_LT(settled_cycles, deep_cycles / 2);
    EXPECT_TRUE(table().record(settled.info.name,
                               "max |C - C of the 6-order run|, 6 steps from the freestream, "
                               "window 4 cycles within 1e-4",
                               0.0, worst, 4e-3))
        << worst << " (the loads move by up to " << moved << " a step; " << settled_cycles
        << " inner cycles against " << deep_cycles << ")";
}

/// The steady circle of pitching_circle_case at incidence `alpha_deg`.
Case steady_circle_case(double alpha_deg) {
    return test::solver_case("unsteady_circle-steady", R"(
[case]
name = "circle-pitching"
dimension = 2
)" + circle_geometry + R"([freestream]
mach = 0.3
alpha_deg = )" + std::to_string(alpha_deg) + R"(
[reference]
length = 1.0
moment_centre = [0.0, 0.0]
[time]
cycles = 400
residual_drop = 8.0
)");
}

TEST(DualTime, ACirclePitchingAboutItsCentreKeepsItsSteadyLoads) {
    // Half a cycle of 10 deg at k = 0.5 in 12 steps, from the steady flow at 5 deg. In the
    // inertial frame the exact flow stays the steady one; the discrete one follows the steady
    // solutions of the mesh turned to the same incidence (the Cartesian mesh's own spurious
    // loads depend on how the flow meets it). Measured: 0.049 with 12 steps, 0.040 with 24;
    // without the moving faces 0.62 (the turning freestream's added-mass forces). What remains
    // does not fall like BDF2's error: it is the lag of the wake of entropy error the coarse
    // wall (cells of 1/32 diameter) sheds (steady CD 0.035 where the exact one is 0), which
    // the flow must carry away as the incidence turns.
    const Case c =
        pitching_circle_case("circle-pitching", "steps_per_cycle = 24\noscillations = 0.5\n"
                                                "inner_cycles = 100\ninner_residual_drop = 5.0\n");
    const CartesianMesh<2> mesh = test::mesh_of<2>(c);
    const auto folder = test::scratch_dir("unsteady_circle");
    SteadyOptions s;
    s.output_folder = folder / "steady";
    solve_steady<2>(steady_circle_case(5.0), mesh, s, nullptr);
    UnsteadyOptions<2> u;
    u.output_folder = folder / "pitching";
    u.restart_from = folder / "steady" / "restart.cwr";
    const UnsteadyReport ur = solve_unsteady<2>(c, mesh, u, nullptr);
    ASSERT_EQ(ur.coefficients.size(), 12u);
    double worst = 0.0, spread = 0.0;
    for (std::size_t step : {4u, 8u, 12u}) {
        const double alpha =
            5.0 + 10.0 * std::sin(std::numbers::pi * static_cast<double>(step) / 12.0);
        const SteadyReport sr =
            solve_steady<2>(steady_circle_case(alpha), mesh, SteadyOptions{}, nullptr);
        const auto& row = ur.coefficients[step - 1];
        for (std::size_t k : {3u, 4u}) { // CL, CD: wind axes, the inertial frame
            worst = std::max(worst, std::abs(row[k] - sr.coefficients[k]));
            spread = std::max(spread, std::abs(row[k] - ur.coefficients[0][k]));
        }
    }
    EXPECT_TRUE(table().record(c.info.name,
                               "max |CL, CD - steady at the same incidence|, k 0.5, 10 deg", 0.0,
                               worst, 0.06))
        << worst << " (the loads themselves move by " << spread << ")";
}

/// A body of revolution (hemisphere nose, diameter 1, length 4, 32 facets round) at M 1.6 and
/// incidence `alpha_deg`, in a domain whose cells and box map onto themselves under a quarter
/// turn about the body's axis (as does the body). `more` is appended: a motion and a [time]
/// table.
Case body_of_revolution_case(const std::string& name, double alpha_deg, const std::string& more) {
    return solver_case("unsteady_" + name, R"(
[case]
name = "body-of-revolution"
dimension = 3
[geometry]
max_level = 5
[[geometry.part]]
shape = "body_of_revolution"
nose = "cone"
half_angle = 20.0
nose_tip = [0.0, 0.0, 0.0]
diameter = 1.0
length = 4.0
azimuthal_segments = 32
axial_spacing = 0.25
[domain]
lo = [-4.0, -4.0, -4.0]
hi = [8.0, 4.0, 4.0]
root_cells = [3, 2, 2]
base_level = 2
[freestream]
mach = 1.6
alpha_deg = )" + std::to_string(alpha_deg) + R"(
temperature_k = 288.15
[reference]
length = 1.0
length_m = 0.1
area = 0.7853981633974483
moment_centre = [2.0, 0.0, 0.0]
)" + more);
}

/// body_of_revolution_case's steady flow at `alpha_deg` (7 orders) and its loads, and the loads
/// of the same body rolling from it at `hz`, `per_revolution` steps a revolution, for a quarter
/// revolution (BDF2, 4 orders a step): per step in the non-rolling frame and in the rolling
/// body axes (forces.csv's rolling_* columns).
struct RollingBody {
    std::filesystem::path restart;
    std::vector<double> steady;
};
struct RollingLoads {
    std::vector<std::vector<double>> non_rolling, body;
};
RollingBody steady_body(const CartesianMesh<3>& mesh, double alpha_deg) {
    const std::string name = "bor-steady-" + std::to_string(static_cast<int>(alpha_deg));
    const Case c =
        body_of_revolution_case(name, alpha_deg, "[time]\ncycles = 600\nresidual_drop = 7.0\n");
    SteadyOptions s;
    s.output_folder = test::scratch_dir("unsteady_" + name + "-run");
    const SteadyReport r = solve_steady<3>(c, mesh, s, nullptr);
    EXPECT_TRUE(r.converged) << name;
    return {s.output_folder / "restart.cwr", r.coefficients};
}
RollingLoads rolling_loads(const CartesianMesh<3>& mesh, double alpha_deg, const RollingBody& start,
                           double hz, int per_revolution) {
    const std::string name = "bor-" + std::to_string(static_cast<int>(alpha_deg)) + "-" +
                             std::to_string(static_cast<int>(hz)) + "-" +
                             std::to_string(per_revolution);
    const int steps = per_revolution / 4;
    const Case c = body_of_revolution_case(
        name, alpha_deg,
        "[motion.roll]\nfrequency_hz = " + std::to_string(hz) +
            "\n[time]\nmode = \"unsteady\"\nsteps_per_revolution = " +
            std::to_string(per_revolution) + "\nsteps = " + std::to_string(steps) +
            "\ninner_cycles = 100\ninner_residual_drop = 4.0\n");
    UnsteadyOptions<3> u;
    u.restart_from = start.restart;
    u.output_folder = test::scratch_dir("unsteady_" + name + "-run");
    const UnsteadyReport r = solve_unsteady<3>(c, mesh, u, nullptr);
    EXPECT_EQ(r.coefficients.size(), static_cast<std::size_t>(steps)) << name;
    std::vector<std::string> body_columns;
    for (const auto& n : load_coefficient_names(3)) body_columns.push_back("rolling_" + n);
    return {r.coefficients, csv_columns(u.output_folder / "forces.csv", body_columns)};
}

TEST(DualTime, ABodyOfRevolutionRollingAboutItsAxisKeepsItsSteadyFlow) {
    // From the steady flow, a quarter revolution. The exact flow is the steady one in the
    // non-rolling frame whatever the rate (the body turns within itself).
    const CartesianMesh<3> mesh = test::mesh_of<3>(body_of_revolution_case("bor-mesh", 0.0, ""), 4);

    // At alpha 0 the flow is steady in the body frame too: only the faceted wall's normal
    // speeds change (omega s on a facet, s from its middle). At 10 Hz, from the second step on
    // (the first starts the roll impulsively: CA moves by 2e-4), every coefficient stays the
    // steady one: measured 1.1e-5 (CA, step 2; 1.7e-6 from step 4 on; Cn 1.3e-6). At 100 Hz CA
    // moves by 2.7e-4: the facets' speeds, squared.
    const RollingBody axial = steady_body(mesh, 0.0);
    const RollingLoads kept = rolling_loads(mesh, 0.0, axial, 10.0, 36);
    double axial_change = 0.0;
    for (std::size_t step = 2; step <= kept.body.size(); ++step)
        for (std::size_t k : {0u, 1u, 2u, 4u, 5u})
            axial_change =
                std::max(axial_change, std::abs(kept.body[step - 1][k] - axial.steady[k]));
    EXPECT_TRUE(table().record("body of revolution rolling, alpha 0, 10 Hz",
                               "max |C - steady C| in the body axes, steps 2 to 9", 0.0,
                               axial_change, 2e-5))
        << axial_change;

    // At alpha 5 the flow turns through the mesh at the roll rate, which BDF2 follows with
    // its error. Against the same roll at a tenth of the rate (the quasi-steady limit of the
    // same discrete problem: orientations, cells, walls), at 100 Hz with 10, 5 and 2.5 deg a
    // step, over the second half of the quarter turn (past the start), the largest difference
    // D of the side force and of the yawing moment (the largest) falls as a + b dphi^2:
    // measured CY 0.00477, 0.00214, 0.00152 and Cn 0.00437, 0.00223, 0.00173, so
    // (D10 - D5) / (D5 - D2.5) = 4.2 and 4.3 (2 would be first order); a, about 0.0012 (CY)
    // and 0.0016 (Cn), depends on the rate and not on the step (the moving faces' upwinding).
    const RollingBody inclined = steady_body(mesh, 5.0);
    const RollingLoads slow = rolling_loads(mesh, 5.0, inclined, 10.0, 36);
    const std::vector<std::size_t> checked{2, 5}; // CY, Cn
    auto dynamic_difference = [&](int per_revolution) {
        const RollingLoads fast = rolling_loads(mesh, 5.0, inclined, 100.0, per_revolution);
        const std::size_t ratio = static_cast<std::size_t>(per_revolution / 36);
        std::vector<double> worst(checked.size(), 0.0);
        for (std::size_t j = 0; j < checked.size(); ++j)
            for (std::size_t s = 5; s <= 9; ++s) // roll angles 50 to 90 deg
                worst[j] = std::max(worst[j], std::abs(fast.non_rolling[ratio * s - 1][checked[j]] -
                                                       slow.non_rolling[s - 1][checked[j]]));
        return worst;
    };
    const std::vector<double> d10 = dynamic_difference(36), d5 = dynamic_difference(72),
                              d2 = dynamic_difference(144);
    for (std::size_t j = 0; j < checked.size(); ++j) {
        const std::string name = load_coefficient_names(3)[checked[j]];
        const double observed = (d10[j] - d5[j]) / (d5[j] - d2[j]);
        EXPECT_TRUE(table().record("body of revolution rolling, alpha 5, 100 Hz",
                                   "(D10 - D5) / (D5 - D2.5), D: max |" + name + " - " + name +
                                       " at 10 Hz|, roll 50 to 90 deg",
                                   4.0, observed, 1.2))
            << d10[j] << " " << d5[j] << " " << d2[j];
        EXPECT_TRUE(table().record("body of revolution rolling, alpha 5, 100 Hz",
                                   "D of " + name + " at 2.5 deg a step", 0.0, d2[j], 0.0025))
            << d2[j];
    }
}

TEST(DualTime, Bdf2IsSecondOrderInTimeOnAConvectedVortex) {
    expect_temporal_order("bdf2", 2.0, 0.2);
}
TEST(DualTime, Bdf1IsFirstOrderInTimeOnAConvectedVortex) {
    expect_temporal_order("bdf1", 1.0, 0.15);
}

} // namespace
} // namespace cartwheel
