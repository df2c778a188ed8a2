// The dual-time solver with a free roll ([motion.roll] free = true) on a small canted-fin
// airframe (a cone-cylinder 4 D long with four tails canted 3 deg, 40k control volumes, M 1.6,
// alpha 0): a very heavy airframe rolls as the prescribed roll at its initial rate; the cant
// spins a light one up in the positive roll sense, its rate obeying dp*/dt* = C_l S* /
// (2 I_nd) with C_l about the roll axis; a resumed run continues bit for bit; the roll's
// restart is not another run's; there is no sequential-static solve of a free roll.
#include "common/core/error.hpp"
#include "solver/loads/loads.hpp"
#include "solver/steady/sequential_static.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/unsteady/unsteady_solver.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <numbers>
#include <sstream>

namespace cartwheel {
namespace {

using test::csv_columns;

test::ValidationTable& table() {
    static test::ValidationTable rows("test_free_roll_solver");
    return rows;
}

// The reference length is 1.5 D (not 1), and the moment centre is off the roll axis, so that
// the inertia's L^5 and the moment's transfer to the axis are exercised.
constexpr double reference_length = 1.5;
constexpr double reference_area = 0.7853981633974483;
const Vec3 moment_centre(2.0, 0.05, -0.03);

/// The airframe, freestream and reference, then `more` (a motion and a [time] table).
Case fins_case(const std::string& folder, const std::string& more) {
    return test::solver_case("free_roll_" + folder, R"(
[case]
name = "canted-fins"
dimension = 3
[geometry]
max_level = 5
[[geometry.part]]
shape = "missile"
body = { nose = "cone", half_angle = 20.0, length = 4.0, azimuthal_segments = 32, axial_spacing = 0.25 }
canards = { count = 0 }
tails = { cant = 3.0, spacing = 0.125 }
[domain]
lo = [-4.0, -4.0, -4.0]
hi = [8.0, 4.0, 4.0]
root_cells = [3, 2, 2]
base_level = 2
[freestream]
mach = 1.6
temperature_k = 288.15
[reference]
length = 1.5
length_m = 0.15
area = 0.7853981633974483
moment_centre = [2.0, 0.05, -0.03]
)" + more);
}

/// [motion.roll] and [time]: `steps` steps of dt* = 0.1 (units of 1.5 D / V_inf).
std::string roll_text(double hz, const std::string& free, int steps) {
    return "[motion.roll]\nfrequency_hz = " + std::to_string(hz) + "\n" + free +
           "[time]\nmode = \"unsteady\"\ndt_nd = 0.1\nsteps = " + std::to_string(steps) +
           "\ninner_cycles = 30\ninner_residual_drop = 3.0\n";
}
std::string free_text(double inertia_nd) {
    std::ostringstream s;
    s << "free = true\ninertia_nd = " << inertia_nd << "\n";
    return s.str();
}

/// The mesh and its steady flow (4 orders), computed once.
struct SteadyFins {
    CartesianMesh<3> mesh;
    std::filesystem::path restart;
    std::vector<double> coefficients;
};
const SteadyFins& steady_fins() {
    static const SteadyFins fins = [] {
        const Case c = fins_case("steady", "[time]\ncycles = 200\nresidual_drop = 4.0\n");
        SteadyFins f{test::mesh_of<3>(c, 4), {}, {}};
        SteadyOptions s;
        s.output_folder = test::scratch_dir("free_roll_steady_run");
        const SteadyReport r = solve_steady<3>(c, f.mesh, s, nullptr);
        EXPECT_TRUE(r.converged);
        f.restart = s.output_folder / "restart.cwr";
        f.coefficients = r.coefficients;
        return f;
    }();
    return fins;
}

/// The run of `c` from the steady flow into the fresh scratch folder `folder`, to `max_steps`
/// if >= 0.
struct FinsRun {
    UnsteadyReport report;
    std::filesystem::path folder;
};
FinsRun run_from_steady(const Case& c, const std::string& folder, std::vector<Conserved<3>>* state,
                        std::int64_t max_steps = -1) {
    UnsteadyOptions<3> u;
    u.restart_from = steady_fins().restart;
    u.output_folder = test::scratch_dir("free_roll_" + folder);
    u.max_steps = max_steps;
    return {solve_unsteady<3>(c, steady_fins().mesh, u, state), u.output_folder};
}

std::string text_of(const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
std::string header_of(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    return line;
}

TEST(FreeRoll, AVeryHeavyAirframeRollsAsThePrescribedRoll) {
    // inertia_nd = 1e12: the moment changes the rate by some 1e-12 Hz, so the free roll's
    // motion (predicted angle and rate through CaseMotion, the corrected levels turning the
    // state's axes) must be the prescribed one's to round-off, and so must the loads.
    const Case prescribed = fins_case("heavy_prescribed", roll_text(50.0, "", 6));
    const Case heavy = fins_case("heavy_free", roll_text(50.0, free_text(1e12), 6));
    const FinsRun prescribed_run = run_from_steady(prescribed, "heavy_prescribed_run", nullptr);
    const FinsRun free_run = run_from_steady(heavy, "heavy_free_run", nullptr);
    const UnsteadyReport& p = prescribed_run.report;
    const UnsteadyReport& f = free_run.report;
    ASSERT_EQ(p.coefficients.size(), 6u);
    ASSERT_EQ(f.coefficients.size(), 6u);
    double loads = 0.0, angle = 0.0, rate = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
        for (std::size_t j = 0; j < p.coefficients[k].size(); ++j)
            loads = std::max(loads, std::abs(f.coefficients[k][j] - p.coefficients[k][j]));
        const double t = f.step_reports[k].time_nd * prescribed.time_scale->reference_time_s();
        angle = std::max(angle, std::abs(f.step_reports[k].roll_deg - 360.0 * 50.0 * t));
        rate = std::max(rate, std::abs(f.step_reports[k].roll_rate_hz - 50.0));
    }
    EXPECT_TRUE(table().record("canted fins, inertia_nd 1e12, 50 Hz",
                               "max |C free - C prescribed|, 6 steps", 0.0, loads, 1e-9))
        << loads;
    EXPECT_LT(angle, 1e-9) << angle;
    EXPECT_LT(rate, 1e-9) << rate;
    // The phi_deg column agrees and only the free roll has the rate column.
    EXPECT_THAT(header_of(free_run.folder / "forces.csv"),
                testing::StartsWith("step,time,time_nd,phi_deg,delta_deg,roll_rate_hz,CA,"));
    EXPECT_THAT(header_of(prescribed_run.folder / "forces.csv"),
                testing::StartsWith("step,time,time_nd,phi_deg,delta_deg,CA,"));
    const auto rows = csv_columns(free_run.folder / "forces.csv", {"phi_deg", "roll_rate_hz"});
    ASSERT_EQ(rows.size(), 6u);
    EXPECT_NEAR(rows[5][0], 360.0 * 50.0 * 6.0 * *heavy.time.dt_s, 1e-7);
    EXPECT_NEAR(rows[5][1], 50.0, 1e-7);
}

TEST(FreeRoll, CantedFinsSpinTheAirframeUpInThePositiveRollSense) {
    // Positive cant produces positive roll (common/shapes/fins.hpp); C_l is positive in the
    // roll sense (solver/loads/loads.hpp): the steady flow's C_l must be positive, and from rest
    // the rate must grow positive while the roll damping brings C_l down.
    const SteadyFins& fins = steady_fins();
    ASSERT_GT(fins.coefficients[3], 0.1) << "steady C_l of the +3 deg cant";
    const double inertia_nd = 10.0;
    const Case c = fins_case("spin_up", roll_text(0.0, free_text(inertia_nd), 12));
    const FinsRun run = run_from_steady(c, "spin_up_run", nullptr);
    const UnsteadyReport& r = run.report;
    ASSERT_EQ(r.step_reports.size(), 12u);
    const std::vector<StepReport>& s = r.step_reports;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const double rate_before = k > 0 ? s[k - 1].roll_rate_hz : 0.0;
        const double phi_before = k > 0 ? s[k - 1].roll_deg : 0.0;
        EXPECT_GT(s[k].roll_rate_hz, rate_before) << "step " << k + 1;
        EXPECT_GT(s[k].roll_deg, phi_before) << "step " << k + 1;
        EXPECT_GT(s[k].axis_rolling_moment, 0.0) << "step " << k + 1;
        if (k > 0) {
            EXPECT_LT(s[k].axis_rolling_moment, s[k - 1].axis_rolling_moment) << k + 1;
        }
    }

