// Verification of the steady solver against exact solutions: uniform flow preserved on meshes
// with refinement jumps; the oblique shock of a 2D wedge; (more in test_steady_3d.cpp).
#include "solver/mesh/flow_levels.hpp"
#include "solver/steady/steady_solver.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cartwheel {
namespace {

using test::mesh_of;
using test::solver_case;

constexpr double degrees = std::numbers::pi / 180.0;

TEST(SteadySolver, WedgeObliqueShockMach2) {
    const Case c = solver_case("solver_wedge", R"(
[case]
name = "wedge-m2"
dimension = 2
[geometry]
max_level = 7
[[geometry.part]]
shape = "wedge"
apex = [0.0, 0.0]
half_angle = 15.0
length = 1.0
segments = 64
[domain]
lo = [-0.5, -1.0]
hi = [1.5, 1.0]
root_cells = [2, 2]
base_level = 6
[freestream]
mach = 2.0
[reference]
length = 1.0
area = 1.0
moment_centre = [0.0, 0.0]
[time]
cycles = 400
residual_drop = 6.0
)");
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    std::vector<Conserved<2>> q;
    const SteadyReport report = solve_steady<2>(c, mesh, SteadyOptions{}, &q);
    EXPECT_TRUE(report.converged) << report.orders << " orders in " << report.cycles;

    const Gas gas{1.4};
    const auto levels = make_flow_levels(mesh, 1);
    const FlowLevel<2>& L = levels[0];
    const double p_inf = 1.0 / 1.4;

    // Plateau: the pressure of the cells cut by the upper face between 30% and 80% of its
    // length, weighted with their wall areas.
    double p_sum = 0.0, a_sum = 0.0;
    for (std::size_t w = 0; w < L.wall_count(); ++w) {
        const Vec2& x = L.wall_centroid[w];
        if (!(L.wall_area[w].y() < 0.0) || x.x() < 0.3 || x.x() > 0.8) continue;
        const auto cell = static_cast<std::size_t>(L.wall_cell[w]);
        const double p = gas.primitive<2>(q[cell]).p;
        p_sum += p * L.wall_area[w].norm();
        a_sum += L.wall_area[w].norm();
    }
    const double plateau = p_sum / a_sum / p_inf;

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

    test::ValidationTable table("test_steady");
    EXPECT_TRUE(table.record("wedge 15 deg M2", "p2/p1", 2.1947, plateau, 0.005 * 2.1947))
        << plateau;
    EXPECT_TRUE(table.record("wedge 15 deg M2", "shock angle deg", 45.34, shock_angle, 0.5))
        << shock_angle;
}

} // namespace
} // namespace cartwheel
