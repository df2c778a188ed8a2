// Point classifiers: random points against a sphere, overlapping shells, RM-1 against CGAL's
// exact Side_of_triangle_mesh, lattice points on and near the surface, 2D exact parity.
// No FpeTrapsOff around the classifiers: they must be safe with traps enabled.
#include "mesher/surface/inside.hpp"

#include "common/config/toml_table.hpp"
#include "common/shapes/airfoils.hpp"
#include "common/shapes/recipe.hpp"
#include "common/shapes/solids.hpp"
#include "mesher/surface/union.hpp"
#include "tests/unit/mesher/surface/cgal_reference.hpp"
#include "tests/unit/mesher/surface/spheres.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace cartwheel {
namespace {

using test::sphere;

/// The closed cube [lo, hi]^3 as 12 outward triangles.
Triangulation cube(double lo, double hi) {
    Triangulation t;
    t.components.push_back({1, "cube"});
    for (int i = 0; i < 8; ++i)
        t.vertices.emplace_back(i & 1 ? hi : lo, i & 2 ? hi : lo, i & 4 ? hi : lo);
    t.facets = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    t.facet_component.assign(12, 0);
    return t;
}

TEST(InsideTest3, RandomPointsAgainstASphere) {
    const double r = 0.5;
    const Triangulation s = sphere("s", Vec3(0.1, -0.2, 0.3), r, 4);
    const InsideTest3 test(s);
    EXPECT_EQ(test.shell_count(), 1u);
    EXPECT_GT(enclosed_volume(s), 0.0);
    // The polyhedron lies between the sphere and the ball of radius r cos(edge angle);
    // for 4 subdivisions the faces are within 0.004 r of the sphere. Margin 0.01 r.
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Vec3> points;
    std::vector<int> expected;
    while (points.size() < 20000) {
        const Vec3 p = Vec3(u(rng), u(rng), u(rng));
        const double rho = p.norm();
        if (std::abs(rho - r) < 0.01 * r) continue;
        points.push_back(p + Vec3(0.1, -0.2, 0.3));
        expected.push_back(rho < r ? 1 : 0);
    }
    const std::vector<InsideVote> votes = test.classify(points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        ASSERT_TRUE(votes[i].certain) << i;
        ASSERT_EQ(votes[i].inside, expected[i] == 1) << i;
        ASSERT_EQ(test.inside(points[i]), expected[i] == 1) << i;
    }
}

TEST(InsideTest3, InsideTheUnionOfOverlappingShells) {
    Triangulation s = sphere("a", Vec3(0, 0, 0), 0.5, 3);
    s.append(sphere("b", Vec3(0.6, 0, 0), 0.5, 3));
    const InsideTest3 raw(s);
    EXPECT_EQ(raw.shell_count(), 2u);
    const InsideTest3 merged(surface_union(s));
    EXPECT_EQ(merged.shell_count(), 1u);
    for (const InsideTest3* t : {&raw, &merged}) {
        const InsideVote lens = t->classify(Vec3(0.3, 0.01, 0.02)); // in both spheres
        EXPECT_TRUE(lens.inside);
        EXPECT_TRUE(lens.certain);
        EXPECT_TRUE(t->inside(Vec3(-0.3, 0, 0)));
        EXPECT_TRUE(t->inside(Vec3(0.9, 0, 0)));
        EXPECT_FALSE(t->inside(Vec3(0.3, 0.45, 0)));
        EXPECT_FALSE(t->inside(Vec3(2.0, 0, 0)));
    }
}

TEST(InsideTest3, Rm1AgainstExactSideAndThroughput) {
    toml::table doc = TomlTable::parse_text("shape = \"missile\"\n", "recipe.toml");
    TomlTable root(doc, "");
    const Triangulation m = build_surface_3d(parse_shape_recipe(root));
    const Triangulation u = surface_union(m);
    const test::ExactSide3 exact(u);
    const InsideTest3 test(u);

    // A point inside each component's exposed part: the mean of its output vertices away from
    // the body axis (fins are symmetric plates), and the body axis.
    for (std::size_t c = 0; c < u.components.size(); ++c) {
        Vec3 sum = Vec3::Zero();
        int count = 0;
        for (std::size_t f = 0; f < u.facets.size(); ++f)
            if (u.facet_component[f] == static_cast<int>(c))
                for (std::int32_t v : u.facets[f]) {
                    const Vec3& p = u.vertices[v];
                    if (u.components[c].name == "body" || std::hypot(p.y(), p.z()) > 0.7) {
                        sum += p;
                        ++count;
                    }
                }
        Vec3 p = sum / count;
        if (u.components[c].name == "body") p = Vec3(10.0, 0.0, 0.0);
        ASSERT_EQ(exact.side(p), 1) << u.components[c].name;
        const InsideVote v = test.classify(p);
        EXPECT_TRUE(v.inside && v.certain) << u.components[c].name;
    }

    // Random points in the missile's bounding box (none takes the outside-the-box shortcut).
    const Bounds<3> box = bounds(u);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Vec3> points(200000);
    for (auto& p : points)
        p = box.lo + Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.hi - box.lo);
    tbb::task_arena two(2);
    std::vector<InsideVote> votes;
    const auto start = std::chrono::steady_clock::now();
    two.execute([&] { votes = test.classify(points); });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("RM-1 inside test: %zu points in %.3f s on 2 threads: %.3g points/s\n",
                points.size(), seconds, static_cast<double>(points.size()) / seconds);
    std::size_t uncertain = 0, inside = 0;
    for (std::size_t i = 0; i < points.size(); i += 1) {
        if (!votes[i].certain) {
            ++uncertain;
            continue;
        }
        inside += votes[i].inside;
        if (i % 10 == 0 || votes[i].inside) { // the exact reference is slow: a sample
            ASSERT_EQ(votes[i].inside, exact.side(points[i]) == 1) << points[i].transpose();
        }
    }
    EXPECT_GT(inside, 1000u);
    EXPECT_LT(uncertain, points.size() / 1000);
}