    // The roll equation in reduced units, independently of the solver's: p* = 2 pi f L / V,
    // dp*/dt* = C_l S* / (2 I_nd), S* = S / L^2 (L = reference.length: 1.5 geometry units,
    // 0.15 m), by the trapezoidal rule over each step after the first (the first uses the
    // moment at t = 0, which is in no row).
    const double to_reduced = 2.0 * std::numbers::pi * c.time_scale->reference_time_s();
    const double gain = reference_area / (reference_length * reference_length) / (2.0 * inertia_nd);
    double worst = 0.0;
    for (std::size_t k = 1; k < s.size(); ++k) {
        const double dp = (s[k].roll_rate_hz - s[k - 1].roll_rate_hz) * to_reduced;
        const double dt = s[k].time_nd - s[k - 1].time_nd;
        const double trapezoid =
            0.5 * dt * gain * (s[k].axis_rolling_moment + s[k - 1].axis_rolling_moment);
        worst = std::max(worst, std::abs(dp - trapezoid) / std::abs(trapezoid));
    }
    EXPECT_TRUE(table().record("canted fins spinning up, inertia_nd 10",
                               "max relative |dp* - dt* C_l S* / (2 I_nd)|, steps 2 to 12", 0.0,
                               worst, 1e-10))
        << worst;

