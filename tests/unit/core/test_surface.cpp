#include "common/core/error.hpp"
#include "common/geometry/surface.hpp"

#include <cmath>

#include <gtest/gtest.h>

using namespace cartwheel;

namespace {
Triangulation unit_cube(Vec3 offset) {
    Triangulation t;
    for (int i = 0; i < 8; ++i)
        t.vertices.push_back(offset + Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    // Two outward triangles per face.
    t.facets = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    t.facet_component.assign(12, 0);
    t.components = {{1, "cube"}};
    return t;
}
} // namespace

TEST(Surface, CubeVolumeIsExactFarFromOrigin) {
    EXPECT_EQ(enclosed_volume(unit_cube(Vec3(0, 0, 0))), 1.0);
    // Far from the origin the sum relative to a surface vertex keeps the volume exact.
    EXPECT_EQ(enclosed_volume(unit_cube(Vec3(1e6, -3e6, 2e5))), 1.0);
}

TEST(Surface, AppendKeepsComponentsApart) {
    Triangulation a = unit_cube(Vec3(0, 0, 0));
    Triangulation b = unit_cube(Vec3(3, 0, 0));
    b.components[0].name = "other";
    a.append(b);
    EXPECT_EQ(a.components.size(), 2u);
    // One reference point for both shells: exact to round-off, not bit for bit.
    EXPECT_NEAR(enclosed_volume(a, 1), 1.0, 1e-14);
    EXPECT_NEAR(enclosed_volume(a), 2.0, 1e-14);
    EXPECT_EQ(bounds(a).hi.x(), 4.0);
    EXPECT_THROW(a.append(b), InputError);
}

TEST(Surface, PolylineAreaCounterClockwisePositive) {
    Polyline p;
    p.vertices = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)};
    p.facets = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    p.facet_component.assign(4, 0);
    p.components = {{1, "box"}};
    EXPECT_EQ(enclosed_volume(p), 2.0);
}