TEST(InsideTest3, LatticePointsOnAndNearTheSurface) {
    // A cube whose faces lie on lattice planes: lattice points on faces, edges and corners
    // must come back uncertain (never a wrong certain answer); all others certain and right.
    const Triangulation c = cube(-0.5, 0.5);
    const InsideTest3 test(c);
    const double h = 0.125;
    std::size_t on_surface = 0;
    for (int i = -6; i <= 6; ++i)
        for (int j = -6; j <= 6; ++j)
            for (int k = -6; k <= 6; ++k) {
                const Vec3 p(i * h, j * h, k * h);
                const int m = std::max({std::abs(i), std::abs(j), std::abs(k)});
                const InsideVote v = test.classify(p);
                if (m == 4) {
                    ++on_surface;
                    EXPECT_FALSE(v.certain) << p.transpose();
                    continue;
                }
                EXPECT_TRUE(v.certain) << p.transpose();
                EXPECT_EQ(v.inside, m < 4) << p.transpose();
            }
    EXPECT_EQ(on_surface, 9u * 9u * 9u - 7u * 7u * 7u);
    // Just off a face, an edge, a corner: certain and right.
    for (double e : {1e-3, -1e-3}) {
        EXPECT_EQ(test.classify(Vec3(0.5 + e, 0.1, 0.2)).inside, e < 0);
        EXPECT_EQ(test.classify(Vec3(0.5 + e, 0.5 + e, 0.2)).inside, e < 0);
        EXPECT_EQ(test.classify(Vec3(0.5 + e, 0.5 + e, 0.5 + e)).inside, e < 0);
        EXPECT_TRUE(test.classify(Vec3(0.5 + e, 0.5 + e, 0.5 + e)).certain);
    }

    // Cell centres of a lattice about a sphere, in the band within two cells of it: every
    // certain answer agrees with the exact side; points exactly on the surface are uncertain.
    const Triangulation s = sphere("s", Vec3(0, 0, 0), 0.5, 4);
    const InsideTest3 ts(s);
    const test::ExactSide3 exact(s);
    const double g = 1.0 / 64.0;
    std::size_t band = 0, uncertain = 0;
    for (int i = -40; i < 40; ++i)
        for (int j = -40; j < 40; ++j)
            for (int k = -40; k < 40; ++k) {
                const Vec3 p((i + 0.5) * g, (j + 0.5) * g, (k + 0.5) * g);
                if (std::abs(p.norm() - 0.5) > 2.0 * g) continue;
                ++band;
                const InsideVote v = ts.classify(p);
                const int side = exact.side(p);
                if (!v.certain) {
                    ++uncertain;
                    continue;
                }
                ASSERT_NE(side, 0) << p.transpose();
                ASSERT_EQ(v.inside, side == 1) << p.transpose();
            }
    EXPECT_GT(band, 10000u);
    EXPECT_LT(uncertain, band / 100);
    // Sphere vertices themselves (on the surface): uncertain.
    for (std::size_t v = 0; v < s.vertices.size(); v += 97)
        EXPECT_FALSE(ts.classify(s.vertices[v]).certain);
}