    // C_l about the roll axis from forces.csv's rolling-frame columns (about the moment
    // centre): C_l(axis) = C_l - ((c - a)_y C_N - (c - a)_z C_Y) / L, a = (0, 0, 0).
    const auto rows = csv_columns(run.folder / "forces.csv",
                                  {"rolling_Cl", "rolling_CN", "rolling_CY", "roll_rate_hz"});
    ASSERT_EQ(rows.size(), s.size());
    double transfer = 0.0;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const double axis =
            rows[k][0] -
            (moment_centre.y() * rows[k][1] - moment_centre.z() * rows[k][2]) / reference_length;
        transfer = std::max(transfer, std::abs(axis - s[k].axis_rolling_moment));
        EXPECT_NEAR(rows[k][3], s[k].roll_rate_hz, 1e-8 * s[k].roll_rate_hz);
    }
    EXPECT_LT(transfer, 1e-8);

    // The flow of a step was solved with the predicted rate: measured within 3.7e-4 of the
    // step's change of the corrected one (Adams-Bashforth 2 against the trapezoidal rule at
    // dt* = 0.1, about a hundredth of the time constant 2 I_nd / (S* b) = 9.7, b = -dC_l/dp*).
    double gap = 0.0;
    for (std::size_t k = 1; k < s.size(); ++k)
        gap = std::max(gap, std::abs(s[k].predicted_roll_rate_hz - s[k].roll_rate_hz) /
                                (s[k].roll_rate_hz - s[k - 1].roll_rate_hz));
    EXPECT_TRUE(table().record("canted fins spinning up, inertia_nd 10",
                               "max |p predicted - p corrected| / step change of p, steps 2 to 12",
                               0.0, gap, 5e-3))
        << gap;
    std::cout << "spin-up: " << s.front().roll_rate_hz << " Hz after one step, "
              << s.back().roll_rate_hz << " Hz after " << s.size() << ", C_l(axis) "
              << s.front().axis_rolling_moment << " -> " << s.back().axis_rolling_moment << "\n";
}

/// C_l about the roll axis (the body x axis) of every row of a run's forces.csv, from its
/// rolling-frame columns (about the moment centre c): C_l - ((c - a)_y C_N - (c - a)_z C_Y) / L.
std::vector<double> axis_rolling_moments(const std::filesystem::path& folder) {
    std::vector<double> out;
    for (const auto& row :
         csv_columns(folder / "forces.csv", {"rolling_Cl", "rolling_CN", "rolling_CY"}))
        out.push_back(row[0] -
                      (moment_centre.y() * row[1] - moment_centre.z() * row[2]) / reference_length);
    return out;
}

