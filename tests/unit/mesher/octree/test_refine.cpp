// build_octree on spheres (3D), a circle and a NACA 0012 (2D): completeness, 2:1 balance by
// brute force, facet lists against CGAL's exact test, surface and feature levels, buffer
// layers, refinement regions, determinism across thread counts, the bit budget.
#include "mesher/octree/balance.hpp"
#include "mesher/octree/overlap.hpp"
#include "mesher/octree/refine.hpp"
#include "octree_test_support.hpp"
#include "tests/support/input_error.hpp"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

using namespace cartwheel;
using cartwheel::test::brute_force_faces;
using cartwheel::test::exact_touches;
using cartwheel::test::recipe;

namespace {

template <int Dim> RefineRequest<Dim> uniform_request(const Surface<Dim>& s, int max_level) {
    RefineRequest<Dim> r;
    r.facet_max_level.assign(s.facet_count(), max_level);
    return r;
}

template <int Dim> FacetVertices<Dim> facet(const Surface<Dim>& s, std::size_t f) {
    FacetVertices<Dim> v;
    for (std::size_t i = 0; i < Dim; ++i)
        v[i] = s.vertices[static_cast<std::size_t>(s.facets[f][i])];
    return v;
}

template <int Dim> void expect_complete_and_balanced(const RefinedOctree<Dim>& o) {
    ASSERT_EQ(o.tree.check(true), "");
    ASSERT_EQ(o.facet_offsets.size(), o.tree.size() + 1);
    int worst = 0;
    for (const auto& p : brute_force_faces(o.tree))
        worst = std::max(worst, std::abs(o.tree.level(p.i) - o.tree.level(p.j)));
    EXPECT_LE(worst, 1) << "2:1 face rule broken";
    EXPECT_TRUE(is_face_balanced(o.tree));
}

/// Every facet whose closed simplex meets the closed leaf box (exactly, CGAL) is listed; every
/// listed facet passes within 1e-7 of the leaf size. Returns the number of touched leaves.
template <int Dim> std::size_t expect_facet_lists_exact(const Grid<Dim>& grid,
                                                        const Surface<Dim>& s,
                                                        const RefinedOctree<Dim>& o) {
    std::size_t touched = 0;
    for (std::size_t i = 0; i < o.tree.size(); ++i) {
        const Box<Dim> box = grid.cell_box(o.tree.key(i));
        const double h = (box.hi - box.lo).maxCoeff();
        const auto listed = o.facets_of(i);
        EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end()));
        for (std::int32_t f : listed)
            EXPECT_TRUE(exact_touches(facet(s, static_cast<std::size_t>(f)), box, 1e-7 * h))
                << "leaf " << i << " lists far facet " << f;
        std::size_t exact = 0;
        for (std::size_t f = 0; f < s.facet_count(); ++f) {
            const auto v = facet(s, f);
            bool near = true;
            for (int a = 0; a < Dim; ++a) {
                double lo = v[0][a], hi = v[0][a];
                for (const auto& p : v) {
                    lo = std::min(lo, p[a]);
                    hi = std::max(hi, p[a]);
                }
                near = near && hi >= box.lo[a] && lo <= box.hi[a];
            }
            if (!near || !exact_touches(v, box)) continue;
            ++exact;
            EXPECT_TRUE(
                std::binary_search(listed.begin(), listed.end(), static_cast<std::int32_t>(f)))
                << "leaf " << i << " misses facet " << f;
        }
        touched += exact > 0;
    }
    return touched;
}

