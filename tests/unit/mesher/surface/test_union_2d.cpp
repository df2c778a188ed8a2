// surface_union in 2D: overlapping circles, a NACA airfoil with an overlapping flap, shells
// that pass through unchanged, a contained shell and an enclosed void.
#include "mesher/surface/union.hpp"

#include "common/geometry/checks.hpp"
#include "common/shapes/airfoils.hpp"
#include "mesher/cutcell/cut_cell.hpp"
#include "tests/support/fpe.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/mesher/contact_shapes.hpp"
#include "tests/unit/mesher/surface/cgal_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

Polyline circle(const std::string& name, const Vec2& centre, double radius, int segments) {
    CircleSpec spec;
    spec.name = name;
    spec.centre = centre;
    spec.radius = radius;
    spec.segments = segments;
    return make_circle(spec);
}

using test::rectangle;

SurfaceReport checked(const Polyline& s) {
    test::FpeTrapsOff traps_off;
    return check_surface(s, "union output");
}

/// Every output segment lies on a segment of its own component's input, same direction.
void expect_on_own_component(const Polyline& out, const Polyline& in) {
    for (std::size_t f = 0; f < out.facets.size(); ++f) {
        const Vec2 p = out.vertices[out.facets[f][0]], q = out.vertices[out.facets[f][1]];
        bool found = false;
        for (std::size_t g = 0; g < in.facets.size() && !found; ++g) {
            if (in.facet_component[g] != out.facet_component[f]) continue;
            const Vec2 a = in.vertices[in.facets[g][0]], b = in.vertices[in.facets[g][1]];
            const Vec2 t = (b - a) / (b - a).squaredNorm();
            const auto on = [&](const Vec2& x) {
                const double s = (x - a).dot(t);
                const Vec2 e = b - a;
                const double off = std::abs(e.x() * (x - a).y() - e.y() * (x - a).x()) / e.norm();
                return s >= -1e-12 && s <= 1 + 1e-12 && off < 1e-12;
            };
            found = on(p) && on(q) && (q - p).dot(b - a) > 0.0;
        }
        ASSERT_TRUE(found) << "segment " << f << " of component " << out.facet_component[f];
    }
}

TEST(SurfaceUnion2d, OverlappingCirclesMatchLensAndIndependentIntersection) {
    test::ValidationTable table("test_mesher_surface_union_2d_circles");
    const double r = 0.5, d = 0.6;
    const int n = 256;
    const Polyline a = circle("a", Vec2(0, 0), r, n);
    const Polyline b = circle("b", Vec2(d, 0.05), r, n);
    Polyline both = a;
    both.append(b);
    const Polyline u = surface_union(both);
    ASSERT_EQ(checked(u).shells.size(), 1u);
    const double area = enclosed_volume(u);

    // Analytic bounds: between the unions of the inscribed circles (radius r cos(pi / n)) and
    // of the exact circles; two circles of radius R, centres D apart, overlap in the lens
    // 2 R^2 acos(D / 2R) - (D / 2) sqrt(4 R^2 - D^2).
    const double dist = std::hypot(d, 0.05);
    const auto circle_union = [&](double radius) {
        const double lens = 2.0 * radius * radius * std::acos(dist / (2.0 * radius)) -
                            0.5 * dist * std::sqrt(4.0 * radius * radius - dist * dist);
        return 2.0 * std::numbers::pi * radius * radius - lens;
    };
    const double upper = circle_union(r), lower = circle_union(r * std::cos(std::numbers::pi / n));
    EXPECT_GT(area, lower);
    EXPECT_LT(area, upper);
    table.record("two_circles", "area_vs_exact_circles", upper, area, upper - lower);

    const double expected = enclosed_volume(a) + enclosed_volume(b) - test::intersection_area(a, b);
    EXPECT_TRUE(
        table.record("two_circles", "area_vs_cgal_intersection", expected, area, 1e-12 * expected))
        << area << " vs " << expected;
    expect_on_own_component(u, both);
    std::size_t per[2] = {0, 0};
    for (std::int32_t c : u.facet_component) ++per[c];
    EXPECT_GT(per[0], 100u);
    EXPECT_GT(per[1], 100u);
}