TEST(FreeRoll, SettlesAtTheRateWherePrescribedRollsHaveNoRollingMoment) {
    // What the free roll is for: at alpha 0 the flow of a prescribed constant roll settles to a
    // steady one in the body frame, and the free roll must settle at the rate where that flow's
    // C_l about the axis is zero. Same time step (dt* = 0.5: 2.2 deg of roll a step), so that
    // at equilibrium the two discrete problems are the same one. Prescribed 40 and 48 Hz, 16
    // steps from the steady flow each (a damped oscillation of some 9 steps: C_l within 1.3e-4
    // of its final value at step 12, 2e-5 at 16); the free roll from 40 Hz, 24 steps
    // (inertia_nd 2). Measured (30 steps each): C_l 0.045486 at 40 Hz and -0.03640 at 48 Hz,
    // zero at 44.443 Hz by linear interpolation; the free roll 44.436 Hz at step 24 and 44.4439
    // at step 30 (C_l 2e-5): 1.1e-5 apart. The interpolation's own error, from the curvature of
    // C_l(f), is about 0.01 Hz.
    auto time = [](int steps) {
        return "[time]\nmode = \"unsteady\"\ndt_nd = 0.5\nsteps = " + std::to_string(steps) +
               "\ninner_cycles = 30\ninner_residual_drop = 3.0\n";
    };
    auto prescribed_moment = [&](double hz) {
        const std::string name = "equilibrium_" + std::to_string(static_cast<int>(hz));
        const Case c = fins_case(name, "[motion.roll]\nfrequency_hz = " + std::to_string(hz) +
                                           "\n" + time(16));
        const FinsRun run = run_from_steady(c, name + "_run", nullptr);
        const std::vector<double> moments = axis_rolling_moments(run.folder);
        EXPECT_NEAR(moments.back(), moments[moments.size() - 2], 1e-4) << hz << " Hz settled";
        return moments.back();
    };
    const double low = prescribed_moment(40.0), high = prescribed_moment(48.0);
    ASSERT_GT(low, 0.0);
    ASSERT_LT(high, 0.0);
    const double zero_hz = 40.0 + 8.0 * low / (low - high);

    const Case c = fins_case("equilibrium_free",
                             "[motion.roll]\nfrequency_hz = 40.0\n" + free_text(2.0) + time(24));
    const FinsRun run = run_from_steady(c, "equilibrium_free_run", nullptr);
    const std::vector<StepReport>& s = run.report.step_reports;
    ASSERT_EQ(s.size(), 24u);
    const double free_hz = s.back().roll_rate_hz;
    EXPECT_LT(std::abs(s.back().axis_rolling_moment), 5e-4);
    EXPECT_LT(std::abs(free_hz - s[s.size() - 4].roll_rate_hz), 1e-3 * free_hz) << "settled";
    std::cout << "C_l(axis) " << low << " at 40 Hz, " << high << " at 48 Hz: zero at " << zero_hz
              << " Hz; free roll " << free_hz << " Hz (C_l " << s.back().axis_rolling_moment
              << ")\n";
    EXPECT_TRUE(table().record("canted fins, dt* 0.5",
                               "free-roll rate / zero of prescribed C_l(f) (40, 48 Hz) - 1", 0.0,
                               free_hz / zero_hz - 1.0, 1e-3))
        << free_hz << " against " << zero_hz;
}

TEST(FreeRoll, ResumingAFreeRollReproducesTheUninterruptedRunBitwise) {
    const Case c = fins_case("resume", roll_text(20.0, free_text(10.0), 6));
    std::vector<Conserved<3>> q_whole, q_resumed;
    const FinsRun whole_run = run_from_steady(c, "resume_whole", &q_whole);
    const UnsteadyReport& whole = whole_run.report;
    const FinsRun first = run_from_steady(c, "resume_split", nullptr, 3);
    UnsteadyOptions<3> second;
    second.restart_from = first.folder / "restart.cwr";
    second.output_folder = first.folder;
    const UnsteadyReport resumed = solve_unsteady<3>(c, steady_fins().mesh, second, &q_resumed);
    ASSERT_EQ(resumed.steps, 6);
    ASSERT_EQ(resumed.step_reports.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(resumed.step_reports[k].roll_deg, whole.step_reports[k + 3].roll_deg);
        EXPECT_EQ(resumed.step_reports[k].roll_rate_hz, whole.step_reports[k + 3].roll_rate_hz);
    }
    ASSERT_EQ(q_whole.size(), q_resumed.size());
    for (std::size_t i = 0; i < q_whole.size(); ++i) ASSERT_EQ(q_whole[i], q_resumed[i]) << i;
    const auto& w = whole_run.folder;
    const auto& r = first.folder;
    EXPECT_EQ(text_of(w / "forces.csv"), text_of(r / "forces.csv"));
    EXPECT_EQ(text_of(w / "history.csv"), text_of(r / "history.csv"));

    // A prescribed roll's restart does not resume a free roll, nor the other way round.
    const Case prescribed = fins_case("resume_prescribed", roll_text(20.0, "", 2));
    const FinsRun prescribed_run = run_from_steady(prescribed, "resume_prescribed_run", nullptr);
    UnsteadyOptions<3> wrong;
    wrong.restart_from = prescribed_run.folder / "restart.cwr";
    const std::string without =
        test::input_error_of([&] { solve_unsteady<3>(c, steady_fins().mesh, wrong, nullptr); });
    EXPECT_THAT(without, testing::HasSubstr("written by a run without a free roll"));
    wrong.restart_from = w / "restart.cwr";
    const std::string with = test::input_error_of(
        [&] { solve_unsteady<3>(prescribed, steady_fins().mesh, wrong, nullptr); });
    EXPECT_THAT(with, testing::HasSubstr("written by a run with a free roll"));
}

TEST(FreeRoll, HasNoSequentialStaticSolve) {
    const Case c = fins_case("static", roll_text(20.0, free_text(10.0), 6));
    const std::string message = test::input_error_of(
        [&] { (void)static_point_of<3>(c, steady_fins().mesh.components, 3); });
    EXPECT_THAT(message, testing::HasSubstr("no sequential-static solve"));
}

} // namespace
} // namespace cartwheel
