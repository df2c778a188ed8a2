// check_surface on triangulations: one test per check with a surface that triggers it, the
// intersection rules between shells and components, real files, and the time on a big sphere.
#include "common/core/error.hpp"
#include "common/geometry/checks.hpp"
#include "common/geometry/surface_io.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/unit/geometry/test_shapes.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::filesystem::path data(const std::string& name) {
    return test::test_data_dir() / "geometry" / name;
}

std::string check_error(const Triangulation& s, const std::string& source = "t.tri") {
    return test::input_error_of([&] { check_surface(s, source); });
}

TEST(Checks3d, RealCart3dFilesPass) {
    // Volumes as stated in the README, compared to half a unit of their last digit.
    // bullet-components.tri is two closed shells (928 triangles of 3 components, 288 of 2).
    const std::tuple<const char*, double, double, std::size_t> files[] = {
        {"bullet.tri", 24.0406, 0.5e-4, 1},
        {"bullet-components.tri", 25.5531, 0.5e-4, 2},
        {"ellipsoid-binary-le.lr4.tri", 1.99816, 0.5e-5, 1}};
    for (const auto& [name, volume, tolerance, shells] : files) {
        SCOPED_TRACE(name);
        const Triangulation s = read_surface(test::shared_dir() / "data" / "cart3d" / name);
        const SurfaceReport report = check_surface(s, name);
        ASSERT_EQ(report.shells.size(), shells);
        for (const Shell& shell : report.shells) EXPECT_GT(shell.volume, 0.0);
        EXPECT_NEAR(report.total_volume, volume, tolerance);
    }
}

TEST(Checks3d, CubeReport) {
    const SurfaceReport r = check_surface(test::make_cube(Vec3(10, 20, 30), 2.0), "cube");
    ASSERT_EQ(r.shells.size(), 1u);
    EXPECT_EQ(r.shells[0].facets.size(), 12u);
    EXPECT_EQ(r.shells[0].components, (std::vector<std::int32_t>{0}));
    EXPECT_DOUBLE_EQ(r.shells[0].volume, 8.0);
    EXPECT_DOUBLE_EQ(r.total_volume, 8.0);
}

TEST(Checks3d, NonFiniteCoordinate) {
    const Triangulation s = read_surface(data("bad_nonfinite.tri"));
    EXPECT_THAT(check_error(s, "bad_nonfinite.tri"),
                HasSubstr("bad_nonfinite.tri: component 'component_3': triangle 3: vertex 7 has "
                          "a non-finite coordinate (1, nan, 1)"));
}

TEST(Checks3d, RepeatedVertex) {
    Triangulation s = test::make_cube();
    s.facets[3] = {4, 6, 6};
    EXPECT_THAT(check_error(s), HasSubstr("t.tri: component 'cube': triangle 4: vertex 7 "
                                          "appears twice (degenerate)"));
}

TEST(Checks3d, ZeroAreaIsDecidedExactly) {
    Triangulation s = test::make_cube();
    // Exactly collinear: the same rounded third in every coordinate.
    const double third = 1.0 / 3.0;
    s.vertices.push_back(Vec3(third, third, third));
    s.vertices.push_back(Vec3(1, 1, 1));
    s.facets[1] = {0, 8, 9};
    EXPECT_THAT(check_error(s), HasSubstr("component 'cube': triangle 2: has zero area"));
    // One ulp off the line: a real (if thin) triangle, which a tolerance would have rejected;
    // the check moves on to the next problem (the edges are now open).
    s.vertices[8].z() = std::nextafter(third, 1.0);
    const std::string m = check_error(s);
    EXPECT_THAT(m, Not(HasSubstr("zero area")));
    EXPECT_THAT(m, HasSubstr("is open"));
}

TEST(Checks3d, OpenEdge) {
    const Triangulation s = read_surface(data("bad_open.tri"));
    EXPECT_THAT(check_error(s, "bad_open.tri"),
                HasSubstr("bad_open.tri: component 'component_3': triangle 3: edge (6, 7) is "
                          "open (one triangle)"));
}

TEST(Checks3d, NonManifoldEdge) {
    Triangulation s = test::make_cube();
    s.vertices.push_back(Vec3(0.5, -1, -1));
    s.facets.push_back({0, 1, 8});
    s.facet_component.push_back(0);
    EXPECT_THAT(check_error(s), HasSubstr("component 'cube': triangle 1: edge (2, 1) is "
                                          "non-manifold: used by 3 triangles (1, 5, 13)"));
}

