// RM-1: components, counts, extents, build time, and roots inside the faceted body at every
// canard deflection of the actuator's travel.
#include "common/shapes/missile.hpp"
#include "common/shapes/transform.hpp"
#include "shape_test_support.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace cartwheel;
using cartwheel::test::expect_valid_surface;

namespace {

/// Smallest signed distance of the vertices of component `c` that lie in its embedded root
/// plane (span coordinate r_b - depth along `span`), to the planes of the body facets whose
/// x-range overlaps theirs; positive means inside every such facet plane. In that x-slab the
/// faceted body is a convex prism (plus the flat base near the tails), so inside all these
/// planes is inside the body: this tests the real faceted surface, not the analytic cylinder.
double root_clearance(const Triangulation& t, int body, int c, const Vec3& span, double plane) {
    std::vector<Vec3> root;
    for (std::size_t f = 0; f < t.facet_count(); ++f) {
        if (t.facet_component[f] != c) continue;
        for (auto v : t.facets[f])
            if (std::abs(t.vertices[v].dot(span) - plane) < 1e-12) root.push_back(t.vertices[v]);
    }
    EXPECT_GE(root.size(), 4u);
    double lo = 1e9, hi = -1e9;
    for (const Vec3& p : root) {
        lo = std::min(lo, p.x());
        hi = std::max(hi, p.x());
    }
    double clearance = 1e9;
    for (std::size_t f = 0; f < t.facet_count(); ++f) {
        if (t.facet_component[f] != body) continue;
        const Vec3& a = t.vertices[t.facets[f][0]];
        const Vec3& b = t.vertices[t.facets[f][1]];
        const Vec3& d = t.vertices[t.facets[f][2]];
        if (std::max({a.x(), b.x(), d.x()}) < lo - 0.2 ||
            std::min({a.x(), b.x(), d.x()}) > hi + 0.2)
            continue;
        const Vec3 n = (b - a).cross(d - a).normalized();
        for (const Vec3& p : root) clearance = std::min(clearance, -(p - a).dot(n));
    }
    return clearance;
}

} // namespace

TEST(Missile, Rm1ComponentsCountsAndExtents) {
    const auto start = std::chrono::steady_clock::now();
    const Triangulation t = make_missile(rm1_missile());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const std::vector<std::string> names{"body",   "canard_right", "canard_left", "tail_1",
                                         "tail_2", "tail_3",       "tail_4"};
    ASSERT_EQ(t.components.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(t.components[i].name, names[i]);
        EXPECT_EQ(t.components[i].tag, static_cast<int>(i + 1));
    }
    EXPECT_EQ(missile_component_names(rm1_missile()), names);
    std::vector<std::size_t> per(names.size(), 0);
    for (auto c : t.facet_component) ++per[static_cast<std::size_t>(c)];
    std::printf("RM-1: %zu triangles, %zu vertices, built in %.3f s; per component:",
                t.facet_count(), t.vertex_count(), seconds);
    for (std::size_t i = 0; i < names.size(); ++i) std::printf(" %s %zu", names[i].c_str(), per[i]);
    std::printf("\n");
    EXPECT_GE(t.facet_count(), 50000u);
    EXPECT_LE(t.facet_count(), 300000u);
    EXPECT_EQ(per[1], per[2]); // the pair is symmetric
    for (int i = 4; i < 7; ++i) EXPECT_EQ(per[3], per[static_cast<std::size_t>(i)]);
#ifdef NDEBUG
    EXPECT_LT(seconds, 1.0);
#endif

    // Facet quality for a Cartesian mesher: the worst "aspect" (longest edge^2 / twice the
    // area, 1.15 for an equilateral triangle) and the longest edge, per component.
    for (std::size_t c = 0; c < names.size(); ++c) {
        double worst = 0.0, longest = 0.0;
        for (std::size_t f = 0; f < t.facet_count(); ++f) {
            if (t.facet_component[f] != static_cast<int>(c)) continue;
            const Vec3& a = t.vertices[t.facets[f][0]];
            const Vec3& b = t.vertices[t.facets[f][1]];
            const Vec3& d = t.vertices[t.facets[f][2]];
            const double edge = std::max({(b - a).norm(), (d - b).norm(), (a - d).norm()});
            worst = std::max(worst, edge * edge / (b - a).cross(d - a).norm());
            longest = std::max(longest, edge);
        }
        std::printf("  %-12s worst aspect %5.1f, longest edge %.4f D\n", names[c].c_str(), worst,
                    longest);
        // The canard's end caps have the 4 % double wedge's 4.6 deg corners at LE and TE: a
        // triangle there cannot beat ~12.5. Everything else stays near 4.
        EXPECT_LT(worst, names[c].starts_with("canard") ? 13.0 : 5.0) << names[c];
    }

    const Bounds<3> box = bounds(t);
    EXPECT_EQ(box.lo.x(), 0.0);  // nose tip
    EXPECT_EQ(box.hi.x(), 20.0); // base (the canted tails end 1.1e-4 ahead of it)
    // Canards: tips at r = 0.5 + 0.6 along +-y (a deflection about y keeps y).
    EXPECT_NEAR(box.hi.y(), 1.1, 1e-14);
    EXPECT_NEAR(box.lo.y(), -1.1, 1e-14);
    // Tails at 45 deg: tip radius 1.5, so |z| a little over 1.5 sin 45 (tip thickness, cant).
    EXPECT_GT(box.hi.z(), 1.5 * std::sqrt(0.5));
    EXPECT_LT(box.hi.z(), 1.5 * std::sqrt(0.5) + 0.03);
    EXPECT_NEAR(box.lo.z(), -box.hi.z(), 1e-12);

    // Every component is its own closed, outward shell.
    expect_valid_surface(t, "RM-1", 7);
    for (std::size_t c = 0; c < names.size(); ++c)
        EXPECT_GT(enclosed_volume(t, static_cast<int>(c)), 0.0);
    const double canard = fin_volume(rm1_canards().surface);
    const double tail = fin_volume(rm1_tails().surface);
    EXPECT_NEAR(enclosed_volume(t, 1), canard, 1e-13 * canard);
    EXPECT_NEAR(enclosed_volume(t, 2), canard, 1e-13 * canard);
    for (int i = 3; i < 7; ++i) EXPECT_NEAR(enclosed_volume(t, i), tail, 1e-13 * tail);
}

