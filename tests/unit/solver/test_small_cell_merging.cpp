// Small-cell merging (solver/mesh/small_cell_merging.hpp) on meshes built by the mesher: which
// cells merge, that the merged fine level and the coarse levels over it keep volumes and
// closure, that no merging leaves the levels as they were, and the steady solver end to end
// with merging (a converged wedge plateau, the VTK output per mesh cell).
#include "common/mesh/grid.hpp"
#include "solver/mesh/flow_levels.hpp"
#include "solver/mesh/small_cell_merging.hpp"
#include "solver/steady/steady_solver.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace cartwheel {
namespace {

using test::mesh_of;
using test::solver_case;

/// The wedge of test_steady, its apex off the grid lines (more small cut cells), merging at
/// `fraction`.
std::string wedge_text(double fraction) {
    return test::wedge_m2_text(0.013, "small_cell_fraction = " + std::to_string(fraction));
}

double box_volume(const CartesianMesh<2>& mesh, std::size_t i) {
    return grid_of(mesh).cell_size(mesh.level[i]).prod();
}

TEST(SmallCellMerging, MergesTheSmallCutCellsAndKeepsVolumesAndClosure) {
    const Case c = solver_case("merge_wedge", wedge_text(0.1));
    const CartesianMesh<2> mesh = mesh_of<2>(c, 4);
    const std::vector<FlowLevel<2>> plain = make_flow_levels(mesh, 4);
    const std::vector<FlowLevel<2>> merged = make_flow_levels(mesh, 4, 0.1);
    const FlowLevel<2>& fine = merged[0];
    ASSERT_EQ(fine.control_volume.size(), mesh.cell_count());

    std::size_t small = 0;
    std::map<std::int32_t, std::vector<std::size_t>> members;
    for (std::size_t i = 0; i < mesh.cell_count(); ++i) {
        members[fine.control_volume[i]].push_back(i);
        small += (mesh.flags[i] & cell_cut) && mesh.volume[i] < 0.1 * box_volume(mesh, i);
    }
    ASSERT_GT(small, 5u) << "the test mesh has too few small cut cells";
    EXPECT_EQ(members.size(), fine.cell_count());
    EXPECT_LE(fine.cell_count(), mesh.cell_count() - small / 2); // clusters may join in pairs
    for (const auto& [cv, cells] : members) {
        double v = 0.0;
        bool large_member = false;
        for (std::size_t i : cells) {
            v += mesh.volume[i];
            const bool is_small =
                (mesh.flags[i] & cell_cut) && mesh.volume[i] < 0.1 * box_volume(mesh, i);
            large_member = large_member || !is_small;
            // A small cell never stays alone (each has an interior face here).
            if (is_small) {
                EXPECT_GT(cells.size(), 1u) << "small cell " << i << " not merged";
            }
        }
        EXPECT_TRUE(large_member) << "control volume " << cv << " holds only small cells";
        EXPECT_NEAR(fine.volume[static_cast<std::size_t>(cv)], v, 1e-15);
    }
    EXPECT_NEAR(std::accumulate(fine.volume.begin(), fine.volume.end(), 0.0),
                std::accumulate(plain[0].volume.begin(), plain[0].volume.end(), 0.0), 1e-12);
    // Walls and box faces are all kept; faces inside a merged volume dropped.
    EXPECT_EQ(fine.wall_count(), plain[0].wall_count());
    EXPECT_EQ(fine.boundary_count(), plain[0].boundary_count());
    EXPECT_LT(fine.face_count(), plain[0].face_count());

    // Every level closes; the coarse levels hold their children's volumes, and none is empty.
    ASSERT_GE(merged.size(), 2u);
    for (std::size_t k = 0; k < merged.size(); ++k) {
        EXPECT_LT(worst_closure(merged[k]), 1e-12) << "level " << k;
        if (k + 1 == merged.size()) break;
        std::vector<double> sum(merged[k + 1].cell_count(), 0.0);
        ASSERT_EQ(merged[k].parent.size(), merged[k].cell_count());
        for (std::size_t i = 0; i < merged[k].cell_count(); ++i)
            sum[static_cast<std::size_t>(merged[k].parent[i])] += merged[k].volume[i];
        for (std::size_t p = 0; p < sum.size(); ++p) {
            EXPECT_GT(sum[p], 0.0) << "level " << k + 1 << " cell " << p << " has no children";
            EXPECT_NEAR(merged[k + 1].volume[p], sum[p], 1e-14 * std::max(1.0, sum[p]));
        }
    }
}

TEST(SmallCellMerging, FractionZeroChangesNothing) {
    const Case c = solver_case("merge_none", wedge_text(0.0));
    const CartesianMesh<2> mesh = mesh_of<2>(c, 3);
    const auto a = make_flow_levels(mesh, 3);
    const auto b = make_flow_levels(mesh, 3, 0.0);
    const FlowLevel<2> raw = a[0];
    EXPECT_TRUE(small_cell_merging(mesh, raw, 0.0).control_volume.empty());
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_TRUE(b[k].control_volume.empty());
        EXPECT_EQ(a[k].volume, b[k].volume);
        EXPECT_EQ(a[k].face_cells, b[k].face_cells);
        EXPECT_EQ(a[k].parent, b[k].parent);
    }
    EXPECT_THROW((void)small_cell_merging(mesh, raw, -0.1), std::invalid_argument);
}