TEST(InsideTest3, RejectsBadOptions) {
    const Triangulation c = cube(0, 1);
    EXPECT_THROW(InsideTest3(c, InsideOptions{0, 3}), InputError);
    EXPECT_THROW(InsideTest3(c, InsideOptions{5, 3}), InputError);
    EXPECT_THROW(InsideTest3(Triangulation{}), InputError);
}

TEST(InsideTest2, ExactParityForCirclesAirfoilAndFlap) {
    Naca4Spec main_spec;
    set_naca4_digits(main_spec, "0012");
    Naca4Spec flap_spec;
    flap_spec.name = "flap";
    set_naca4_digits(flap_spec, "0012");
    flap_spec.chord = 0.3;
    flap_spec.leading_edge = Vec2(0.85, -0.01);
    flap_spec.pitch = -20.0;
    Polyline s = make_naca4(main_spec);
    s.append(make_naca4(flap_spec));
    CircleSpec circle;
    circle.name = "circle";
    circle.centre = Vec2(2.0, 0.0);
    circle.radius = 0.25;
    s.append(make_circle(circle));
    for (const Polyline& p : {s, surface_union(s)}) {
        const InsideTest2 test(p);
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> x(-0.2, 2.4), y(-0.3, 0.3);
        std::vector<Vec2> points(5000);
        for (auto& q : points) q = Vec2(x(rng), y(rng));
        // Vertices (on the boundary) and points at vertex heights (the half-open rule).
        for (std::size_t v = 0; v < p.vertices.size(); v += 7) {
            points.push_back(p.vertices[v]);
            points.emplace_back(p.vertices[v].x() - 0.01, p.vertices[v].y());
            points.emplace_back(p.vertices[v].x() + 0.01, p.vertices[v].y());
        }
        const std::vector<InsideVote> votes = test.classify(points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const int side = test::exact_side_2(p, points[i]);
            if (side == 0) {
                ASSERT_FALSE(votes[i].certain) << points[i].transpose();
            } else {
                ASSERT_TRUE(votes[i].certain);
                ASSERT_EQ(votes[i].inside, side == 1) << points[i].transpose();
                ASSERT_EQ(test.inside(points[i]), side == 1);
            }
        }
    }
}

} // namespace
} // namespace cartwheel

namespace cartwheel {
namespace {

TEST(InsideTest3, TrapsStayOffInsideEmbreeWhenTbbStartedWithTrapsOn) {
    // TBB's workers and arena first used here with the test main's traps on; Embree's parallel
    // BVH build (a large scene) and the batch queries must still not trap.
    std::vector<double> values(1 << 20, 1.0);
    tbb::parallel_for(std::size_t{0}, values.size(), [&](std::size_t i) { values[i] *= 2.0; });
    const Triangulation s = sphere("big", Vec3(0, 0, 0), 1.0, 7);
    const InsideTest3 test(s);
    std::vector<Vec3> points(100000);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (auto& p : points) p = Vec3(u(rng), u(rng), u(rng));
    const std::vector<InsideVote> votes = test.classify(points);
    for (std::size_t i = 0; i < points.size(); ++i)
        if (std::abs(points[i].norm() - 1.0) > 1e-3) {
            ASSERT_TRUE(votes[i].certain);
            ASSERT_EQ(votes[i].inside, points[i].norm() < 1.0);
        }
}

} // namespace
} // namespace cartwheel
