// Multigrid efficiency: the residual of the transonic NACA 0012 (M 0.8, alpha 1.25 deg, the
// default scheme: van Leer, second order, Venkatakrishnan) falls 6 orders within 150 W-cycles;
// the same case on the fine grid alone is recorded for the comparison (cycles, wall time), and
// the cycle with smoothed coarse-level corrections (solver.correction_smoothing) converges too.
#include "solver/mesh/flow_levels.hpp"
#include "solver/session/flow_session.hpp"
#include "solver/steady/steady_solver.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace cartwheel {
namespace {

TEST(Multigrid, TransonicAirfoilConvergesSixOrdersWithin150WCycles) {
    const Case c = load_case(test::test_data_dir() / "solver/naca0012_m08.toml");
    const CartesianMesh<2> mesh = test::mesh_of<2>(c, 8);
    const SteadyReport mg = solve_steady<2>(c, mesh, SteadyOptions{}, nullptr);
    SteadyOptions single;
    single.multigrid_levels = 1;
    single.max_cycles = 5000;
    const SteadyReport sg = solve_steady<2>(c, mesh, single, nullptr);

    test::ValidationTable table("test_multigrid");
    const std::string name = c.info.name + " (" + std::to_string(mesh.cell_count()) + " cells, " +
                             std::to_string(mg.levels) + " levels)";
    EXPECT_TRUE(mg.converged) << mg.orders << " orders in " << mg.cycles << " cycles";
    EXPECT_TRUE(table.record(name, "W-cycles to 6 orders (at most 150)", 0.0, mg.cycles, 150.0));
    table.record(name, "multigrid wall time s", 0.0, mg.cycle_seconds, 1e30);
    table.record(name, "single-grid cycles to 6 orders (cap 5000)", 0.0, sg.cycles, 1e30);
    table.record(name, "single-grid orders reached", 6.0, sg.orders, 1e30);
    table.record(name, "single-grid wall time s", 0.0, sg.cycle_seconds, 1e30);
    const double slower = sg.cycle_seconds / mg.cycle_seconds;
    table.record(name, "times slower without multigrid", 1.0, slower, 1e30);
    EXPECT_GT(slower, 2.0);

    // Smoothed corrections into the coarse levels (solver.correction_smoothing): a different
    // cycle, the same converged solution, still within 150 W-cycles.
    Case smoothed_case = c;
    smoothed_case.solver.correction_smoothing = 1.0;
    const SteadyReport smoothed = solve_steady<2>(smoothed_case, mesh, SteadyOptions{}, nullptr);
    EXPECT_TRUE(smoothed.converged) << smoothed.orders << " orders";
    EXPECT_TRUE(table.record(name, "W-cycles to 6 orders, correction_smoothing = 1", 0.0,
                             smoothed.cycles, 150.0));
    ASSERT_GT(smoothed.density_residual.size(), 3u);
    ASSERT_GT(mg.density_residual.size(), 3u);
    EXPECT_NE(smoothed.density_residual[3], mg.density_residual[3]) << "the smoothing did nothing";
    EXPECT_NEAR(smoothed.coefficients[3], mg.coefficients[3], 2e-5) << "CL";
}

/// Whether any coarse cell of `levels` joins cells of the level below with walls facing
/// opposite ways along one axis (by the signed dominant axis of each wall piece's area).
int coarse_cells_joining_two_sides(const std::vector<FlowLevel<2>>& levels) {
    int joined = 0;
    for (std::size_t k = 1; k < levels.size(); ++k) {
        const FlowLevel<2>& below = levels[k - 1];
        std::vector<unsigned> facing(below.cell_count(), 0u);
        for (std::size_t w = 0; w < below.wall_count(); ++w) {
            const Vec<2>& a = below.wall_area[w];
            const int axis = std::abs(a[1]) > std::abs(a[0]) ? 1 : 0;
            facing[static_cast<std::size_t>(below.wall_cell[w])] |= 1u
                                                                    << (2 * axis + (a[axis] < 0));
        }
        // Per coarse cell and signed axis: the first fine cell facing that way, or -1; -2 when
        // two different ones do.
        std::vector<std::array<long, 4>> first(levels[k].cell_count(), {-1, -1, -1, -1});
        for (std::size_t i = 0; i < below.cell_count(); ++i)
            for (int b = 0; b < 4; ++b)
                if (facing[i] >> b & 1u) {
                    long& f = first[static_cast<std::size_t>(below.parent[i])][b];
                    f = f == -1 ? static_cast<long>(i) : -2;
                }
        for (const auto& f : first)
            for (int axis = 0; axis < 2; ++axis) {
                const long plus = f[2 * axis], minus = f[2 * axis + 1];
                if (plus != -1 && minus != -1 && !(plus >= 0 && plus == minus)) ++joined;
            }
    }
    return joined;
}

// The two sides of a pitched airfoil's trailing edge stay connected around its tip inside a
// coarse box; a coarse cell that joins them stalled AGARD CT5's pitched meshes (5 or more
// levels: 0.4 orders in 150 W-cycles, thousands of positivity guards). make_flow_levels keeps
// such cells apart, and the pitched mesh converges like the unpitched one.
TEST(Multigrid, CoarseLevelsKeepThePitchedTrailingEdgesSidesApart) {
    const Case pitched =
        test::solver_case("multigrid_ct5_pitched", test::agard_ct5_text(14, 0.01, 72));
    const Case steady =
        test::solver_case("multigrid_ct5_steady", test::agard_ct5_text(14, 0.01, 0));
    // Step 15 of 72: alpha = 0.016 + 2.51 sin(75 deg) = 2.44 deg, the trailing edge 0.032 c
    // below the grid line it lies on unpitched.
    const CaseSurface<2> surface = assemble_case_surface<2>(pitched, 15);
    MeshOptions options;
    options.multigrid_levels = 12;
    MeshSummary summary;
    const CartesianMesh<2> mesh = build_cut_cell_mesh<2>(steady, surface.surface, options, summary);
    const std::vector<FlowLevel<2>> levels =
        make_flow_levels<2>(mesh, 0, steady.solver.small_cell_fraction.value());
    ASSERT_GE(levels.size(), 7u);
    EXPECT_EQ(coarse_cells_joining_two_sides(levels), 0);
    for (const auto& level : levels) EXPECT_LT(worst_closure(level), 1e-12);

    const SteadyReport report = solve_steady<2>(steady, mesh, SteadyOptions{}, nullptr);
    test::ValidationTable table("test_multigrid");
    const std::string name = "NACA 0012 pitched 2.44 deg in the mesh (CT5 step 15, " +
                             std::to_string(levels.size()) + " levels)";
    EXPECT_TRUE(
        table.record(name, "orders in 150 W-cycles (at least 4)", 4.0, report.orders, 16.0));
    table.record(name, "positivity guards", 0.0, static_cast<double>(report.positivity_guards),
                 1e30);
}

// solver.wall_cfl: a one-stage smoothing step from the freestream moves the cells with a wall
// piece by wall_cfl / cfl of what the same step moves them with cfl alone (the update is linear
// in the step there), and every other cell exactly as much.
TEST(Multigrid, WallCflScalesTheStepOfTheCellsWithAWallOnly) {
    Case c = load_case(test::test_data_dir() / "solver/naca0012_m08.toml");
    const CartesianMesh<2> mesh = test::mesh_of<2>(c, 8);
    c.solver.rk_coefficients = {1.0};
    c.solver.cfl = 1.0;
    auto change_after_one_step = [&](std::optional<double> wall_cfl) {
        Case with = c;
        with.solver.wall_cfl = wall_cfl;
        FlowSession<2> session(with, mesh, 1);
        Multigrid<2>& mg = session.multigrid();
        const std::vector<Conserved<2>> start = mg.solution();
        mg.smooth(0);
        std::vector<Conserved<2>> change(start.size());
        for (std::size_t i = 0; i < start.size(); ++i) change[i] = mg.solution()[i] - start[i];
        return std::pair{change, session.fine().wall_cell};
    };
    const auto [full, walls] = change_after_one_step(std::nullopt);
    const auto [same, unused] = change_after_one_step(1.0);
    const auto [half, unused2] = change_after_one_step(0.5);
    std::vector<char> walled(full.size(), 0);
    for (const auto cell : walls) walled[static_cast<std::size_t>(cell)] = 1;
    std::size_t wall_cells = 0, moved_elsewhere = 0;
    for (std::size_t i = 0; i < full.size(); ++i) {
        EXPECT_EQ(same[i], full[i]) << "cell " << i << ": wall_cfl = cfl changed the step";
        if (walled[i]) {
            ++wall_cells;
            EXPECT_LE((half[i] - 0.5 * full[i]).norm(), 1e-12 * (1.0 + full[i].norm()))
                << "wall cell " << i;
        } else {
            EXPECT_EQ(half[i], full[i]) << "cell " << i << " has no wall";
            moved_elsewhere += full[i].norm() > 0.0 ? 1 : 0;
        }
    }
    EXPECT_GT(wall_cells, 100u);
    EXPECT_GT(moved_elsewhere, 100u) << "the step moved no cell away from the walls";
}

} // namespace
} // namespace cartwheel
