// surface_union in 3D: overlapping spheres against the lens formula and an independent CGAL
// intersection, component ids, shells that must pass through unchanged, and RM-1.
#include "mesher/surface/union.hpp"

#include "common/config/toml_table.hpp"
#include "common/core/error.hpp"
#include "common/geometry/checks.hpp"
#include "common/shapes/recipe.hpp"
#include "common/shapes/solids.hpp"
#include "mesher/cutcell/cut_cell.hpp"
#include "tests/support/fpe.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/mesher/contact_shapes.hpp"
#include "tests/unit/mesher/surface/cgal_reference.hpp"
#include "tests/unit/mesher/surface/spheres.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using test::FpeTrapsOff;

using test::sphere;

Triangulation from_recipe(const std::string& text) {
    toml::table doc = TomlTable::parse_text(text, "recipe.toml");
    TomlTable root(doc, "");
    return build_surface_3d(parse_shape_recipe(root));
}

/// Components of `s` only (same table, facets of the others dropped, vertices kept).
Triangulation only_component(const Triangulation& s, int component) {
    Triangulation out = s;
    out.facets.clear();
    out.facet_component.clear();
    for (std::size_t f = 0; f < s.facets.size(); ++f)
        if (s.facet_component[f] == component) {
            out.facets.push_back(s.facets[f]);
            out.facet_component.push_back(component);
        }
    return out;
}

SurfaceReport checked(const Triangulation& s) {
    FpeTrapsOff traps_off;
    return check_surface(s, "union output");
}

/// Union volume of two equal spheres of radius r, centres d apart (d < 2 r): two spheres
/// minus the lens pi (4 r + d) (2 r - d)^2 / 12.
double two_sphere_union(double r, double d) {
    const double pi = std::numbers::pi;
    return 2.0 * (4.0 / 3.0) * pi * r * r * r -
           pi * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
}

/// Smallest distance from `centre` to the plane of a facet: the polyhedron contains the ball
/// of that radius (it is convex, every vertex on the sphere).
double inscribed_radius(const Triangulation& s, const Vec3& centre) {
    double r = 1e300;
    for (const auto& f : s.facets) {
        const Vec3 a = s.vertices[f[0]], b = s.vertices[f[1]], c = s.vertices[f[2]];
        const Vec3 n = (b - a).cross(c - a).normalized();
        r = std::min(r, std::abs((a - centre).dot(n)));
    }
    return r;
}

/// Largest distance from the vertices of facet `f` of `out` to the plane of the nearest
/// facet of `in` (over facets of component `component` of `in`).
double distance_to_component(const Triangulation& out, std::size_t f, const Triangulation& in,
                             int component) {
    double best = 1e300;
    const Vec3 centroid = (out.vertices[out.facets[f][0]] + out.vertices[out.facets[f][1]] +
                           out.vertices[out.facets[f][2]]) /
                          3.0;
    for (std::size_t g = 0; g < in.facets.size(); ++g) {
        if (in.facet_component[g] != component) continue;
        const Vec3 a = in.vertices[in.facets[g][0]], b = in.vertices[in.facets[g][1]],
                   c = in.vertices[in.facets[g][2]];
        // Only facets near the centroid (the output facet lies inside its input facet).
        if ((centroid - (a + b + c) / 3.0).norm() > 2.0 * ((b - a).norm() + (c - a).norm()))
            continue;
        const Vec3 n = (b - a).cross(c - a).normalized();
        double worst = 0.0;
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs((out.vertices[out.facets[f][k]] - a).dot(n)));
        best = std::min(best, worst);
    }
    return best;
}

