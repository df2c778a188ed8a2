// Verification of the steady solver against exact solutions: uniform flow preserved on meshes
// with refinement jumps; the oblique shock of a 2D wedge; (more in test_steady_3d.cpp).
#include "common/cli/program.hpp"
#include "solver/loads/loads_window.hpp"
#include "solver/mesh/flow_levels.hpp"
#include "solver/steady/steady_solver.hpp"
#include "tests/support/fpe.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <tbb/task_arena.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>

namespace cartwheel {
namespace {

using test::mesh_of;
using test::solver_case;

constexpr double degrees = std::numbers::pi / 180.0;

/// One table for the whole binary (rows of every test; written at exit).
test::ValidationTable& table() {
    static test::ValidationTable rows("test_steady");
    return rows;
}

TEST(SteadySolver, WedgeObliqueShockMach2) {
    const Case c = solver_case("solver_wedge", test::wedge_m2_text());
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    std::vector<Conserved<2>> q;
    const SteadyReport report = solve_steady<2>(c, mesh, SteadyOptions{}, &q);
    EXPECT_TRUE(report.converged) << report.orders << " orders in " << report.cycles;

    const Gas gas{1.4};
    const auto levels = make_flow_levels(mesh, 1);
    const FlowLevel<2>& L = levels[0];
    const double p_inf = 1.0 / 1.4;

    const double plateau = test::wedge_plateau_ratio(L, q);

    // Shock angle: where the pressure crosses halfway between p_inf and the plateau along rows
    // of cells at several heights above the upper face, fitted through the apex.
    const double p_half = 0.5 * (1.0 + plateau) * p_inf;
    double angle_sum = 0.0;
    int stations = 0;
    for (double row_index : {13.5, 19.5, 25.5, 32.5}) { // rows of level-6 cell centres
        const double y = row_index / 64.0;
        double best = -1.0;
        // Cells whose box contains the height: scan x upward for the first crossing.
        std::vector<std::pair<double, double>> row; // (x, p)
        for (std::size_t i = 0; i < L.cell_count(); ++i) {
            const Vec2& x = L.centroid[i];
            if (std::abs(x.y() - y) < 0.25 / 64.0 && x.x() > -0.2 && x.x() < 1.0)
                row.emplace_back(x.x(), gas.primitive<2>(q[i]).p);
        }
        std::sort(row.begin(), row.end());
        for (std::size_t k = 1; k < row.size(); ++k)
            if (row[k - 1].second < p_half && row[k].second >= p_half) {
                const double t = (p_half - row[k - 1].second) / (row[k].second - row[k - 1].second);
                best = row[k - 1].first + t * (row[k].first - row[k - 1].first);
                break;
            }
        if (best > 0.0) {
            angle_sum += std::atan2(y, best) / degrees;
            ++stations;
        }
    }
    ASSERT_EQ(stations, 4);
    const double shock_angle = angle_sum / stations;

    EXPECT_TRUE(table().record("wedge 15 deg M2", "p2/p1", 2.1947, plateau, 0.005 * 2.1947))
        << plateau;
    EXPECT_TRUE(table().record("wedge 15 deg M2", "shock angle deg", 45.34, shock_angle, 0.5))
        << shock_angle;
}

/// A case whose mesh is refined inside a box region (levels 3 to 5) and has no body: the
/// surface passed to the mesher is empty.
template <int Dim> Case uniform_flow_case() {
    const std::string name = "uniform-" + std::to_string(Dim) + "d";
    return solver_case("solver_" + name,
                       test::refined_box_text<Dim>(name, 1.7, false, "[time]\ncycles = 100\n"));
}

template <int Dim> void expect_uniform_flow_preserved() {
    const Case c = uniform_flow_case<Dim>();
    MeshOptions options;
    MeshSummary summary;
    const CartesianMesh<Dim> mesh = build_cut_cell_mesh<Dim>(c, Surface<Dim>{}, options, summary);
    ASSERT_EQ(mesh.wall_count(), 0u);
    std::set<int> levels(mesh.level.begin(), mesh.level.end());
    ASSERT_GE(levels.size(), 3u) << "the mesh must have refinement jumps";

    std::vector<Conserved<Dim>> q;
    SteadyOptions run;
    run.max_cycles = 100;
    solve_steady<Dim>(c, mesh, run, &q);
    const Gas gas{c.freestream.gamma};
    const Vec3 direction = c.freestream.direction(Dim);
    const Conserved<Dim> free = gas.conserved<Dim>(
        freestream_state<Dim>(gas, c.freestream.mach, direction.template head<Dim>()));
    double worst = 0.0;
    for (const auto& cell : q) worst = std::max(worst, (cell - free).cwiseAbs().maxCoeff());
    EXPECT_TRUE(table().record(c.info.name, "max |Q - Q_inf| after 100 cycles", 0.0, worst, 1e-13))
        << worst;
}

TEST(SteadySolver, UniformFlowStaysUniform2D) { expect_uniform_flow_preserved<2>(); }
TEST(SteadySolver, UniformFlowStaysUniform3D) { expect_uniform_flow_preserved<3>(); }

} // namespace
} // namespace cartwheel

