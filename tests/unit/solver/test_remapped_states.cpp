// The solution carried onto a new step mesh (solver/unsteady/remapped_states.hpp), on two
// consecutive meshes of the AGARD CT5 relative case (the airfoil turned 0.22 deg between them,
// the trailing edge moving about 2 surface cells), with the operator remap builds:
// - remap_states keeps the totals sum V Q to round-off, the mixing included, and leaves every
//   control volume physical, although the operator's own output of a uniform flow spans many
//   times the freestream density (cells cut at both steps keep their content);
// - interpolated_states keeps a uniform flow uniform to round-off, and falls back to the
//   conservative state where its own would not be physical.
#include "remap/weights/build_operator.hpp"
#include "solver/mesh/flow_levels.hpp"
#include "solver/unsteady/remapped_states.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace cartwheel {
namespace {

CartesianMesh<2> step_mesh(const Case& c, int step) {
    const CaseSurface<2> surface = assemble_case_surface<2>(c, step);
    MeshOptions options;
    options.multigrid_levels = 1;
    MeshSummary summary;
    return build_cut_cell_mesh<2>(c, surface.surface, options, summary);
}

TEST(RemappedStates, ConservativeSourceAndUniformStartAcrossAPitchedAirfoilsStep) {
    const Case c = test::solver_case("remapped_states_ct5", test::agard_ct5_text(12, 0.02, 18));
    const CartesianMesh<2> mesh_n = step_mesh(c, 1), mesh_n1 = step_mesh(c, 2);
    const RemapBuild build = build_remap_operator<2>(mesh_n, mesh_n1);
    const double fraction = c.solver.small_cell_fraction.value();
    const FlowLevel<2> from = make_flow_levels<2>(mesh_n, 1, fraction).front();
    const FlowLevel<2> to = make_flow_levels<2>(mesh_n1, 1, fraction).front();
    ASSERT_NE(from.cell_count(), mesh_n.cell_count()) << "the test wants merged volumes";

    const Conserved<2> freestream = Conserved<2>(1.0, 0.755, 0.0, 1.0 / 0.56 + 0.5 * 0.755 * 0.755);
    const std::vector<Conserved<2>> q(from.cell_count(), freestream);

    RemapRecord<2> record;
    const std::vector<Conserved<2>> source =
        remap_states<2>(build.op, from, mesh_n.volume, to, mesh_n1.volume, q, record);
    EXPECT_LT(record.relative_defect, 1e-13);
    EXPECT_GT(record.largest_density_ratio, 1.5) << "no cut cell changed volume: a weak test";
    EXPECT_TRUE(std::all_of(source.begin(), source.end(),
                            [](const Conserved<2>& s) { return is_physical<2>(s); }));

    const std::vector<Conserved<2>> start =
        interpolated_states<2>(build.op, from, to, mesh_n1.volume, q, source);
    double worst = 0.0;
    for (const auto& s : start) worst = std::max(worst, (s - freestream).cwiseAbs().maxCoeff());
    EXPECT_LT(worst, 1e-13);

    test::ValidationTable table("test_remapped_states");
    const std::string name = "CT5 relative, steps 1 -> 2 of 18 (" +
                             std::to_string(to.cell_count()) + " control volumes)";
    table.record(name, "uniform flow: operator's largest density / freestream", 0.0,
                 record.largest_density_ratio, 1e30);
    table.record(name, "uniform flow: operator's smallest density / freestream", 0.0,
                 record.smallest_density_ratio, 1e30);
    table.record(name, "neighbourhoods mixed", 0.0, static_cast<double>(record.redistributed),
                 1e30);
    EXPECT_TRUE(
        table.record(name, "relative change of the totals", 0.0, record.relative_defect, 1e-13));
    EXPECT_TRUE(table.record(name, "interpolated start: largest |Q - Q_inf|", 0.0, worst, 1e-13));

    // A non-physical interpolated state (here: an all-zero source field in one volume, as an
    // empty operator row gives) takes the fallback's.
    std::vector<Conserved<2>> holed = q;
    holed[0] = Conserved<2>::Zero();
    const std::vector<Conserved<2>> patched =
        interpolated_states<2>(build.op, from, to, mesh_n1.volume, holed, source);
    for (std::size_t i = 0; i < patched.size(); ++i) EXPECT_TRUE(is_physical<2>(patched[i])) << i;
}

} // namespace
} // namespace cartwheel