/// Unit normal turn by more than `deg` among the facets of a list (test's own computation).
template <int Dim>
bool turns(const Surface<Dim>& s, std::span<const std::int32_t> facets, double deg) {
    std::vector<Vec<Dim>> n;
    for (std::int32_t f : facets) {
        const auto v = facet(s, static_cast<std::size_t>(f));
        Vec<Dim> m;
        if constexpr (Dim == 3)
            m = (v[1] - v[0]).cross(v[2] - v[0]);
        else
            m = Vec2(v[1].y() - v[0].y(), v[0].x() - v[1].x());
        n.push_back(m.normalized());
    }
    for (std::size_t i = 0; i < n.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (std::acos(std::clamp(n[i].dot(n[j]), -1.0, 1.0)) > deg * std::numbers::pi / 180.0)
                return true;
    return false;
}

/// Around every touched leaf of level T, the cells within `layers` parent-sized cells of its
/// parent are refined to at least T (no leaf of level < T contains them).
template <int Dim> void expect_buffers(const RefinedOctree<Dim>& o, int layers) {
    const KeySpace<Dim>& keys = o.tree.keys();
    std::size_t checked = 0;
    for (std::size_t i = 0; i < o.tree.size(); ++i) {
        if (o.facets_of(i).empty() || o.tree.level(i) == 0) continue;
        const CellKey<Dim> parent = o.tree.key(i).parent();
        std::array<int, Dim> off;
        off.fill(-layers);
        while (true) {
            if (const auto n = keys.offset_neighbour(parent, off)) {
                ASSERT_EQ(o.tree.find(*n), LinearOctree<Dim>::npos)
                    << "buffer cell left at level " << n->level << " beside leaf " << i;
                ++checked;
            }
            std::size_t a = 0;
            for (; a < Dim; ++a) {
                if (++off[a] <= layers) break;
                off[a] = -layers;
            }
            if (a == Dim) break;
        }
    }
    EXPECT_GT(checked, 0u);
}

Triangulation sphere(int subdivisions) {
    return build_surface_3d(recipe("shape = 'sphere'\nradius = 0.5\ncentre = [0.03, -0.02, 0.01]\n"
                                   "subdivisions = " +
                                   std::to_string(subdivisions) + "\n"));
}

} // namespace

TEST(BuildOctree, SphereLevelsBalanceFacetListsBuffers) {
    const Triangulation s = sphere(3);
    const Grid<3> grid(Vec3(-1, -1, -1), Vec3(1, 1, 1), {1, 1, 1});
    RefineRequest<3> request = uniform_request(s, 5);
    request.feature_levels = 0;
    const RefinedOctree<3> o = build_octree(grid, s, request);
    expect_complete_and_balanced(o);
    const std::size_t touched = expect_facet_lists_exact(grid, s, o);
    EXPECT_GT(touched, 500u);
    const auto counts = o.tree.level_counts();
    EXPECT_EQ(counts.size(), 6u); // nothing beyond max level without feature levels
    for (std::size_t i = 0; i < o.tree.size(); ++i)
        if (!o.facets_of(i).empty()) {
            ASSERT_EQ(o.tree.level(i), 5) << "touched leaf " << i;
        }
    expect_buffers(o, 1);
    EXPECT_GT(counts[3] + counts[2], 0u); // the mesh does coarsen away from the sphere
}

TEST(BuildOctree, TwoBufferLayersAndMinLevel) {
    const Triangulation s = sphere(2);
    const Grid<3> grid(Vec3(-1, -1, -1), Vec3(1, 1, 1), {1, 1, 1});
    RefineRequest<3> request = uniform_request(s, 5);
    request.buffer_layers = 2;
    request.feature_levels = 0;
    const RefinedOctree<3> o = build_octree(grid, s, request);
    expect_complete_and_balanced(o);
    expect_buffers(o, 2);
    // A min level above max level refines the cut cells to it.
    request.buffer_layers = 0;
    request.component_min_level = {6};
    const RefinedOctree<3> finer = build_octree(grid, s, request);
    for (std::size_t i = 0; i < finer.tree.size(); ++i)
        if (!finer.facets_of(i).empty()) {
            ASSERT_EQ(finer.tree.level(i), 6);
        }
}