namespace cartwheel {
namespace {

/// A subsonic cylinder (radius 0.5) in a 32-wide square, wall cells of 32 / 2^level; smooth
/// flow, so no limiter unless `extra` gives another [solver] section.
Case cylinder_case(int level, const std::string& extra = "") {
    const std::string name = "cylinder-l" + std::to_string(level);
    return solver_case("solver_" + name, "[case]\nname = \"" + name +
                                             "\"\ndimension = 2\n[geometry]\nmax_level = " +
                                             std::to_string(level) + R"(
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
level = )" + std::to_string(level - 1) + R"(
[freestream]
mach = 0.3
[reference]
length = 1.0
area = 1.0
moment_centre = [0.0, 0.0]
[time]
cycles = 1500
residual_drop = 8.0
)" + (extra.empty() ? std::string("[solver]\nlimiter = \"none\"\n") : extra));
}

TEST(SteadySolver, SubsonicCylinderEntropyErrorConverges) {
    std::vector<double> error, size;
    for (int level : {8, 9, 10}) {
        const Case c = cylinder_case(level);
        const CartesianMesh<2> mesh = mesh_of<2>(c);
        std::vector<Conserved<2>> q;
        const SteadyReport report = solve_steady<2>(c, mesh, SteadyOptions{}, &q);
        EXPECT_GE(report.orders, 6.0) << "level " << level;
        const Gas gas{1.4};
        const double s_inf = 1.0 / 1.4;
        double sum = 0.0, volume = 0.0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const double e = gas.entropy<2>(gas.primitive<2>(q[i])) / s_inf - 1.0;
            sum += e * e * mesh.volume[i];
            volume += mesh.volume[i];
        }
        error.push_back(std::sqrt(sum / volume));
        size.push_back(32.0 / std::pow(2.0, level));
        table().record(c.info.name, "L2 entropy error", 0.0, error.back(), 1e30);
        table().record(c.info.name, "CD (inviscid: 0)", 0.0, report.coefficients[4], 1e30);
    }
    const double order_coarse = std::log(error[0] / error[1]) / std::log(size[0] / size[1]);
    const double order_fine = std::log(error[1] / error[2]) / std::log(size[1] / size[2]);
    table().record("cylinder M0.3", "entropy error order (coarse pair)", 2.0, order_coarse, 1e30);
    EXPECT_TRUE(
        table().record("cylinder M0.3", "entropy error order (fine pair)", 2.0, order_fine, 0.5))
        << order_fine;
}

