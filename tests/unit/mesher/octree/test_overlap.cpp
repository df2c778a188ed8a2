// Facet-box overlap against CGAL's exact test (random and touching configurations), and the
// region-box test: never misses a box holding a region point, and rejects clear misses.
#include "mesher/octree/overlap.hpp"
#include "octree_test_support.hpp"

#include <random>

#include <gtest/gtest.h>

using namespace cartwheel;
using cartwheel::test::exact_touches;

namespace {

/// Random boxes near the origin and facets around them, some touching, most not.
template <int Dim> void check_random_facets() {
    std::mt19937_64 rng(Dim);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int touching = 0, extra = 0;
    for (int trial = 0; trial < 40000; ++trial) {
        Box<Dim> box;
        const double size = std::ldexp(1.0, -static_cast<int>(rng() % 6));
        for (int a = 0; a < Dim; ++a) {
            box.lo[a] = 0.25 * u(rng);
            box.hi[a] = box.lo[a] + size;
        }
        FacetVertices<Dim> f;
        const double spread = trial % 2 ? 1.5 : 0.3;
        for (auto& v : f)
            for (int a = 0; a < Dim; ++a) v[a] = box.lo[a] + size * 0.5 + spread * u(rng);
        // Snap some vertices onto box planes so that exact touching happens often.
        if (trial % 3 == 0) f[0][0] = box.hi[0];
        if (trial % 5 == 0) f[1][Dim - 1] = box.lo[Dim - 1];
        const bool exact = exact_touches(f, box);
        const bool ours = facet_touches_box<Dim>(f, box);
        if (exact) {
            ++touching;
            ASSERT_TRUE(ours) << "missed a touching facet, trial " << trial;
        } else if (ours) {
            ++extra;
            ASSERT_TRUE(exact_touches(f, box, 1e-7 * size))
                << "far facet reported, trial " << trial;
        }
    }
    EXPECT_GT(touching, 5000);
    EXPECT_LT(extra, 10);
}

} // namespace

TEST(FacetBoxOverlap, NeverMissesAgainstExactTest3d) { check_random_facets<3>(); }

TEST(FacetBoxOverlap, NeverMissesAgainstExactTest2d) { check_random_facets<2>(); }

TEST(FacetBoxOverlap, TouchingAtOnePointEdgeOrFacePlane) {
    const Box<3> box{Vec3(0, 0, 0), Vec3(1, 1, 1)};
    // A vertex at a corner, the triangle otherwise outside.
    EXPECT_TRUE(facet_touches_box<3>({Vec3(1, 1, 1), Vec3(2, 1, 3), Vec3(1, 3, 2)}, box));
    // Lying in the face plane z = 1, overlapping the face.
    EXPECT_TRUE(facet_touches_box<3>({Vec3(0.5, 0.5, 1), Vec3(3, 0.5, 1), Vec3(0.5, 3, 1)}, box));
    // An edge crossing the box edge x = 1, y = 1 at one point, triangle outside otherwise.
    EXPECT_TRUE(facet_touches_box<3>({Vec3(2, 0, 0.5), Vec3(0, 2, 0.5), Vec3(2, 2, 0.5)}, box));
    // Just outside that edge: the same triangle moved by 1e-3 of the box.
    EXPECT_FALSE(
        facet_touches_box<3>({Vec3(2.001, 0, 0.5), Vec3(0, 2.001, 0.5), Vec3(2, 2, 0.5)}, box));
    // A big triangle cutting the box's corner only: the plane x + y + z = 2.9 misses... no,
    // 2.9 < 3 cuts the corner (1, 1, 1); 3.1 passes beyond it.
    EXPECT_TRUE(facet_touches_box<3>({Vec3(2.9, 0, 0), Vec3(0, 2.9, 0), Vec3(0, 0, 2.9)}, box));
    EXPECT_FALSE(facet_touches_box<3>({Vec3(3.1, 0, 0), Vec3(0, 3.1, 0), Vec3(0, 0, 3.1)}, box));
    EXPECT_TRUE(facet_touches_box<3>({Vec3(3, 0, 0), Vec3(0, 3, 0), Vec3(0, 0, 3)}, box));
    // Degenerate (zero-area) facets behave as segments.
    EXPECT_TRUE(
        facet_touches_box<3>({Vec3(-1, 0.5, 0.5), Vec3(2, 0.5, 0.5), Vec3(2, 0.5, 0.5)}, box));
    const Box<2> square{Vec2(0, 0), Vec2(1, 1)};
    EXPECT_TRUE(facet_touches_box<2>({Vec2(1, 1), Vec2(2, 0)}, square));
    EXPECT_TRUE(facet_touches_box<2>({Vec2(2, 0), Vec2(0, 2)}, square));
    EXPECT_FALSE(facet_touches_box<2>({Vec2(2.01, 0), Vec2(0, 2.01)}, square));
}