TEST(SurfaceUnion2d, AirfoilWithOverlappingFlap) {
    test::ValidationTable table("test_mesher_surface_union_2d_flap");
    Naca4Spec main_spec;
    main_spec.name = "airfoil";
    set_naca4_digits(main_spec, "0012");
    Naca4Spec flap_spec;
    flap_spec.name = "flap";
    set_naca4_digits(flap_spec, "0012");
    flap_spec.chord = 0.3;
    flap_spec.leading_edge = Vec2(0.85, -0.01);
    flap_spec.pitch = -20.0; // trailing edge down
    flap_spec.points_per_side = 129;
    const Polyline a = make_naca4(main_spec);
    const Polyline b = make_naca4(flap_spec);
    Polyline both = a;
    both.append(b);
    const Polyline u = surface_union(both);
    ASSERT_EQ(checked(u).shells.size(), 1u);
    const double expected = enclosed_volume(a) + enclosed_volume(b) - test::intersection_area(a, b);
    EXPECT_LT(expected, enclosed_volume(a) + enclosed_volume(b) - 1e-5); // they do overlap
    EXPECT_TRUE(table.record("naca0012_flap", "area_vs_cgal_intersection", expected,
                             enclosed_volume(u), 1e-12 * expected));
    expect_on_own_component(u, both);
    bool has_flap = false;
    for (std::int32_t c : u.facet_component) has_flap = has_flap || c == 1;
    EXPECT_TRUE(has_flap);
}

TEST(SurfaceUnion2d, DisjointLoopsPassThroughBitForBit) {
    Polyline s = circle("a", Vec2(0, 0), 0.5, 64);
    s.append(circle("b", Vec2(0.75, 0.75), 0.5, 64)); // boxes overlap, circles do not
    const Polyline u = surface_union(s);
    EXPECT_EQ(u.vertices, s.vertices);
    EXPECT_EQ(u.facets, s.facets);
    EXPECT_EQ(u.facet_component, s.facet_component);
}

TEST(SurfaceUnion2d, ContainedLoopVanishes) {
    Polyline s = circle("outer", Vec2(0, 0), 1.0, 64);
    s.append(circle("inner", Vec2(0.2, 0), 0.3, 32));
    const Polyline u = surface_union(s);
    EXPECT_EQ(checked(u).shells.size(), 1u);
    for (std::int32_t c : u.facet_component) EXPECT_EQ(c, 0);
    EXPECT_NEAR(enclosed_volume(u), enclosed_volume(circle("x", Vec2(0, 0), 1.0, 64)), 1e-14);
}

TEST(SurfaceUnion2d, EnclosedVoidIsDropped) {
    // Four bars overlapping at the corners of a square frame: the union's inner boundary
    // encloses fluid that the far field cannot reach; only the outer boundary remains.
    Polyline s = rectangle("south", Vec2(0, 0), Vec2(3, 1));
    s.append(rectangle("east", Vec2(2, 0), Vec2(3, 3)));
    s.append(rectangle("north", Vec2(0, 2), Vec2(3, 3)));
    s.append(rectangle("west", Vec2(0, 0), Vec2(1, 3)));
    const Polyline u = surface_union(s);
    const SurfaceReport report = checked(u);
    ASSERT_EQ(report.shells.size(), 1u);
    EXPECT_DOUBLE_EQ(enclosed_volume(u), 9.0);
    expect_on_own_component(u, s);
}