TEST(Checks3d, InconsistentOrientationNamesBothTriangles) {
    Triangulation s = test::make_cube();
    s.facets[5] = {0, 4, 5}; // triangle 6 flipped
    EXPECT_THAT(check_error(s), HasSubstr("t.tri: component 'cube': triangles 3 and 6 traverse "
                                          "edge (5, 6) in the same direction"));
    s.components.push_back(Component{2, "lid"});
    s.facet_component[2] = 1;
    EXPECT_THAT(check_error(s), HasSubstr("triangle 3 (component 'lid') and triangle 6 "
                                          "(component 'cube') traverse edge (5, 6)"));
}

TEST(Checks3d, InwardShellNamesItsComponents) {
    const Triangulation s = read_surface(data("bad_inward.tri"));
    EXPECT_THAT(check_error(s, "bad_inward.tri"),
                HasSubstr("bad_inward.tri: shell 1 (components 'component_3', 'component_7', 12 "
                          "triangles from triangle 1) faces inward: enclosed volume -1 < 0"));
}

TEST(Checks3d, SelfIntersectionWithinOneShell) {
    // Corner (1,1,1) of the cube pulled down through the bottom face: the three faces around
    // it now pierce the bottom; the enclosed volume stays positive.
    Triangulation s = test::make_cube();
    s.vertices[6] = Vec3(0.9, 0.9, -0.2);
    const std::string m = check_error(s);
    // Triangle 1 = (1, 3, 2) is the bottom triangle under the corner; triangle 3 = (5, 6, 7)
    // runs from the top edge down to the pulled corner and crosses it.
    EXPECT_THAT(m, HasSubstr("t.tri: component 'cube': triangles 1 and 3 intersect (both in "
                             "shell 1)"));
}

TEST(Checks3d, ShellsOfOneComponentMustNotIntersect) {
    Triangulation s = test::make_cube(Vec3::Zero(), 1.0, "body");
    Triangulation second = test::make_cube(Vec3(0.5, 0.5, 0.5), 1.0, "body");
    // Same component: move the second cube's facets into the first's component.
    const auto offset = static_cast<std::int32_t>(s.vertices.size());
    s.vertices.insert(s.vertices.end(), second.vertices.begin(), second.vertices.end());
    for (auto f : second.facets) {
        for (auto& v : f) v += offset;
        s.facets.push_back(f);
        s.facet_component.push_back(0);
    }
    const std::string m = check_error(s);
    EXPECT_THAT(m, HasSubstr("component 'body': triangles"));
    EXPECT_THAT(m, HasSubstr("they are in shells 1 and 2, which share component(s)"));
}

TEST(Checks3d, ShellsOfDifferentComponentsMayOverlap) {
    Triangulation s = test::make_cube(Vec3::Zero(), 1.0, "body");
    s.append(test::make_cube(Vec3(0.5, 0.5, 0.5), 1.0, "canard", 2));
    const SurfaceReport r = check_surface(s, "t");
    EXPECT_EQ(r.shells.size(), 2u);
    EXPECT_DOUBLE_EQ(r.total_volume, 2.0);
}

TEST(Checks3d, OnlyShellsThatShareAComponentAreTestedAgainstEachOther) {
    // Shell 1 holds components a and b, shell 2 only b (far away), shell 3 only a, overlapping
    // shell 2. Shells 2 and 3 have nothing in common: allowed, though 1 links them.
    Triangulation s = test::make_cube(Vec3::Zero(), 1.0, "a", 1);
    s.components.push_back(Component{2, "b"});
    for (int i = 6; i < 12; ++i) s.facet_component[i] = 1;
    Triangulation two = test::make_cube(Vec3(5, 0, 0), 1.0, "b", 2);
    Triangulation three = test::make_cube(Vec3(5.5, 0.5, 0.5), 1.0, "a", 1);
    for (const Triangulation* part : {&two, &three}) {
        const auto offset = static_cast<std::int32_t>(s.vertices.size());
        s.vertices.insert(s.vertices.end(), part->vertices.begin(), part->vertices.end());
        for (auto f : part->facets) {
            for (auto& v : f) v += offset;
            s.facets.push_back(f);
            s.facet_component.push_back(s.find_component(part->components[0].name));
        }
    }
    EXPECT_EQ(check_surface(s, "t").shells.size(), 3u);
    // Now give shell 3 a facet of component b: shells 2 and 3 share b and overlap.
    s.facet_component[24] = 1;
    EXPECT_THAT(check_error(s), HasSubstr("shells 2 and 3, which share component(s)"));
}

