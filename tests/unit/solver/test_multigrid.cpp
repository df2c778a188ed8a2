// Multigrid efficiency: the residual of the transonic NACA 0012 (M 0.8, alpha 1.25 deg, the
// default scheme: van Leer, second order, Venkatakrishnan) falls 6 orders within 150 W-cycles;
// the same case on the fine grid alone is recorded for the comparison (cycles, wall time).
#include "solver/steady/steady_solver.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cartwheel {
namespace {

TEST(Multigrid, TransonicAirfoilConvergesSixOrdersWithin150WCycles) {
    const Case c = test::solver_case("solver_multigrid_naca", R"(
[case]
name = "multigrid-naca0012-m8"
dimension = 2
[geometry]
max_level = 18
feature_levels = 2
[[geometry.part]]
shape = "naca4"
digits = "0012"
points_per_side = 1025
[domain]
lo = [-1023.5, -1024.0]
hi = [1024.5, 1024.0]
root_cells = [1, 1]
base_level = 3
[[refine]]
kind = "box"
lo = [-0.6, -0.6]
hi = [1.8, 0.6]
level = 15
[[refine]]
kind = "box"
lo = [-3.0, -3.0]
hi = [4.0, 3.0]
level = 13
[[refine]]
kind = "box"
lo = [-12.0, -12.0]
hi = [13.0, 12.0]
level = 11
[[refine]]
kind = "box"
lo = [-100.0, -100.0]
hi = [100.0, 100.0]
level = 7
[freestream]
mach = 0.8
alpha_deg = 1.25
[reference]
length = 1.0
area = 1.0
moment_centre = [0.25, 0.0]
[time]
cycles = 150
residual_drop = 6.0
)");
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
}

} // namespace
} // namespace cartwheel