TEST(BuildOctree, FeatureLevelsWhereNormalsTurn) {
    const Triangulation s = sphere(1); // 80 facets: neighbours' normals differ by ~ 20 deg
    const Grid<3> grid(Vec3(-1, -1, -1), Vec3(1, 1, 1), {1, 1, 1});
    RefineRequest<3> request = uniform_request(s, 4);
    request.feature_levels = 2;
    const RefinedOctree<3> o = build_octree(grid, s, request);
    expect_complete_and_balanced(o);
    expect_facet_lists_exact(grid, s, o);
    std::size_t deepest = 0;
    for (std::size_t i = 0; i < o.tree.size(); ++i) {
        const auto f = o.facets_of(i);
        if (f.empty()) continue;
        const int level = o.tree.level(i);
        ASSERT_GE(level, 4);
        ASSERT_LE(level, 6);
        // A touched leaf short of max + feature_levels sees no turn (else it would refine).
        if (level < 6) {
            ASSERT_FALSE(turns(s, f, 10.0)) << "leaf " << i;
        }
        deepest += level == 6;
    }
    EXPECT_GT(deepest, 100u);
    // A larger angle than the facets' turn: no feature refinement at all.
    request.feature_angle_deg = 60.0;
    EXPECT_EQ(build_octree(grid, s, request).tree.level_counts().size(), 5u);
}

TEST(BuildOctree, RegionsAreHonoured) {
    const Triangulation s =
        build_surface_3d(recipe("shape = 'sphere'\nradius = 0.2\nsubdivisions = 2\n"));
    const Grid<3> grid(Vec3(-8, -8, -8), Vec3(8, 8, 8), {1, 1, 1});
    RefineRequest<3> request = uniform_request(s, 7);
    std::vector<RefineRegion> regions(3);
    regions[0].kind = RefineRegion::Kind::cone;
    regions[0].start = Vec3(-0.3, 0, 0);
    regions[0].end = Vec3(1.9, 0.1, 0.2);
    regions[0].radius_start = 0.1;
    regions[0].radius_end = 1.2;
    regions[0].level = 5;
    regions[1].kind = RefineRegion::Kind::shell;
    regions[1].start = Vec3(0.2, 0, 0);
    regions[1].end = Vec3(3.0, 0, 0);
    regions[1].inner_radius = 1.5;
    regions[1].radius_start = regions[1].radius_end = 1.8;
    regions[1].level = 6;
    regions[2].kind = RefineRegion::Kind::box;
    regions[2].lo = Vec3(-1.9, -1.9, -1.9);
    regions[2].hi = Vec3(-1.2, -0.5, 1.0);
    regions[2].level = 6;
    for (const auto& r : regions) request.regions.push_back(region_request<3>(r));
    const RefinedOctree<3> o = build_octree(grid, s, request);
    expect_complete_and_balanced(o);
    std::vector<std::size_t> coarser(regions.size(), 0);
    for (std::size_t i = 0; i < o.tree.size(); ++i) {
        const Box<3> box = grid.cell_box(o.tree.key(i));
        for (std::size_t k = 0; k < regions.size(); ++k) {
            bool inside = false;
            for (int p = 0; p < 125 && !inside; ++p) {
                Vec3 x;
                for (int a = 0, rest = p; a < 3; ++a, rest /= 5)
                    x[a] = box.lo[a] + (box.hi[a] - box.lo[a]) * (rest % 5) / 4.0;
                inside = regions[k].contains(x);
            }
            if (inside) {
                ASSERT_GE(o.tree.level(i), regions[k].level) << "region " << k << " leaf " << i;
            } else if (o.tree.level(i) < regions[k].level) {
                ++coarser[k];
            }
        }
    }
    for (std::size_t k = 0; k < coarser.size(); ++k)
        EXPECT_GT(coarser[k], 0u) << "region " << k << " swallows the domain"; // levels: see below
    // The shell's hole, three level-5 cells from its inner wall, stays at the cone's level.
    const auto hole = grid.key_at(Vec3(1.6, 0.01, 0.01), 6);
    ASSERT_TRUE(hole);
    const std::size_t leaf = o.tree.find(*hole);
    ASSERT_NE(leaf, LinearOctree<3>::npos) << "the shell's hole is refined";
    EXPECT_EQ(o.tree.level(leaf), 5);
}