// Components that touch (issue 23), 2D: rectangles sharing a segment of their sides, touching
// at a corner, a loop of bars that touches itself at corners. Touching loops are united (as in
// 3D); a point where loops touch is passed twice, one vertex per fluid wedge.
namespace contact {

using test::joined;
using test::mesh_problems;

Polyline expect_unites_and_meshes(const std::string& name, const Polyline& s, double exact,
                                  std::size_t shells = 1) {
    test::FpeTrapsOff traps;
    const Polyline u = surface_union(s);
    SurfaceCheckOptions contacts;
    contacts.allow_contact_at_coincident_vertices = true;
    EXPECT_EQ(check_surface(u, name, contacts).shells.size(), shells) << name;
    EXPECT_NEAR(enclosed_volume(u), exact, 1e-14 * exact) << name;
    expect_on_own_component(u, s);
    EXPECT_EQ(mesh_problems<2>("contact2_" + name, s, 7, "[-1.7, -1.9]", "[4.3, 4.1]", exact), "")
        << name;
    EXPECT_EQ(mesh_problems<2>("contact2_grid_" + name, s, 7, "[-2.0, -2.0]", "[4.0, 4.0]", exact),
              "")
        << name;
    return u;
}

TEST(SurfaceUnion2dContact, RectanglesSharingPartOfASideUnite) {
    const Polyline a = rectangle("a", Vec2(0, 0), Vec2(1, 1));
    struct Arrangement {
        const char* name;
        Polyline b;
        double area;
        Vec2 lo, hi; // the shared segment
    };
    for (const Arrangement& t :
         {Arrangement{"part_side", rectangle("b", Vec2(1, 0.5), Vec2(2, 1.5)), 2.0, Vec2(1, 0.5),
                      Vec2(1, 1)},
          Arrangement{"on_side", rectangle("b", Vec2(0.25, 1), Vec2(0.5, 1.5)), 1.125,
                      Vec2(0.25, 1), Vec2(0.5, 1)},
          Arrangement{"whole_side", rectangle("b", Vec2(1, 0), Vec2(2, 1)), 2.0, Vec2(1, 0),
                      Vec2(1, 1)}}) {
        const Polyline u = expect_unites_and_meshes(t.name, joined<2>({a, t.b}), t.area);
        for (const auto& f : u.facets) { // no segment left on the shared one
            const Vec2 mid = 0.5 * (u.vertices[f[0]] + u.vertices[f[1]]);
            EXPECT_FALSE((mid.array() >= t.lo.array()).all() && (mid.array() <= t.hi.array()).all())
                << t.name;
        }
    }
}

TEST(SurfaceUnion2dContact, RectanglesTouchingAtACornerSplitThere) {
    const Polyline u = expect_unites_and_meshes(
        "corner",
        joined<2>({rectangle("a", Vec2(0, 0), Vec2(1, 1)), rectangle("b", Vec2(1, 1), Vec2(2, 2))}),
        2.0);
    // The corner is passed twice, each time between the sides that bound one fluid wedge: a cut
    // cell around it has two fluid regions.
    std::vector<std::int32_t> all(u.facets.size());
    std::iota(all.begin(), all.end(), 0);
    Bounds<2> cell;
    cell.lo = Vec2(0.9, 0.85);
    cell.hi = Vec2(1.2, 1.1);
    const CutCell<2> cut = compute_cut_cell<2>(cell, u, all, false);
    ASSERT_EQ(cut.regions.size(), 2u);
    std::vector<double> areas = {cut.regions[0].volume, cut.regions[1].volume};
    std::sort(areas.begin(), areas.end());
    EXPECT_NEAR(areas[0], 0.1 * 0.1, 1e-17);
    EXPECT_NEAR(areas[1], 0.2 * 0.15, 1e-17);
}

TEST(SurfaceUnion2dContact, LoopTouchingItselfAtCorners) {
    // A U of overlapping bars closed by a fourth that touches two of them at a corner each: the
    // pocket inside is sealed (it meets the far field at no more than points), a void dropped.
    const Polyline s = joined<2>(
        {rectangle("a", Vec2(0, 0), Vec2(3, 1)), rectangle("b", Vec2(2, 0), Vec2(3, 3)),
         rectangle("c", Vec2(0, 2), Vec2(2.5, 3)), rectangle("d", Vec2(-1, 1), Vec2(0, 2))});
    expect_unites_and_meshes("u_shape", s, 10.0);
}

} // namespace contact

} // namespace
} // namespace cartwheel