TEST(SteadySolver, ResumingFromARestartReproducesTheUninterruptedRun) {
    const Case c = cylinder_case(7);
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    const auto folder = test::scratch_dir("solver_restart");
    SteadyOptions whole;
    whole.output_folder = folder / "whole";
    whole.max_cycles = 30;
    std::vector<Conserved<2>> q_whole, q_resumed;
    solve_steady<2>(c, mesh, whole, &q_whole);

    SteadyOptions first = whole;
    first.output_folder = folder / "split";
    first.max_cycles = 12;
    solve_steady<2>(c, mesh, first, nullptr);
    SteadyOptions second = first;
    second.restart_from = folder / "split" / "restart.cwr";
    second.max_cycles = 30;
    const SteadyReport resumed = solve_steady<2>(c, mesh, second, &q_resumed);
    EXPECT_EQ(resumed.cycles, 30);
    ASSERT_EQ(q_whole.size(), q_resumed.size());
    for (std::size_t i = 0; i < q_whole.size(); ++i)
        ASSERT_EQ(q_whole[i], q_resumed[i]) << "cell " << i;

    // The loads of every cycle agree too (forces.csv: same rows).
    auto read = [](const std::filesystem::path& p) {
        std::ifstream in(p);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(read(folder / "whole" / "forces.csv"), read(folder / "split" / "forces.csv"));

    // A restart on another mesh is refused.
    SteadyOptions wrong = second;
    wrong.mesh_id = 42;
    EXPECT_THROW(solve_steady<2>(c, mesh, wrong, nullptr), InputError);
}

/// The criterion itself: the span of each coefficient over the last `cycles` rows.
TEST(LoadsWindow, SettlesWhenEveryCoefficientSpansAtMostTheToleranceOverTheWindow) {
    LoadsWindow window(3, 0.1);
    EXPECT_FALSE(window.add_and_check({1.0, 0.0}));
    EXPECT_FALSE(window.add_and_check({1.05, 0.0}));  // two rows of three
    EXPECT_FALSE(window.add_and_check({1.02, 0.15})); // the second spans 0.15
    EXPECT_FALSE(window.add_and_check({1.0, 0.1}));   // still: 0 .. 0.15
    EXPECT_TRUE(window.add_and_check({0.96, 0.06}));  // the last 3: 0.96 .. 1.02, 0.06 .. 0.15
    EXPECT_FALSE(window.add_and_check({0.96, std::nan("")}));
    EXPECT_FALSE(window.add_and_check({0.96, 0.06}));
    EXPECT_FALSE(window.add_and_check({0.96, 0.06})); // the NaN is still in the window
    EXPECT_TRUE(window.add_and_check({0.96, 0.06}));
    LoadsWindow off(0, 1.0);
    for (int i = 0; i < 5; ++i) EXPECT_FALSE(off.add_and_check({1.0}));
}

/// [time] loads_window stops a run once its loads have settled, before the residual target,
/// without changing the iteration: the same cycles capped by hand give the same loads. A
/// tighter tolerance takes more cycles.
TEST(SteadySolver, LoadsWindowStopsOnceTheLoadsSettle) {
    Case c = cylinder_case(7);
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    const SteadyReport residual_only = solve_steady<2>(c, mesh, SteadyOptions{}, nullptr);
    ASSERT_TRUE(residual_only.converged);

    c.time.loads_window = 20;
    c.time.loads_tolerance = 1e-4;
    const SteadyReport loose = solve_steady<2>(c, mesh, SteadyOptions{}, nullptr);
    EXPECT_TRUE(loose.loads_settled);
    EXPECT_FALSE(loose.converged);
    EXPECT_GE(loose.cycles, 20);
    EXPECT_LT(loose.cycles, residual_only.cycles);

    c.time.loads_tolerance = 1e-7;
    const SteadyReport tight = solve_steady<2>(c, mesh, SteadyOptions{}, nullptr);
    EXPECT_TRUE(tight.loads_settled || tight.converged);
    EXPECT_GT(tight.cycles, loose.cycles);

    c.time.loads_window = 0;
    SteadyOptions capped;
    capped.max_cycles = loose.cycles;
    const SteadyReport by_hand = solve_steady<2>(c, mesh, capped, nullptr);
    EXPECT_FALSE(by_hand.loads_settled);
    EXPECT_EQ(by_hand.coefficients, loose.coefficients);
}

/// The message of the NumericalFailure that stops the CFL-60 cylinder (no positivity floor:
/// with it, this cylinder runs 200 cycles without overflowing) with [time] divergence_orders
/// `orders`; fails the test if the run does not stop or leaves no restart.
std::string divergence_message(const std::string& name, double orders) {
    const test::FpeTrapsOff traps_off; // the run is meant to overflow
    Case c = cylinder_case(7, "[solver]\ncfl = 60.0\npositivity_floor = 0.0\n");
    c.time.divergence_orders = orders;
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    SteadyOptions options;
    options.output_folder = test::scratch_dir(name);
    options.max_cycles = 200;
    std::string message;
    // On the calling thread only: the traps are per thread, and TBB's workers may have been
    // started (with traps on) by an earlier test.
    tbb::task_arena one_thread(1);
    one_thread.execute([&] {
        try {
            solve_steady<2>(c, mesh, options, nullptr);
            ADD_FAILURE() << "a CFL of 60 must diverge";
        } catch (const NumericalFailure& e) {
            message = e.what();
            EXPECT_TRUE(std::filesystem::exists(options.output_folder / "restart.cwr"));
        }
    });
    return message;
}

TEST(SteadySolver, DivergenceStopsNamingCellAndCycleAfterSavingTheLastGoodState) {
    // By default a residual 8 orders above the first cycle's stops it, in a cell that exists.
    EXPECT_THAT(divergence_message("solver_diverge", Case{}.time.divergence_orders),
                testing::ContainsRegex("cycle [0-9]+: residual .*, [0-9.]+ orders above the "
                                       "first cycle's .* in cell [0-9]+ at \\("));
    // Allowed 300 orders, the run goes on until a value or the norm is no longer finite.
    EXPECT_THAT(divergence_message("solver_diverge_300", 300.0),
                testing::ContainsRegex("cycle [0-9]+: (non-finite solution|residual overflow "
                                       "\\(.*\\)) in cell [0-9]+ at \\("));
}

} // namespace
} // namespace cartwheel