namespace {

RefineRegion axis_region(RefineRegion::Kind kind, double r0, double r1, double inner) {
    RefineRegion r;
    r.kind = kind;
    r.start = Vec3(-0.5, 0.2, -0.1);
    r.end = Vec3(0.7, -0.3, 0.4);
    r.radius_start = r0;
    r.radius_end = r1;
    r.inner_radius = inner;
    return r;
}

template <int Dim> void check_regions_conservative() {
    std::vector<RefineRegion> regions{axis_region(RefineRegion::Kind::cylinder, 0.3, 0.3, 0.0),
                                      axis_region(RefineRegion::Kind::cone, 0.05, 0.6, 0.0),
                                      axis_region(RefineRegion::Kind::shell, 0.4, 0.4, 0.25)};
    RefineRegion box_region;
    box_region.kind = RefineRegion::Kind::box;
    box_region.lo = Vec3(-0.2, -0.1, Dim == 3 ? -0.3 : 0.0);
    box_region.hi = Vec3(0.3, 0.05, Dim == 3 ? 0.2 : 0.0);
    regions.push_back(box_region);
    if (Dim == 2)
        for (auto& r : regions) {
            r.start.z() = 0.0;
            r.end.z() = 0.0;
        }
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int inside = 0, rejected = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        const RefineRegion& region = regions[static_cast<std::size_t>(trial) % regions.size()];
        Box<Dim> box;
        const double size = 0.02 + 0.3 * (u(rng) + 1.0);
        for (int a = 0; a < Dim; ++a) {
            box.lo[a] = u(rng);
            box.hi[a] = box.lo[a] + size;
        }
        const bool touches = region_touches_box<Dim>(region, box);
        rejected += !touches;
        // Sample the closed box: 7 points per axis, corners and faces included.
        bool sampled_inside = false;
        const int m = 7;
        for (int s = 0; s < (Dim == 3 ? m * m * m : m * m) && !sampled_inside; ++s) {
            Vec3 x = Vec3::Zero();
            int rest = s;
            for (int a = 0; a < Dim; ++a) {
                x[a] = box.lo[a] + (box.hi[a] - box.lo[a]) * (rest % m) / (m - 1);
                rest /= m;
            }
            sampled_inside = region.contains(x);
        }
        if (sampled_inside) {
            ++inside;
            ASSERT_TRUE(touches) << "region " << trial % regions.size() << " missed, trial "
                                 << trial;
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(rejected, 1000);
}

} // namespace

TEST(RegionBoxOverlap, NeverMissesSampledPoints3d) { check_regions_conservative<3>(); }

TEST(RegionBoxOverlap, NeverMissesSampledPoints2d) { check_regions_conservative<2>(); }

TEST(RegionBoxOverlap, TightBesideACylinderAndInsideAShellHole) {
    RefineRegion c;
    c.kind = RefineRegion::Kind::cylinder;
    c.start = Vec3(0, 0, 0);
    c.end = Vec3(10, 0, 0);
    c.radius_start = c.radius_end = 1.0;
    // A box of size 1 whose nearest point is 1.05 from the axis (a centre-sphere bound would
    // accept it: its centre is 1.55 away, its half-diagonal 0.87).
    const Box<3> beside{Vec3(4.0, 1.05, -0.5), Vec3(5.0, 2.05, 0.5)};
    EXPECT_FALSE(region_touches_box<3>(c, beside));
    const Box<3> touching{Vec3(4.0, 1.0, -0.5), Vec3(5.0, 2.0, 0.5)};
    EXPECT_TRUE(region_touches_box<3>(c, touching));
    // A skewed box: corner 0.99 from the axis, centre far.
    const Box<3> corner{Vec3(4.0, 0.7, 0.7), Vec3(6.0, 3.0, 3.0)};
    EXPECT_TRUE(region_touches_box<3>(c, corner));
    const Box<3> past_end{Vec3(10.01, -0.5, -0.5), Vec3(11.0, 0.5, 0.5)};
    EXPECT_FALSE(region_touches_box<3>(c, past_end));
    RefineRegion shell = c;
    shell.kind = RefineRegion::Kind::shell;
    shell.inner_radius = 0.8;
    const Box<3> hole{Vec3(4.0, -0.5, -0.5), Vec3(5.0, 0.5, 0.5)}; // corners 0.71 from axis
    EXPECT_FALSE(region_touches_box<3>(shell, hole));
    EXPECT_TRUE(region_touches_box<3>(c, hole));
}
