// The case's surface at a time step (mesher/case_geometry): canards turned by the motion's
// deflection at that step, everything else where the recipe put it.
#include "mesher/case_geometry.hpp"

#include "tests/support/fpe.hpp"
#include "tests/support/test_paths.hpp"

#include <gtest/gtest.h>

using namespace cartwheel;

namespace {

/// Height of the leading edge (the most forward vertex) of component `name`.
double leading_edge_z(const Triangulation& t, const std::string& name) {
    const int c = t.find_component(name);
    EXPECT_GE(c, 0);
    Vec3 le(1e9, 0.0, 0.0);
    for (std::size_t f = 0; f < t.facet_count(); ++f)
        if (t.facet_component[f] == c)
            for (auto v : t.facets[f])
                if (t.vertices[v].x() < le.x()) le = t.vertices[v];
    return le.z();
}

} // namespace

TEST(CaseGeometry, CanardsFollowTheScheduleStepByStep) {
    test::FpeTrapsOff traps; // check_surface runs CGAL's filters
    // Schedule 1 at 8.75 Hz, 360 steps per revolution: step n is at roll n deg.
    const Case c = load_case(test::test_data_dir() / "casefile/rm1_schedule1.toml");
    ASSERT_TRUE(c.motion.canards);
    const CaseSurface<3> start = assemble_case_surface<3>(c, 0);
    const CaseSurface<3> down = assemble_case_surface<3>(c, 100); // -15 deg held from 76 deg
    EXPECT_NEAR(start.canard_deflection_deg, c.motion.canards->motion.deflection_deg(0.0), 1e-12);
    EXPECT_NEAR(down.canard_deflection_deg, -15.0, 1e-9);
    EXPECT_GT(start.canard_deflection_deg, 0.0);
    // Positive deflection: leading edge up; negative: down. The body does not move.
    EXPECT_GT(leading_edge_z(start.surface, "canard_left"), 0.0);
    EXPECT_LT(leading_edge_z(down.surface, "canard_left"), 0.0);
    EXPECT_LT(leading_edge_z(down.surface, "canard_right"), 0.0);
    EXPECT_EQ(leading_edge_z(start.surface, "body"), leading_edge_z(down.surface, "body"));
    EXPECT_NEAR(down.time_s, 100.0 / 360.0 / 8.75, 1e-12);
    // The rigid turn keeps every shell's volume.
    EXPECT_NEAR(enclosed_volume(down.surface, down.surface.find_component("canard_left")),
                enclosed_volume(start.surface, start.surface.find_component("canard_left")), 1e-15);
}