TEST(SmallCellMerging, WedgeConvergesToThePlateauAndWritesEveryMeshCell) {
    const Case c = solver_case("merge_wedge_solve", wedge_text(0.1));
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    SteadyOptions options;
    options.output_folder = test::scratch_dir("merge_wedge_solve") / "out";
    std::vector<Conserved<2>> q;
    const SteadyReport report = solve_steady<2>(c, mesh, options, &q);
    EXPECT_TRUE(report.converged) << report.orders << " orders in " << report.cycles;
    const auto levels = make_flow_levels(mesh, 1, 0.1);
    ASSERT_EQ(q.size(), levels[0].cell_count());
    ASSERT_LT(q.size(), mesh.cell_count());
    // The plateau pressure, 2.1947 p_inf (oblique shock, M 2, 15 deg), as without merging
    // (test_steady).
    EXPECT_NEAR(test::wedge_plateau_ratio(levels[0], q), 2.1947, 0.005 * 2.1947);
    EXPECT_TRUE(std::filesystem::exists(options.output_folder / "solution.vtu"));
    EXPECT_TRUE(std::filesystem::exists(options.output_folder / "surface.vtp"));
}

} // namespace
} // namespace cartwheel

namespace cartwheel {
namespace {

/// The index of every cell of `mesh` under the quarter turn (x, y) -> (-y, x) about the origin:
/// the cell whose centroid is the turned centroid (to 1e-9), or -1.
std::vector<std::int64_t> quarter_turn_images(const CartesianMesh<2>& mesh) {
    std::map<std::pair<long long, long long>, std::int64_t> at;
    auto key = [](double x, double y) {
        return std::pair{std::llround(x * 1e9), std::llround(y * 1e9)};
    };
    for (std::size_t i = 0; i < mesh.cell_count(); ++i)
        at[key(mesh.centroid[i][0], mesh.centroid[i][1])] = static_cast<std::int64_t>(i);
    std::vector<std::int64_t> image(mesh.cell_count(), -1);
    for (std::size_t i = 0; i < mesh.cell_count(); ++i)
        if (auto it = at.find(key(-mesh.centroid[i][1], mesh.centroid[i][0])); it != at.end())
            image[i] = it->second;
    return image;
}

// A circle centred in a box symmetric about it: the mesh maps onto itself under a quarter turn,
// and so must the merging, also where a small cell's widest faces tie (cells on the diagonals).
// The former rule (the first widest face in face order) fails this: it prefers one axis.
TEST(SmallCellMerging, ASymmetricMeshMergesSymmetricallyWhereFacesTie) {
    const Case c = solver_case("merge_circle", R"(
[case]
name = "merge_circle"
dimension = 2
[geometry]
max_level = 7
[[geometry.part]]
shape = "circle"
centre = [0.0, 0.0]
radius = 0.5
segments = 256
[domain]
lo = [-2.0, -2.0]
hi = [2.0, 2.0]
root_cells = [2, 2]
[freestream]
mach = 0.5
[reference]
length = 1.0
area = 1.0
moment_centre = [0.0, 0.0]
)");
    const CartesianMesh<2> mesh = mesh_of<2>(c, 1);
    const FlowLevel<2> raw = make_flow_levels(mesh, 1)[0];
    const std::vector<std::int64_t> image = quarter_turn_images(mesh);
    ASSERT_EQ(std::count(image.begin(), image.end(), -1), 0) << "the mesh is not symmetric";
    const CellMerging m = small_cell_merging(mesh, raw, 0.3);
    ASSERT_FALSE(m.control_volume.empty());
    std::map<std::int32_t, std::vector<std::size_t>> members;
    for (std::size_t i = 0; i < mesh.cell_count(); ++i) members[m.control_volume[i]].push_back(i);
    std::size_t joined_three = 0; // a small cell between two tied hosts
    for (const auto& [cv, cells] : members) {
        joined_three += cells.size() >= 3 ? 1 : 0;
        const std::int32_t turned = m.control_volume[static_cast<std::size_t>(image[cells[0]])];
        for (std::size_t i : cells)
            EXPECT_EQ(m.control_volume[static_cast<std::size_t>(image[i])], turned)
                << "cell " << i << " of control volume " << cv;
        EXPECT_EQ(members[turned].size(), cells.size()) << "control volume " << cv;
    }
    EXPECT_GT(joined_three, 0u) << "no tie on this mesh: the test would not see the rule";
}

} // namespace
} // namespace cartwheel