TEST(SurfaceUnion3d, OverlappingSpheresMatchLensAndIndependentIntersection) {
    test::ValidationTable table("test_mesher_surface_union");
    const double r = 0.5, d = 0.6;
    const Triangulation a = sphere("a", Vec3(0, 0, 0), r, 4);
    const Triangulation b = sphere("b", Vec3(d, 0.0, 0.0), r, 4);
    Triangulation both = a;
    both.append(b);
    const Triangulation u = surface_union(both);
    const SurfaceReport report = checked(u);
    ASSERT_EQ(report.shells.size(), 1u);
    ASSERT_EQ(u.components.size(), 2u);
    EXPECT_EQ(u.components[0].name, "a");
    EXPECT_EQ(u.components[1].name, "b");

    // Analytic: the polyhedral union lies between the union of the inscribed balls and the
    // union of the exact spheres (both polyhedra are convex, vertices on the spheres).
    const double volume = enclosed_volume(u);
    const double r_in =
        std::min(inscribed_radius(a, Vec3(0, 0, 0)), inscribed_radius(b, Vec3(d, 0, 0)));
    const double upper = two_sphere_union(r, d);
    const double lower = two_sphere_union(r_in, d);
    EXPECT_GT(volume, lower);
    EXPECT_LT(volume, upper);
    table.record("two_spheres", "volume_vs_exact_spheres", upper, volume, upper - lower);

    // Independent: vol(A) + vol(B) - vol(A n B), the intersection from CGAL directly.
    const double lens = test::intersection_volume(a, b);
    const double expected = enclosed_volume(a) + enclosed_volume(b) - lens;
    EXPECT_NEAR(volume, expected, 1e-10 * expected);
    EXPECT_TRUE(table.record("two_spheres", "volume_vs_cgal_intersection", expected, volume,
                             1e-10 * expected));

    // Components: every output facet lies in the plane of an input facet of its own
    // component, and off the planes of the other's (the lens is not degenerate).
    std::size_t per_component[2] = {0, 0};
    for (std::size_t f = 0; f < u.facets.size(); ++f) {
        const int c = u.facet_component[f];
        ++per_component[c];
        ASSERT_LT(distance_to_component(u, f, both, c), 1e-12) << "facet " << f;
    }
    EXPECT_GT(per_component[0], 4000u);
    EXPECT_GT(per_component[1], 4000u);
    // The wetted area of each part: its sphere minus the cap inside the other, nearly.
    const double cap_fraction = (r - d / 2.0) / (2.0 * r); // cap area / sphere area
    for (int c = 0; c < 2; ++c) {
        double area = 0.0;
        for (std::size_t f = 0; f < u.facets.size(); ++f)
            if (u.facet_component[f] == c) {
                const auto& t = u.facets[f];
                area += 0.5 * (u.vertices[t[1]] - u.vertices[t[0]])
                                  .cross(u.vertices[t[2]] - u.vertices[t[0]])
                                  .norm();
            }
        const double exact = 4.0 * std::numbers::pi * r * r * (1.0 - cap_fraction);
        EXPECT_NEAR(area, exact, 0.01 * exact) << "component " << c;
    }
}

TEST(SurfaceUnion3d, DisjointShellsPassThroughBitForBit) {
    // Boxes overlap but the spheres do not touch: the exact test must say so.
    Triangulation s = sphere("a", Vec3(0, 0, 0), 0.5, 3);
    s.append(sphere("b", Vec3(0.8, 0.8, 0.0), 0.5, 3));
    s.append(sphere("c", Vec3(5.0, 0.0, 0.0), 0.5, 2));
    const Triangulation u = surface_union(s);
    EXPECT_EQ(u.vertices, s.vertices);
    EXPECT_EQ(u.facets, s.facets);
    EXPECT_EQ(u.facet_component, s.facet_component);
    ASSERT_EQ(u.components.size(), s.components.size());
}

TEST(SurfaceUnion3d, UnchangedShellsKeepCoordinatesBesideAMergedGroup) {
    Triangulation s = sphere("far", Vec3(5.0, 0.0, 0.0), 0.5, 2);
    s.append(sphere("a", Vec3(0, 0, 0), 0.5, 3));
    s.append(sphere("b", Vec3(0.5, 0.2, 0.1), 0.5, 3));
    const Triangulation u = surface_union(s);
    EXPECT_EQ(checked(u).shells.size(), 2u);
    // The unchanged shell comes first, exactly as it was.
    const std::size_t n = 20 * 16;
    for (std::size_t f = 0; f < n; ++f) {
        EXPECT_EQ(u.facet_component[f], 0);
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(u.vertices[u.facets[f][k]], s.vertices[s.facets[f][k]]);
    }
    for (std::size_t f = n; f < u.facets.size(); ++f) EXPECT_NE(u.facet_component[f], 0);
}

