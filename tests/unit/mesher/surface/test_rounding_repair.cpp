// repair_rounding (mesher/surface/rounding_repair.hpp) on hand-made degenerate surfaces: a cube
// with a zero-area cap, with two coincident vertices on a split edge, a loop with a
// zero-length segment and a loop flattened onto a line. Each repair must leave a valid
// surface with the same enclosed volume and no change elsewhere.
#include "mesher/surface/rounding_repair.hpp"

#include "common/core/error.hpp"
#include "common/geometry/checks.hpp"
#include "tests/support/fpe.hpp"

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using surface_detail::RoundingRepair;

/// The repair with every vertex an input vertex (1: new) and snapping off unless asked.
template <int Dim>
RoundingRepair repair_rounding(Surface<Dim>& s, bool snap = false, std::vector<char> rounded = {}) {
    return surface_detail::repair_rounding(s, rounded, snap);
}

/// The unit cube [0, 2]^3 (12 outward triangles), component "cube".
Triangulation cube() {
    Triangulation s;
    for (int i = 0; i < 8; ++i)
        s.vertices.emplace_back(2.0 * (i & 1), 2.0 * ((i >> 1) & 1), 2.0 * ((i >> 2) & 1));
    // Faces as quads (outward, counter-clockwise seen from outside), two triangles each.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        s.facets.push_back({q[0], q[1], q[2]});
        s.facets.push_back({q[0], q[2], q[3]});
    }
    s.facet_component.assign(s.facets.size(), 0);
    s.components.push_back(Component{1, "cube"});
    return s;
}

/// Splits the edge (p, q) of `s` at a new vertex at `at`: each triangle on it becomes two.
std::int32_t split_edge(Triangulation& s, std::int32_t p, std::int32_t q, const Vec3& at) {
    const auto m = static_cast<std::int32_t>(s.vertices.size());
    s.vertices.push_back(at);
    const std::size_t n = s.facets.size();
    for (std::size_t f = 0; f < n; ++f)
        for (int k = 0; k < 3; ++k) {
            const std::int32_t a = s.facets[f][k], b = s.facets[f][(k + 1) % 3];
            if ((a == p && b == q) || (a == q && b == p)) {
                const std::int32_t c = s.facets[f][(k + 2) % 3];
                s.facets[f] = {a, m, c};
                s.facets.push_back({m, b, c});
                s.facet_component.push_back(s.facet_component[f]);
                break;
            }
        }
    return m;
}

template <int Dim> SurfaceReport checked(const Surface<Dim>& s) {
    test::FpeTrapsOff traps;
    return check_surface(s, "repaired");
}

TEST(RoundingRepair3d, ValidSurfaceIsUntouched) {
    Triangulation s = cube();
    const Triangulation before = s;
    const auto r = repair_rounding(s);
    EXPECT_EQ(r.degenerate, 0u);
    EXPECT_FALSE(r.acted());
    EXPECT_EQ(s.vertices, before.vertices);
    EXPECT_EQ(s.facets, before.facets);
}

TEST(RoundingRepair3d, CapIsRemovedByAFlipThatSplitsItsNeighbour) {
    // The edge (0, 3) is the diagonal of the bottom face z = 0: triangles (0, 2, 3) and
    // (0, 3, 1). A vertex m at its midpoint joined to 0 and 3 by a zero-area cap (m, 0, 3)
    // in place of (0, 3, 1)'s side: (0, 2, 3) is split at m, and the cap closes the gap.
    Triangulation s = cube();
    const auto m = static_cast<std::int32_t>(s.vertices.size());
    s.vertices.emplace_back(1.0, 1.0, 0.0);
    s.facets[0] = {0, 2, m};
    s.facets.push_back({m, 2, 3});
    s.facets.push_back({m, 3, 0}); // the cap: m lies on (3, 0); (0, 3, 1) is its neighbour
    s.facet_component.resize(s.facets.size(), 0);
    s.components.push_back(Component{2, "other"});
    s.facet_component.back() = 1; // the cap's component must not survive: it has no area
    {
        test::FpeTrapsOff traps;
        EXPECT_THROW(check_surface(s, "capped"), InputError);
    }
    const double volume = enclosed_volume(s);
    const auto r = repair_rounding(s);
    EXPECT_EQ(r.degenerate, 1u);
    EXPECT_EQ(r.flips, 1u);
    EXPECT_EQ(r.collapses, 0u);
    EXPECT_EQ(r.left, 0u);
    const SurfaceReport report = checked(s);
    EXPECT_EQ(report.shells.size(), 1u);
    EXPECT_DOUBLE_EQ(report.total_volume, volume);
    EXPECT_DOUBLE_EQ(report.total_volume, 8.0);
    for (std::int32_t c : s.facet_component) EXPECT_EQ(c, 0);
    EXPECT_EQ(s.facets.size(), 14u);
}