TEST(BuildOctree, CircleAndNacaQuadtrees) {
    const Polyline circle = build_surface_2d(
        recipe("shape = 'circle'\nradius = 0.5\ncentre = [0.01, 0.02]\nsegments = 300\n"));
    const Grid<2> grid(Vec2(-1, -1), Vec2(1, 1), {1, 1});
    RefineRequest<2> request = uniform_request(circle, 7);
    request.feature_levels = 0;
    const RefinedOctree<2> o = build_octree(grid, circle, request);
    expect_complete_and_balanced(o);
    EXPECT_GT(expect_facet_lists_exact(grid, circle, o), 200u);
    for (std::size_t i = 0; i < o.tree.size(); ++i)
        if (!o.facets_of(i).empty()) {
            ASSERT_EQ(o.tree.level(i), 7);
        }
    expect_buffers(o, 1);

    const Polyline naca =
        build_surface_2d(recipe("shape = 'naca4'\ndigits = '0012'\npoints_per_side = 200\n"));
    const Grid<2> wide(Vec2(-1.0, -1.5), Vec2(2.0, 1.5), {2, 2});
    RefineRequest<2> r = uniform_request(naca, 6);
    r.feature_levels = 2;
    const RefinedOctree<2> a = build_octree(wide, naca, r);
    expect_complete_and_balanced(a);
    expect_facet_lists_exact(wide, naca, a);
    bool trailing_edge_deepest = false;
    for (std::size_t i = 0; i < a.tree.size(); ++i) {
        const auto f = a.facets_of(i);
        if (f.empty()) continue;
        if (a.tree.level(i) < 8) {
            ASSERT_FALSE(turns(naca, f, 10.0));
        }
        const Box<2> box = wide.cell_box(a.tree.key(i));
        if (a.tree.level(i) == 8 && box.lo.x() <= 1.0 && box.hi.x() >= 1.0)
            trailing_edge_deepest = true;
    }
    EXPECT_TRUE(trailing_edge_deepest);
}

TEST(BuildOctree, SameResultOnOneAndTwoThreads) {
    const Triangulation s = sphere(3);
    const Grid<3> grid(Vec3(-1, -1, -1.2), Vec3(1.3, 1, 1), {2, 1, 1});
    RefineRequest<3> request = uniform_request(s, 5);
    RefinedOctree<3> one = [&] {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        return build_octree(grid, s, request);
    }();
    const RefinedOctree<3> two = build_octree(grid, s, request);
    EXPECT_TRUE(std::equal(one.tree.codes().begin(), one.tree.codes().end(),
                           two.tree.codes().begin(), two.tree.codes().end()));
    EXPECT_EQ(one.facet_offsets, two.facet_offsets);
    EXPECT_EQ(one.facet_indices, two.facet_indices);
}

TEST(BuildOctree, LevelsBeyondTheKeyBudgetAreInputErrors) {
    const Triangulation s = sphere(0);
    const Grid<3> grid(Vec3(-1, -1, -1), Vec3(3, 1, 1), {2, 1, 1});
    const std::string message =
        cartwheel::test::input_error_of([&] { build_octree(grid, s, uniform_request(s, 21)); });
    EXPECT_THAT(message,
                ::testing::HasSubstr("domain: root_cells [2, 1, 1] leave levels up to 20"));
    EXPECT_THAT(message, ::testing::HasSubstr("geometry.component.sphere.max_level"));
    RefineRequest<3> bad = uniform_request(s, 3);
    bad.facet_max_level.pop_back();
    EXPECT_THROW(build_octree(grid, s, bad), std::invalid_argument);
}