TEST(SurfaceUnion3d, CopyAnUlpOffIsWeldedOntoTheOriginal) {
    // The copy's vertices are c + (v - c): rounding moves some of them by an ulp. They are
    // welded onto the original's, so the union is the original sphere itself: no new vertex,
    // the same points, triangles and volume.
    FpeTrapsOff traps;
    const Triangulation a = sphere("a", Vec3(1.25, 0.75, 0.5), 0.5, 3);
    Triangulation b = sphere("b", Vec3(1.25, 0.75, 0.5), 0.5, 3);
    const Vec3 c(0.1, 0.2, 0.3);
    for (Vec3& v : b.vertices) v = c + (v - c);
    ASSERT_NE(a.vertices, b.vertices);
    Triangulation s = a;
    s.append(b);
    const Triangulation u = surface_union(s);
    EXPECT_EQ(checked(u).shells.size(), 1u);
    EXPECT_EQ(u.facets.size(), a.facets.size());
    for (const Vec3& v : u.vertices)
        EXPECT_NE(std::find(a.vertices.begin(), a.vertices.end(), v), a.vertices.end());
    EXPECT_DOUBLE_EQ(enclosed_volume(u), enclosed_volume(a));
}

TEST(SurfaceUnion3d, ShellInsideAnotherVanishes) {
    Triangulation s = sphere("outer", Vec3(0, 0, 0), 1.0, 3);
    s.append(sphere("inner", Vec3(0.1, 0.0, 0.0), 0.3, 3));
    const Triangulation u = surface_union(s);
    EXPECT_EQ(checked(u).shells.size(), 1u);
    EXPECT_EQ(u.facets.size(), 20u * 64u);
    for (std::int32_t c : u.facet_component) EXPECT_EQ(c, 0);
    EXPECT_DOUBLE_EQ(enclosed_volume(u), enclosed_volume(only_component(s, 0)));
}

TEST(SurfaceUnion3d, Rm1MissileUnionIsValidAndConservesVolume) {
    test::ValidationTable table("test_mesher_surface_union_rm1");
    const Triangulation m = from_recipe("shape = \"missile\"\n");
    ASSERT_EQ(m.components.size(), 7u);
    const auto start = std::chrono::steady_clock::now();
    const Triangulation u = surface_union(m);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("RM-1 union: %zu -> %zu triangles in %.2f s\n", m.facets.size(), u.facets.size(),
                seconds);
    EXPECT_LT(seconds, 20.0); // a few seconds on the project machine; loose for slow runners

    const SurfaceReport report = checked(u);
    EXPECT_EQ(report.shells.size(), 1u);

    // Independent check: body + fins - (body n fins), the fins being disjoint from each other.
    const int body = m.find_component("body");
    ASSERT_GE(body, 0);
    const Triangulation body_only = only_component(m, body);
    Triangulation fins = m;
    fins.facets.clear();
    fins.facet_component.clear();
    double fin_volume = 0.0;
    for (std::size_t f = 0; f < m.facets.size(); ++f)
        if (m.facet_component[f] != body) {
            fins.facets.push_back(m.facets[f]);
            fins.facet_component.push_back(m.facet_component[f]);
        }
    for (int c = 0; c < 7; ++c)
        if (c != body) fin_volume += enclosed_volume(m, c);
    const double buried = test::intersection_volume(body_only, fins);
    EXPECT_GT(buried, 0.0);
    const double expected = enclosed_volume(m, body) + fin_volume - buried;
    const double volume = enclosed_volume(u);
    EXPECT_TRUE(table.record("rm1", "union_volume", expected, volume, 1e-10 * expected))
        << volume << " vs " << expected;

    // Every component keeps wetted facets, each inside its own input bounding box.
    for (int c = 0; c < 7; ++c) {
        const Bounds<3> box = bounds(only_component(m, c));
        std::size_t count = 0;
        for (std::size_t f = 0; f < u.facets.size(); ++f) {
            if (u.facet_component[f] != c) continue;
            ++count;
            for (int k = 0; k < 3; ++k) {
                const Vec3& p = u.vertices[u.facets[f][k]];
                ASSERT_TRUE((p.array() >= box.lo.array() - 1e-12).all() &&
                            (p.array() <= box.hi.array() + 1e-12).all())
                    << u.components[c].name;
            }
        }
        EXPECT_GT(count, 100u) << u.components[c].name;
    }
}