TEST(RoundingRepair3d, CoincidentVerticesAreMerged) {
    // The edge (0, 1) split at a vertex placed on vertex 1 (rounding two points to one).
    Triangulation s = cube();
    split_edge(s, 0, 1, s.vertices[1]);
    ASSERT_EQ(s.facets.size(), 14u);
    const auto r = repair_rounding(s);
    EXPECT_EQ(r.degenerate, 2u);
    EXPECT_EQ(r.collapses, 1u);
    EXPECT_EQ(r.left, 0u);
    EXPECT_EQ(s.facets.size(), 12u);
    EXPECT_EQ(s.vertices.size(), 8u);
    EXPECT_DOUBLE_EQ(checked(s).total_volume, 8.0);
}

TEST(RoundingRepair3d, NewVertexWithinRoundOffIsSnappedOnlyWhenAsked) {
    // The edge (0, 2) split at a new vertex one ulp from vertex 2 (0, 2, 0): a triangle pair of
    // sub-round-off size that rounding could have folded.
    Triangulation s = cube();
    const std::int32_t m = split_edge(s, 0, 2, Vec3(0.0, std::nextafter(2.0, 0.0), 0.0));
    std::vector<char> rounded(s.vertices.size(), 0);
    rounded[static_cast<std::size_t>(m)] = 1;
    Triangulation exact_only = s;
    const auto r0 = repair_rounding(exact_only, false, rounded);
    EXPECT_FALSE(r0.acted());
    EXPECT_EQ(exact_only.facets, s.facets);
    const auto r = repair_rounding(s, true, rounded);
    EXPECT_EQ(r.snaps, 1u);
    EXPECT_EQ(r.largest_snap, 2.0 - std::nextafter(2.0, 0.0));
    EXPECT_EQ(s.facets.size(), 12u);
    EXPECT_EQ(s.vertices.size(), 8u);
    EXPECT_DOUBLE_EQ(checked(s).total_volume, 8.0);
}

TEST(RoundingRepair3d, WhatCannotBeRepairedIsLeftForTheCheck) {
    // A tetrahedron flattened onto a line: every triangle degenerate, no operation applies.
    Triangulation s;
    s.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
    s.facets = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    s.facet_component.assign(4, 0);
    s.components.push_back(Component{1, "flat"});
    const auto r = repair_rounding(s);
    EXPECT_EQ(r.degenerate, 4u);
    EXPECT_GT(r.left, 0u);
}

Polyline square(double size) {
    Polyline s;
    s.vertices = {Vec2(0, 0), Vec2(size, 0), Vec2(size, size), Vec2(0, size)};
    s.facets = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    s.facet_component.assign(4, 0);
    s.components.push_back(Component{1, "square"});
    return s;
}

TEST(RoundingRepair2d, ZeroLengthSegmentIsRemoved) {
    Polyline s = square(1.0);
    // A vertex rounded onto (1, 0): segments (1, 0)-(1, 0) of zero length.
    s.vertices.emplace_back(1.0, 0.0);
    s.facets[1] = {4, 2};
    s.facets.insert(s.facets.begin() + 1, {1, 4});
    s.facet_component.push_back(0);
    const auto r = repair_rounding(s);
    EXPECT_EQ(r.degenerate, 1u);
    EXPECT_EQ(r.collapses, 1u);
    EXPECT_EQ(s.facets.size(), 4u);
    EXPECT_DOUBLE_EQ(checked(s).total_volume, 1.0);
}

TEST(RoundingRepair2d, FlattenedLoopIsRemoved) {
    Polyline s = square(1.0);
    // A second loop whose three points rounded onto one line (a sliver of area below round-off).
    s.vertices.insert(s.vertices.end(), {Vec2(3, 0), Vec2(4, 0), Vec2(5, 0)});
    s.facets.insert(s.facets.end(), {{4, 5}, {5, 6}, {6, 4}});
    s.facet_component.resize(7, 0);
    const auto r = repair_rounding(s);
    EXPECT_EQ(r.loops_removed, 1u);
    EXPECT_EQ(s.facets.size(), 4u);
    EXPECT_DOUBLE_EQ(checked(s).total_volume, 1.0);
}

} // namespace
} // namespace cartwheel