TEST(Missile, RootsStayInsideTheFacetedBodyOverTheActuatorTravel) {
    MissileSpec m = rm1_missile();
    const double plane = m.canards.surface.root_radius - m.canards.surface.embed_depth;
    double worst_built = 1e9;
    double worst_analytic = 1e9;
    for (int step = -30; step <= 30; ++step) {
        m.canards.deflection = 0.5 * step;
        const Triangulation t = make_missile(m);
        worst_built = std::min(worst_built, root_clearance(t, 0, 1, Vec3::UnitY(), plane));
        worst_built = std::min(worst_built, root_clearance(t, 0, 2, -Vec3::UnitY(), plane));
        worst_analytic = std::min(worst_analytic, missile_root_clearance(m));
    }
    std::printf("canard root clearance over [-15, 15] deg: %.4f D (facets), %.4f D (analytic "
                "192-gon)\n",
                worst_built, worst_analytic);
    EXPECT_GT(worst_built, 0.05);
    EXPECT_NEAR(worst_built, worst_analytic, 1e-9);

    // Tails: their roots, canted, against the body facets near the base.
    const Triangulation t = make_missile(rm1_missile());
    for (int i = 0; i < 4; ++i) {
        const Vec3 s = span_direction(45.0 + 90.0 * i);
        EXPECT_GT(root_clearance(t, 0, 3 + i, s, 0.4), 5e-5) << "tail " << i + 1;
    }

    // A root too shallow for the deflection is refused, naming the canard.
    MissileSpec shallow = rm1_missile();
    shallow.canards.surface.embed_depth = 0.005;
    shallow.canards.deflection = 15.0;
    ASSERT_TRUE(missile_root_problem(shallow).has_value());
    EXPECT_THAT(*missile_root_problem(shallow), ::testing::HasSubstr("canard_right"));
    EXPECT_THROW(make_missile(shallow), InputError);
}

TEST(Missile, HingeLinesMoveWithTheNoseTip) {
    MissileSpec m = rm1_missile();
    m.nose_tip = Vec3(-1.0, 0.0, 2.0);
    const auto hinges = missile_hinge_lines(m);
    ASSERT_EQ(hinges.size(), 2u);
    EXPECT_EQ(hinges[0].point, Vec3(2.0, 0.0, 2.0));
    const Triangulation t = make_missile(m);
    EXPECT_EQ(bounds(t).lo.x(), -1.0);
    // Rotating the shifted missile's canards about its hinge lines equals rebuilding it.
    Triangulation turned = t;
    for (const HingeLine& h : hinges)
        rotate_components(turned, {h.component}, h.point, h.direction, -12.0);
    m.canards.deflection = -12.0;
    const Triangulation rebuilt = make_missile(m);
    ASSERT_EQ(turned.vertex_count(), rebuilt.vertex_count());
    double worst = 0.0;
    for (std::size_t v = 0; v < turned.vertex_count(); ++v)
        worst = std::max(worst, (turned.vertices[v] - rebuilt.vertices[v]).norm());
    EXPECT_LT(worst, 1e-13);
}