// Issue 23: uncanted "x" tails on a cone-nosed body. Each fin's sharp trailing edge lies in the
// base plane along a base spoke at 45 deg; the exact union's intersection points there lie
// within an ulp of the body's vertices, and rounding them used to leave zero-area and folded
// triangles. The repair must leave a valid union with the exact union's volume.
TEST(SurfaceUnion3d, UncantedXTailsSurviveRounding) {
    const Triangulation m = from_recipe(
        "shape = \"missile\"\n"
        "body = { nose = \"cone\", half_angle = 10.0, length = 10.0 }\n"
        "canards = { count = 0 }\n"
        "tails = { count = 4, root_chord = 1.0, tip_chord = 1.0, span = 1.0, cant = 0.0 }\n");
    ASSERT_EQ(m.components.size(), 5u);
    const Triangulation u = surface_union(m);
    const SurfaceReport report = checked(u);
    EXPECT_EQ(report.shells.size(), 1u);
    const int body = m.find_component("body");
    Triangulation fins = m;
    fins.facets.clear();
    fins.facet_component.clear();
    double fin_volume = 0.0;
    for (std::size_t f = 0; f < m.facets.size(); ++f)
        if (m.facet_component[f] != body) {
            fins.facets.push_back(m.facets[f]);
            fins.facet_component.push_back(m.facet_component[f]);
        }
    for (int c = 0; c < 5; ++c)
        if (c != body) fin_volume += enclosed_volume(m, c);
    const double buried = test::intersection_volume(only_component(m, body), fins);
    const double expected = enclosed_volume(m, body) + fin_volume - buried;
    EXPECT_NEAR(enclosed_volume(u), expected, 1e-12 * expected);
    for (int c = 0; c < 5; ++c)
        EXPECT_GT(std::count(u.facet_component.begin(), u.facet_component.end(), c), 100)
            << u.components[c].name;
}

// ---------------------------------------------------------------------------------------------
// Components that touch (issue 23): sharing a face area, a fin's flat root face in a flat facet
// of a polygonal body, along an edge, at a point. Every contact is exact in double. Each union
// must have the exact volume (touching parts overlap in no volume: the sum of the parts) and
// mesh with the invariants (tests/unit/mesher/contact_shapes.hpp).