TEST(Checks3d, ShellsTouchingAtAVertexCountAsIntersecting) {
    // Two cubes of one component sharing the corner (1,1,1): a pinched surface.
    Triangulation s = test::make_cube(Vec3::Zero(), 1.0, "body");
    const Triangulation other = test::make_cube(Vec3(1, 1, 1), 1.0, "body");
    const auto offset = static_cast<std::int32_t>(s.vertices.size());
    s.vertices.insert(s.vertices.end(), other.vertices.begin(), other.vertices.end());
    for (auto f : other.facets) {
        for (auto& v : f) v = v == 0 ? 6 : v + offset; // its corner 1 is our corner 7
        s.facets.push_back(f);
        s.facet_component.push_back(0);
    }
    EXPECT_THAT(check_error(s), HasSubstr("intersect: they are in shells 1 and 2"));
    // As separate components (a canard touching the body at a point) it is allowed.
    s.components.push_back(Component{2, "canard"});
    for (std::size_t i = 12; i < 24; ++i) s.facet_component[i] = 1;
    EXPECT_EQ(check_surface(s, "t").shells.size(), 2u);
}

TEST(Checks3d, ContactAtCoincidentVerticesIsAllowedOnlyWhenAskedAndOnlyThere) {
    // Two cubes of one component, one shell, touching along the edge x = y = 1 through
    // distinct vertices at the same points (as the surface union splits a contact edge).
    const Triangulation a = test::make_cube(Vec3::Zero(), 1.0, "body");
    const Triangulation b = test::make_cube(Vec3(1, 1, 0), 1.0, "body");
    Triangulation s = a;
    const auto offset = static_cast<std::int32_t>(s.vertices.size());
    s.vertices.insert(s.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (auto f : b.facets) {
        for (auto& v : f) v += offset;
        s.facets.push_back(f);
        s.facet_component.push_back(0);
    }
    SurfaceCheckOptions contacts;
    contacts.allow_contact_at_coincident_vertices = true;
    EXPECT_THAT(check_error(s), HasSubstr("intersect: they are in shells 1 and 2"));
    EXPECT_EQ(check_surface(s, "t", contacts).shells.size(), 2u);
    // A contact at a point that is a vertex of only one of them is an intersection still:
    // move b half a unit along the edge, so its corners are no vertices of a's.
    Triangulation moved = s;
    for (std::size_t v = static_cast<std::size_t>(offset); v < moved.vertices.size(); ++v)
        moved.vertices[v].z() += 0.5;
    EXPECT_THAT(test::input_error_of([&] { check_surface(moved, "t", contacts); }),
                HasSubstr("intersect"));
    // And a tetrahedron with a vertex at a's corner (1, 1, 1) that reaches into a: its faces
    // meet a's beyond the coincident vertex.
    Triangulation tet = a;
    const auto base = static_cast<std::int32_t>(tet.vertices.size());
    std::array<Vec3, 4> p = {Vec3(1, 1, 1), Vec3(0.5, 0.5, 0.5), Vec3(2, 1.5, 1), Vec3(1.5, 2, 1)};
    if ((p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]) > 0) std::swap(p[2], p[3]);
    tet.vertices.insert(tet.vertices.end(), p.begin(), p.end());
    for (const std::array<std::int32_t, 3>& f :
         {std::array<std::int32_t, 3>{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}) {
        tet.facets.push_back({base + f[0], base + f[1], base + f[2]});
        tet.facet_component.push_back(0);
    }
    EXPECT_THAT(test::input_error_of([&] { check_surface(tet, "t", contacts); }),
                HasSubstr("intersect"));
}

TEST(Checks3d, LargeSphereIsCheckedQuickly) {
    const Triangulation s = test::make_icosphere(7, 2.0, Vec3(1, 2, 3)); // 327,680 triangles
    ASSERT_EQ(s.facet_count(), 327680u);
    const auto start = std::chrono::steady_clock::now();
    const SurfaceReport r = check_surface(s, "sphere");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RecordProperty("check_seconds", std::to_string(seconds));
    std::printf("check_surface on %zu triangles: %.3f s\n", s.facet_count(), seconds);
    ASSERT_EQ(r.shells.size(), 1u);
    EXPECT_NEAR(r.total_volume, 4.0 / 3.0 * std::numbers::pi * 8.0, 1e-3 * 8.0 * 4.2);
    // The RM-1 missile (100k-300k triangles) must check in seconds; generous for a shared CI
    // machine, the measured time is reported above.
    EXPECT_LT(seconds, 20.0);
}

} // namespace
} // namespace cartwheel
