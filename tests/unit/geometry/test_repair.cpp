// repair_surface: each safe repair, its log line, and a clean check afterwards.
#include "common/geometry/checks.hpp"
#include "common/geometry/surface_cleanup.hpp"
#include "tests/unit/geometry/test_shapes.hpp"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

TEST(Repair, CleanSurfaceIsUntouched) {
    Triangulation s = test::make_cube();
    const Triangulation before = s;
    EXPECT_THAT(repair_surface(s).changes, IsEmpty());
    EXPECT_EQ(s.facets, before.facets);
}

TEST(Repair, CubeWithFlippedTrianglesComesBackClean) {
    Triangulation s = test::make_cube(Vec3::Zero(), 1.0, "body");
    for (int i : {1, 5, 10}) std::swap(s.facets[i][1], s.facets[i][2]);
    const RepairLog log = repair_surface(s);
    EXPECT_THAT(log.changes, ElementsAre("flipped 3 triangles of shell 1 (component 'body') to "
                                         "match their neighbours"));
    EXPECT_EQ(s.facets, test::make_cube().facets);
    EXPECT_DOUBLE_EQ(check_surface(s, "cube").total_volume, 1.0);
}

TEST(Repair, InsideOutSphereIsTurnedOutward) {
    Triangulation s = test::make_icosphere(3, 1.5);
    const double volume = enclosed_volume(s);
    ASSERT_GT(volume, 0.0);
    for (auto& f : s.facets) std::swap(f[1], f[2]);
    std::swap(s.facets[7][1], s.facets[7][2]); // and one triangle inconsistent with the rest
    const RepairLog log = repair_surface(s);
    ASSERT_EQ(log.changes.size(), 2u);
    EXPECT_EQ(log.changes[0], "flipped 1 triangles of shell 1 (component 'sphere') to match "
                              "their neighbours");
    EXPECT_THAT(log.changes[1], ::testing::StartsWith("turned shell 1 (component 'sphere') "
                                                      "outward (1280 triangles flipped; "
                                                      "enclosed volume was -"));
    EXPECT_DOUBLE_EQ(check_surface(s, "sphere").total_volume, volume);
}

TEST(Repair, WeldsDuplicateVerticesAndDropsDuplicateFacets) {
    // A triangle soup (every corner its own vertex, as in STL) with two repeated triangles,
    // one of them written from another starting vertex.
    const Triangulation cube = test::make_cube();
    Triangulation s;
    s.components = cube.components;
    for (const auto& f : cube.facets) {
        Triangulation::Facet g;
        for (int k = 0; k < 3; ++k) {
            g[k] = static_cast<std::int32_t>(s.vertices.size());
            s.vertices.push_back(cube.vertices[f[k]]);
        }
        s.facets.push_back(g);
    }
    s.facets.push_back(s.facets[4]);
    s.facets.push_back({s.facets[7][1], s.facets[7][2], s.facets[7][0]});
    s.facet_component.assign(s.facets.size(), 0);
    const RepairLog log = repair_surface(s);
    EXPECT_THAT(log.changes,
                ElementsAre("merged 28 duplicate vertices", "dropped 2 duplicate triangles"));
    EXPECT_EQ(s.vertex_count(), 8u);
    EXPECT_EQ(s.facet_count(), 12u);
    EXPECT_DOUBLE_EQ(check_surface(s, "soup").total_volume, 1.0);
}

TEST(Repair, DuplicatesInOtherComponentsOrOrientationAreKept) {
    Triangulation s = test::make_cube();
    s.components.push_back(Component{2, "other"});
    s.facets.push_back(s.facets[0]); // same triangle, other component
    s.facet_component.push_back(1);
    s.facets.push_back({s.facets[1][0], s.facets[1][2], s.facets[1][1]}); // opposite orientation
    s.facet_component.push_back(0);
    EXPECT_EQ(drop_duplicate_facets(s), 0u);
}

TEST(Repair, MergeTreatsSignedZerosAsEqualAndNeverMergesNan) {
    Polyline s;
    s.vertices = {{0.0, 1.0}, {-0.0, 1.0}, {NAN, 0.0}, {NAN, 0.0}};
    EXPECT_EQ(merge_duplicate_vertices(s), 1u);
    EXPECT_EQ(s.vertex_count(), 3u);
}

TEST(Repair, ClockwiseLoopAndMixedOrientationIn2d) {
    Polyline s = test::make_polygon(12, 1.0, Vec2::Zero(), "airfoil");
    for (auto& f : s.facets) std::swap(f[0], f[1]);
    std::swap(s.facets[3][0], s.facets[3][1]);
    const RepairLog log = repair_surface(s);
    ASSERT_EQ(log.changes.size(), 2u);
    EXPECT_EQ(log.changes[0], "flipped 1 segments of shell 1 (component 'airfoil') to match their "
                              "neighbours");
    EXPECT_THAT(log.changes[1], ::testing::HasSubstr("turned shell 1 (component 'airfoil') "
                                                     "outward (12 segments flipped"));
    EXPECT_GT(check_surface(s, "airfoil").total_volume, 0.0);
}

TEST(Repair, OpenShellIsOrientedButNotTurned) {
    Triangulation s = test::make_cube();
    s.facets.pop_back();
    s.facet_component.pop_back();
    for (auto& f : s.facets) std::swap(f[1], f[2]); // inward, but open: volume means nothing
    std::swap(s.facets[0][1], s.facets[0][2]);
    const RepairLog log = repair_surface(s);
    EXPECT_THAT(log.changes, ElementsAre("flipped 1 triangles of shell 1 (component 'cube') to "
                                         "match their neighbours"));
}

TEST(Repair, MoebiusStripIsReportedNotFlipped) {
    // Six quads (two triangles each) joined end to end with a half twist.
    const int n = 6;
    Triangulation s;
    for (int i = 0; i < n; ++i) {
        s.vertices.push_back(Vec3(i, 1, 0)); // top rail: 2i
        s.vertices.push_back(Vec3(i, 0, 0)); // bottom rail: 2i + 1
    }
    for (int i = 0; i < n; ++i) {
        const int t = 2 * i, b = 2 * i + 1;
        const bool last = i == n - 1;
        const int t1 = last ? 1 : 2 * (i + 1), b1 = last ? 0 : 2 * (i + 1) + 1;
        s.facets.push_back({t, b, b1});
        s.facets.push_back({t, b1, t1});
    }
    s.facet_component.assign(s.facets.size(), 0);
    s.components.push_back(Component{1, "strip"});
    const auto before = s.facets;
    const RepairLog log = repair_surface(s);
    EXPECT_THAT(log.changes, ElementsAre("shell 1 (component 'strip') cannot be oriented "
                                         "consistently (left as is)"));
    EXPECT_EQ(s.facets, before);
}

} // namespace
} // namespace cartwheel