namespace contact {

using test::box;
using test::joined;
using test::mesh_problems;

/// The union of `s`, checked (contacts at coincident vertices allowed), its volume exact to
/// round-off, and meshed at `max_level` in [-1.7, 4.3] x [-1.9, 4.1] x [-2.1, 3.9] (no grid plane
/// through the contacts) and in [-2, 4]^3 (grid planes through them: the ties of the
/// perturbation); returns the union.
Triangulation expect_unites_and_meshes(const std::string& name, const Triangulation& s,
                                       double exact, std::size_t shells = 1) {
    FpeTrapsOff traps;
    const Triangulation u = surface_union(s);
    SurfaceCheckOptions contacts;
    contacts.allow_contact_at_coincident_vertices = true;
    EXPECT_EQ(check_surface(u, name, contacts).shells.size(), shells) << name;
    EXPECT_NEAR(enclosed_volume(u), exact, 1e-14 * exact) << name;
    EXPECT_EQ(
        mesh_problems<3>("contact_" + name, s, 5, "[-1.7, -1.9, -2.1]", "[4.3, 4.1, 3.9]", exact),
        "")
        << name;
    EXPECT_EQ(mesh_problems<3>("contact_grid_" + name, s, 5, "[-2.0, -2.0, -2.0]",
                               "[4.0, 4.0, 4.0]", exact),
              "")
        << name;
    return u;
}

TEST(SurfaceUnion3dContact, BoxesSharingAFaceAreaUnite) {
    const Triangulation a = box("a", {0, 0, 0}, {1, 1, 1});
    // the whole face, part of it, a small box standing on it, and the same off dyadic numbers
    const Triangulation whole =
        expect_unites_and_meshes("whole_face", joined<3>({a, box("b", {1, 0, 0}, {2, 1, 1})}), 2.0);
    for (const auto& f : whole.facets) // the shared face is gone
        EXPECT_FALSE(whole.vertices[f[0]].x() == 1.0 && whole.vertices[f[1]].x() == 1.0 &&
                     whole.vertices[f[2]].x() == 1.0);
    expect_unites_and_meshes("part_face", joined<3>({a, box("b", {1, 0.25, 0.5}, {2, 0.75, 1.5})}),
                             1.5);
    expect_unites_and_meshes("on_face", joined<3>({a, box("b", {0.25, 0.25, 1}, {0.75, 0.5, 1.5})}),
                             1.0625);
    const Triangulation p = box("p", {0.1, 0.1, 0.1}, {1.1, 1.1, 1.1});
    const Triangulation q = box("q", {1.1, 0.3, 0.7}, {2.3, 0.9, 1.7});
    expect_unites_and_meshes("off_dyadic", joined<3>({p, q}),
                             enclosed_volume(p) + enclosed_volume(q));
}

TEST(SurfaceUnion3dContact, FinRootFaceInAFlatFacetOfAPolygonalBody) {
    // A 64-gon cylinder; the fin's root face lies exactly in the plane of its top facet:
    // narrower than the facet, and as wide as it (the fin's root edges on the body's edges).
    const int n = 64;
    const Triangulation body = test::ngon_prism("body", n, 0.5, -1.0, 3.0);
    const double z = test::top_facet_z(0.5, n), w = test::top_facet_half_width(0.5, n);
    for (const double half : {0.02, w}) {
        const Triangulation fin = box("fin", {1.0, -half, z}, {2.0, half, z + 1.0});
        const std::string name = half == w ? "fin_full_facet" : "fin_in_facet";
        const Triangulation u = expect_unites_and_meshes(
            name, joined<3>({body, fin}), enclosed_volume(body) + enclosed_volume(fin));
        // The root face is gone: no fin facet left in the facet's plane.
        for (std::size_t f = 0; f < u.facets.size(); ++f)
            if (u.facet_component[f] == 1) {
                bool in_plane = true;
                for (int k = 0; k < 3; ++k)
                    in_plane = in_plane && u.vertices[u.facets[f][k]].z() == z;
                EXPECT_FALSE(in_plane) << name << ": fin facet " << f;
            }
    }
}

TEST(SurfaceUnion3dContact, BoxesTouchingAlongAnEdgeUniteAndSplitThere) {
    const Triangulation a = box("a", {0, 0, 0}, {1, 1, 1});
    const Triangulation u =
        expect_unites_and_meshes("edge", joined<3>({a, box("b", {1, 1, 0}, {2, 2, 1})}), 2.0);
    // The contact edge x = y = 1 is there twice, each copy bounding one fluid wedge: a cut cell
    // around it has two fluid regions (the two boxes as they are, or an edge of four facets,
    // would join them into one).
    std::vector<std::int32_t> all(u.facets.size());
    std::iota(all.begin(), all.end(), 0);
    Bounds<3> cell;
    cell.lo = Vec3(0.9, 0.85, 0.4);
    cell.hi = Vec3(1.2, 1.1, 0.6);
    const CutCell<3> cut = compute_cut_cell<3>(cell, u, all, false);
    ASSERT_EQ(cut.regions.size(), 2u);
    std::vector<double> volumes = {cut.regions[0].volume, cut.regions[1].volume};
    std::sort(volumes.begin(), volumes.end());
    EXPECT_NEAR(volumes[0], 0.1 * 0.1 * 0.2, 1e-17);  // x < 1 < y
    EXPECT_NEAR(volumes[1], 0.2 * 0.15 * 0.2, 1e-17); // y < 1 < x

    // Along part of an edge, and off dyadic numbers.
    expect_unites_and_meshes("part_edge", joined<3>({a, box("b", {1, 1, 0.5}, {2, 2, 1.5})}), 2.0);
    const Triangulation p = box("p", {0.1, 0.1, 0.1}, {1.1, 1.3, 0.7});
    const Triangulation q = box("q", {1.1, 1.3, 0.3}, {2.3, 2.2, 1.9});
    expect_unites_and_meshes("edge_off_dyadic", joined<3>({p, q}),
                             enclosed_volume(p) + enclosed_volume(q));
}

TEST(SurfaceUnion3dContact, ShellTouchingItselfAlongTwoEdges) {
    // A U of overlapping bars closed by a fourth that touches two of them along an edge each:
    // one shell that touches itself; the pocket inside stays fluid (open in z).
    const Triangulation s =
        joined<3>({box("a", {0, 0, 0}, {3, 1, 1}), box("b", {2, 0, 0}, {3, 3, 1}),
                   box("c", {0, 2, 0}, {2.5, 3, 1}), box("d", {-1, 1, 0}, {0, 2, 1})});
    expect_unites_and_meshes("u_shape", s, 8.0);
}

TEST(SurfaceUnion3dContact, WedgeEdgeOnAFaceOrAlongAnEdge) {
    const Triangulation a = box("a", {0, 0, 0}, {1, 1, 1});
    const double wedge = 0.5 * 0.5 * 0.5 * 0.5; // section 0.5 x 0.5 / 2, length 0.5
    expect_unites_and_meshes("wedge_on_face",
                             joined<3>({a, test::wedge("w", 0.25, 0.75, 0.5, 1.0, 0.25, 1.5)}),
                             1.0 + wedge);
    expect_unites_and_meshes("wedge_on_edge",
                             joined<3>({a, test::wedge("w", 0.25, 0.75, 1.0, 1.0, 0.25, 1.5)}),
                             1.0 + wedge);
    expect_unites_and_meshes("wedge_over_edge",
                             joined<3>({a, test::wedge("w", -0.25, 0.75, 0.5, 1.0, 0.25, 1.5)}),
                             1.0 + 2.0 * wedge);
}

TEST(SurfaceUnion3dContact, ShellTouchingItselfAtAPoint) {
    // A bar a, a tall bar b over its end, a bar f from b's top back over a, and a box c under
    // f's far end (sharing a face with it) whose corner touches a's corner (0, 1, 1): CGAL's
    // union is a manifold with that vertex split, one shell touching itself at a point.
    const Triangulation s =
        joined<3>({box("a", {0, 0, 0}, {3, 1, 1}), box("b", {2, 0, 0}, {3, 3, 2}),
                   box("f", {-1, 2, 1}, {2.5, 3, 2}), box("c", {-1, 1, 1}, {0, 2, 2})});
    expect_unites_and_meshes("self_point", s, 3.0 + 6.0 - 1.0 + 3.5 - 0.5 + 1.0);
}

TEST(SurfaceUnion3dContact, ThreeWedgesAboutOneEdge) {
    // Three prisms whose sections are 40 deg wedges at 0, 120 and 240 deg about the x axis:
    // an edge of six faces, three fluid wedges between them.
    std::vector<Triangulation> parts;
    double volume = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double a = k * 2.0 * std::numbers::pi / 3.0, b = a + 40.0 * std::numbers::pi / 180;
        parts.push_back(test::prism(
            std::string(1, static_cast<char>('a' + k)), 0.25, 1.25,
            {Vec2(0, 0), Vec2(std::cos(a), std::sin(a)), Vec2(std::cos(b), std::sin(b))}));
        volume += enclosed_volume(parts.back());
    }
    const Triangulation u =
        expect_unites_and_meshes("three_wedges", joined<3>({parts[0], parts[1], parts[2]}), volume);
    // A cut cell about the shared edge has three fluid regions.
    std::vector<std::int32_t> all(u.facets.size());
    std::iota(all.begin(), all.end(), 0);
    Bounds<3> cell;
    cell.lo = Vec3(0.5, -0.1, -0.1);
    cell.hi = Vec3(0.7, 0.13, 0.11);
    EXPECT_EQ(compute_cut_cell<3>(cell, u, all, false).regions.size(), 3u);
}

TEST(SurfaceUnion3dContact, ShellsTouchingAtAPoint) {
    const Triangulation a = box("a", {0, 0, 0}, {1, 1, 1});
    const double pyramid = 0.5 * 0.5 * 0.5 / 3.0;
    expect_unites_and_meshes("vertex", joined<3>({a, box("b", {1, 1, 1}, {2, 2, 2})}), 2.0, 2);
    expect_unites_and_meshes("apex_on_face",
                             joined<3>({a, test::pyramid("p", {0.5, 0.5, 1}, 0.25, 0.5)}),
                             1.0 + pyramid, 2);
    expect_unites_and_meshes("apex_on_edge",
                             joined<3>({a, test::pyramid("p", {0.5, 1, 1}, 0.25, 0.5)}),
                             1.0 + pyramid, 2);
    expect_unites_and_meshes("apex_on_vertex",
                             joined<3>({a, test::pyramid("p", {1, 1, 1}, 0.25, 0.5)}),
                             1.0 + pyramid, 2);
}

} // namespace contact

} // namespace
} // namespace cartwheel
