// check_surface on polylines (2D): the same checks as in 3D, with segments and vertices.
#include "common/core/error.hpp"
#include "common/geometry/checks.hpp"
#include "tests/support/input_error.hpp"
#include "tests/unit/geometry/test_shapes.hpp"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using ::testing::HasSubstr;

std::string check_error(const Polyline& s) {
    return test::input_error_of([&] { check_surface(s, "airfoil"); });
}

/// The unit square, counter-clockwise: 4 vertices, 4 segments.
Polyline square(const Vec2& lo = Vec2::Zero(), const std::string& name = "square") {
    Polyline s;
    s.vertices = {lo, lo + Vec2(1, 0), lo + Vec2(1, 1), lo + Vec2(0, 1)};
    s.facets = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    s.facet_component.assign(4, 0);
    s.components.push_back(Component{1, name});
    return s;
}

TEST(Checks2d, SquareAndPolygonPass) {
    const SurfaceReport r = check_surface(square(), "sq");
    ASSERT_EQ(r.shells.size(), 1u);
    EXPECT_DOUBLE_EQ(r.total_volume, 1.0); // area
    const SurfaceReport p = check_surface(test::make_polygon(1000, 2.0), "p");
    EXPECT_NEAR(p.total_volume, 4.0 * 3.14159265358979, 1e-3);
}

TEST(Checks2d, NonFinite) {
    Polyline s = square();
    s.vertices[2].y() = std::numeric_limits<double>::infinity();
    EXPECT_THAT(check_error(s), HasSubstr("airfoil: component 'square': segment 2: vertex 3 has a "
                                          "non-finite coordinate (1, inf)"));
}

TEST(Checks2d, DegenerateSegments) {
    Polyline s = square();
    s.facets[1] = {1, 1};
    EXPECT_THAT(check_error(s), HasSubstr("segment 2: vertex 2 appears twice"));
    s = square();
    s.vertices.push_back(s.vertices[1]); // same point, another index
    s.facets[1] = {1, 4};
    EXPECT_THAT(check_error(s), HasSubstr("segment 2: has zero length"));
}

TEST(Checks2d, OpenAndNonManifoldVertices) {
    Polyline s = square();
    s.facets.pop_back();
    s.facet_component.pop_back();
    EXPECT_THAT(check_error(s), HasSubstr("component 'square': segment 1: vertex 1 is open (one "
                                          "segment)"));
    s = square();
    s.vertices.push_back(Vec2(-1, -1));
    s.vertices.push_back(Vec2(-1, 0));
    s.facets.push_back({0, 4});
    s.facets.push_back({4, 5});
    s.facets.push_back({5, 0});
    s.facet_component.resize(7, 0);
    EXPECT_THAT(check_error(s), HasSubstr("segment 1: vertex 1 is non-manifold: used by 4 "
                                          "segments (1, 4, 5, 7)"));
}

TEST(Checks2d, InconsistentOrientation) {
    Polyline s = square();
    s.facets[2] = {3, 2};
    EXPECT_THAT(check_error(s), HasSubstr("component 'square': segments 2 and 3 both end at "
                                          "vertex 3: orientation is inconsistent"));
}

TEST(Checks2d, ClockwiseLoopFacesInward) {
    Polyline s = square();
    for (auto& f : s.facets) std::swap(f[0], f[1]);
    EXPECT_THAT(check_error(s), HasSubstr("airfoil: shell 1 (component 'square', 4 segments from "
                                          "segment 1) faces inward: enclosed area -1 < 0"));
}

TEST(Checks2d, SelfIntersectingLoop) {
    // A bow tie: (0,0) -> (1,0) -> (0,1) -> (1,1) -> (0,0); segments 1.. cross. Signed area 0.
    Polyline s;
    s.vertices = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    s.facets = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    s.facet_component.assign(4, 0);
    s.components.push_back(Component{1, "tie"});
    EXPECT_THAT(check_error(s), HasSubstr("component 'tie': segments 2 and 4 intersect (both in "
                                          "shell 1)"));
}

TEST(Checks2d, FoldBackAtASharedVertexIsAnIntersection) {
    // Triangle with a spike: ... -> (2,0) -> (1,0) back along the incoming segment.
    Polyline s;
    s.vertices = {{0, 0}, {2, 0}, {1, 0}, {1, 1}};
    s.facets = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    s.facet_component.assign(4, 0);
    s.components.push_back(Component{1, "spike"});
    EXPECT_THAT(check_error(s), HasSubstr("segments 1 and 2 intersect"));
}

TEST(Checks2d, OverlapRulesBetweenShells) {
    Polyline s = square(Vec2::Zero(), "body");
    s.append(square(Vec2(0.5, 0.5), "flap"));
    EXPECT_EQ(check_surface(s, "t").shells.size(), 2u); // different components may overlap
    s.facet_component[5] = 0;                           // now the second loop shares 'body'
    EXPECT_THAT(check_error(s), HasSubstr("they are in shells 1 and 2, which share component(s)"));
}

TEST(Checks2d, ContactAtCoincidentVerticesIsAllowedOnlyWhenAskedAndOnlyThere) {
    // One loop passing the point (1, 1) twice through two vertices (squares touching at a
    // corner, as the surface union leaves them).
    Polyline s;
    s.vertices = {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
    for (std::int32_t i = 0; i < 8; ++i) s.facets.push_back({i, (i + 1) % 8});
    s.facet_component.assign(8, 0);
    s.components.push_back(Component{1, "body"});
    SurfaceCheckOptions contacts;
    contacts.allow_contact_at_coincident_vertices = true;
    EXPECT_THAT(check_error(s), HasSubstr("intersect"));
    EXPECT_EQ(check_surface(s, "t", contacts).shells.size(), 1u);
    // Folding back along one line through the coincident vertices is an intersection still.
    Polyline fold = s;
    fold.vertices[3] = Vec2(1, 0.5); // (1, 1) -> (1, 0.5): back along the segment (1, 0)-(1, 1)
    fold.vertices[4] = Vec2(2, 0.5);
    fold.vertices[5] = Vec2(2, 2);
    EXPECT_THAT(test::input_error_of([&] { check_surface(fold, "t", contacts); }),
                HasSubstr("intersect"));
}

} // namespace
} // namespace cartwheel
