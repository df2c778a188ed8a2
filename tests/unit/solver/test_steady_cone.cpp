// Verification of the 3D steady solver: the supersonic cone at zero incidence (Taylor-Maccoll,
// ../shared/reference/verification.md: M 2, 15 deg half-angle: surface Cp 0.2022, shock angle
// 33.92 deg).
#include "solver/discretization/level_residual.hpp"
#include "solver/mesh/flow_levels.hpp"
#include "solver/mesh/small_cell_merging.hpp"
#include "solver/output/vtk_solution.hpp"
#include "solver/steady/steady_solver.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

namespace cartwheel {
namespace {

constexpr double degrees = std::numbers::pi / 180.0;

TEST(SteadySolver, ConeMach2FifteenDegrees) {
    const Case c = test::solver_case("solver_cone", R"(
[case]
name = "cone-m2"
dimension = 3
[geometry]
max_level = 5
[[geometry.part]]
shape = "body_of_revolution"
nose = "cone"
half_angle = 15.0
nose_tip = [0.0, 0.0, 0.0]
diameter = 1.0
length = 2.6
azimuthal_segments = 128
[domain]
lo = [-0.5, -1.5, -1.5]
hi = [3.5, 1.5, 1.5]
root_cells = [4, 3, 3]
base_level = 3
[[refine]]
kind = "cone"
start = [-0.1, 0.0, 0.0]
end = [2.0, 0.0, 0.0]
start_radius = 0.15
end_radius = 1.45
level = 4
[freestream]
mach = 2.0
[reference]
length = 1.0
area = 0.7853981633974483
moment_centre = [0.0, 0.0, 0.0]
[time]
cycles = 300
residual_drop = 5.0
)");
    const CartesianMesh<3> mesh = test::mesh_of<3>(c);
    std::vector<Conserved<3>> q;
    const SteadyReport report = solve_steady<3>(c, mesh, SteadyOptions{}, &q);
    EXPECT_TRUE(report.converged) << report.orders << " orders in " << report.cycles;

    const Gas gas{1.4};
    // The solver's fine level: its control volumes, small cut cells merged by default.
    const auto levels = make_flow_levels(mesh, 1, default_small_cell_fraction(3));
    const FlowLevel<3>& L = levels[0];
    const double p_inf = 1.0 / 1.4, q_inf = 0.5 * 2.0 * 2.0;
    const double tip_to_shoulder = 0.5 / std::tan(15.0 * degrees);

    // Surface Cp of the cells cut by the conical surface between 30% and 80% of its length,
    // weighted with their wall areas, from their wall pressures (those of the surface .vtp and
    // of the loads: each cut cell's pressure force on its wall pieces over their area, from the
    // state reconstructed at the wall). Recorded beside it: the same from their cell-average
    // pressure, about 1% low (the pressure rises toward the cone behind a conical shock, and a
    // cut cell's centroid lies off the wall).
    Primitive<3> free;
    free.rho = 1.0;
    free.u = Vec3(2.0, 0.0, 0.0);
    free.p = p_inf;
    LevelResidual<3> fine(L, gas, SpatialScheme{}, BoundaryData<3>{free, {}});
    std::vector<Conserved<3>> r;
    fine.residual(q, r, true);
    const std::vector<double> p_wall = wall_pressures(fine, q);
    double wall_cp_sum = 0.0, cell_cp_sum = 0.0, a_sum = 0.0;
    for (std::size_t w = 0; w < L.wall_count(); ++w) {
        const Vec3& x = L.wall_centroid[w];
        if (x.x() < 0.3 * tip_to_shoulder || x.x() > 0.8 * tip_to_shoulder) continue;
        const auto cell = static_cast<std::size_t>(L.wall_cell[w]);
        const double a = L.wall_area[w].norm();
        wall_cp_sum += (p_wall[cell] - p_inf) / q_inf * a;
        cell_cp_sum += (gas.primitive<3>(q[cell]).p - p_inf) / q_inf * a;
        a_sum += a;
    }
    const double cp = wall_cp_sum / a_sum, cp_cells = cell_cp_sum / a_sum;

    // Shock angle: at three stations along the cone, the pressure averaged over azimuth in
    // radial bins of a level-4 cell; the shock is where it rises most steeply between
    // neighbouring bins (the pressure keeps rising behind a conical shock, so a "halfway"
    // level has no meaning here), located within the bin by a parabola through the three
    // largest differences.
    const double h = 1.0 / 16.0;
    double angle_sum = 0.0;
    int stations = 0;
    for (double station : {0.9, 1.2, 1.5}) {
        std::map<int, std::pair<double, int>> bins; // radial bin -> (sum p, count)
        for (std::size_t i = 0; i < L.cell_count(); ++i) {
            const Vec3& x = L.centroid[i];
            if (std::abs(x.x() - station) > 0.5 * h) continue;
            const int bin = static_cast<int>(std::hypot(x.y(), x.z()) / h);
            auto& b = bins[bin];
            b.first += gas.primitive<3>(q[i]).p;
            ++b.second;
        }
        // Outside the cone only (bins wholly beyond the surface radius at this station).
        const double surface_radius = station * std::tan(15.0 * degrees);
        std::vector<std::pair<double, double>> profile; // (r, p), r increasing
        for (const auto& [bin, sum] : bins)
            if (bin * h > surface_radius + h)
                profile.emplace_back((bin + 0.5) * h, sum.first / sum.second);
        std::size_t steepest = 0;
        double rise = 0.0;
        for (std::size_t k = 1; k < profile.size(); ++k)
            if (profile[k - 1].second - profile[k].second > rise) {
                rise = profile[k - 1].second - profile[k].second;
                steepest = k;
            }
        if (steepest < 2 || steepest + 1 >= profile.size()) continue;
        auto drop = [&](std::size_t k) { return profile[k - 1].second - profile[k].second; };
        const double a = drop(steepest - 1), b = drop(steepest), c2 = drop(steepest + 1);
        const double shift = 0.5 * (a - c2) / (a - 2.0 * b + c2); // in bins, within [-0.5, 0.5]
        const double radius =
            0.5 * (profile[steepest - 1].first + profile[steepest].first) + shift * h;
        angle_sum += std::atan2(radius, station) / degrees;
        ++stations;
    }
    ASSERT_EQ(stations, 3);
    const double shock_angle = angle_sum / stations;

    test::ValidationTable table("test_steady_cone");
    EXPECT_TRUE(table.record("cone 15 deg M2", "surface Cp", 0.2022, cp, 0.01 * 0.2022)) << cp;
    EXPECT_TRUE(table.record("cone 15 deg M2", "shock angle deg", 33.92, shock_angle, 0.5))
        << shock_angle;
    table.record("cone 15 deg M2", "cut-cell average Cp", 0.2022, cp_cells, 1e30);
    table.record("cone 15 deg M2", "cells", 0.0, static_cast<double>(L.cell_count()), 1e30);
}

} // namespace
} // namespace cartwheel
