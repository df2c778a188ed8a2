// Fins and canards: exact frustum volumes, closure, the signs of cant and deflection, and
// rotation about the hinge equal to rebuilding.
#include "common/shapes/fins.hpp"
#include "common/shapes/missile.hpp"
#include "common/shapes/transform.hpp"
#include "shape_test_support.hpp"

#include <cmath>
#include <numbers>

using namespace cartwheel;
using cartwheel::test::expect_valid_surface;
using cartwheel::test::input_error_of;

namespace {

constexpr double pi = std::numbers::pi;

/// The frustum formula, written out independently of fin_volume(): sections similar with
/// area k c^2 (double wedge: the diamond of diagonals c and t c, k = t / 2; wedged plate:
/// rectangle (1 - 2w) t plus two triangles w t / 2, k = t (1 - w)), chord linear over the
/// height h = span + depth from c0 = c_r + (c_r - c_t) depth / span to c_t:
/// V = integral of k c^2 = k h (c0^2 + c0 c_t + c_t^2) / 3.
double frustum_volume(const LiftingSurfaceSpec& s) {
    const FinPlanform& p = s.planform;
    const double k = s.section.kind == FinSectionKind::double_wedge
                         ? s.section.thickness / 2.0
                         : s.section.thickness * (1.0 - s.section.wedge_fraction);
    const double h = p.span + s.embed_depth;
    const double c0 = p.root_chord + (p.root_chord - p.tip_chord) * s.embed_depth / p.span;
    const double ct = p.tip_chord;
    return k * h * (c0 * c0 + c0 * ct + ct * ct) / 3.0;
}

/// Net force of a Newtonian impact model, flow along +x: a facet facing upstream (normal
/// n with n.x < 0) feels the pressure (n.x)^2 on its area. A crude but sign-faithful load.
struct Load {
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero(); ///< about the origin
};
Load newtonian_load(const Triangulation& t, int component) {
    Load load;
    for (std::size_t f = 0; f < t.facet_count(); ++f) {
        if (t.facet_component[f] != component) continue;
        const Vec3& a = t.vertices[t.facets[f][0]];
        const Vec3& b = t.vertices[t.facets[f][1]];
        const Vec3& c = t.vertices[t.facets[f][2]];
        const Vec3 area = 0.5 * (b - a).cross(c - a);
        const double nx = area.normalized().x();
        if (nx >= 0.0) continue;
        const Vec3 force = -nx * nx * area;
        load.force += force;
        load.moment += ((a + b + c) / 3.0).cross(force);
    }
    return load;
}

} // namespace

TEST(Fins, VolumesEqualTheFrustumFormula) {
    struct Case {
        const char* name;
        FinSectionKind kind;
        double root, tip, span, offset, depth, cant;
        int count;
        double roll;
    };
    for (const Case& c : {Case{"tapered double wedge", FinSectionKind::double_wedge, 1.0, 0.4, 0.6,
                               0.6, 0.1, 0.0, 2, 0.0},
                          Case{"rectangular wedged plate", FinSectionKind::wedged_plate, 1.2, 1.2,
                               0.8, 0.0, 0.2, 0.0, 4, 45.0},
                          Case{"swept, canted, odd roll", FinSectionKind::wedged_plate, 1.5, 1.0,
                               1.0, 0.9, 0.1, 3.0, 3, 17.0},
                          Case{"inverse taper, no embedding", FinSectionKind::double_wedge, 0.5,
                               0.8, 1.0, -0.2, 0.0, -2.0, 1, 90.0}}) {
        SCOPED_TRACE(c.name);
        FinSetSpec f;
        f.surface.section.kind = c.kind;
        f.surface.section.thickness = 0.06;
        f.surface.section.wedge_fraction = 0.2;
        f.surface.planform = FinPlanform{c.root, c.tip, c.span, c.offset};
        f.surface.embed_depth = c.depth;
        f.surface.count = c.count;
        f.surface.roll = c.roll;
        f.surface.spacing = 0.05;
        f.root_le_x = 2.0;
        f.cant = c.cant;
        const Triangulation t = make_fin_set(f);
        ASSERT_EQ(t.components.size(), static_cast<std::size_t>(c.count));
        const double exact = frustum_volume(f.surface);
        EXPECT_NEAR(fin_volume(f.surface), exact, 1e-15);
        for (int i = 0; i < c.count; ++i)
            EXPECT_NEAR(enclosed_volume(t, i), exact, 1e-13 * exact) << "fin " << i;
        expect_valid_surface(t, c.name, static_cast<std::size_t>(c.count));
    }
}

TEST(Fins, SharpEdgesAreVerticesAndRollPositionsFollowTheConvention) {
    // Roll 90 deg is a quarter turn counter-clockwise seen from the nose: from +y to -z.
    EXPECT_EQ(span_direction(0.0), Vec3(0.0, 1.0, 0.0));
    EXPECT_EQ(span_direction(90.0), Vec3(0.0, 0.0, -1.0));
    EXPECT_EQ(span_direction(180.0), Vec3(0.0, -1.0, 0.0));
    FinSetSpec f;
    f.surface.count = 2;
    f.surface.roll = 90.0;
    f.cant = 0.0;
    const Triangulation t = make_fin_set(f);
    const std::vector<std::string> names{"fin_1", "fin_2"};
    EXPECT_EQ(t.components.at(0).name, names[0]);
    const Bounds<3> box = bounds(t);
    const double tip = f.surface.root_radius + f.surface.planform.span;
    EXPECT_DOUBLE_EQ(box.lo.z(), -tip); // fin_1 at 90 deg spans -z
    EXPECT_DOUBLE_EQ(box.hi.z(), tip);
    // The double wedge's ridge is a vertex line: the half-thickness t c0 / 2 of the embedded
    // root (thickness along x cross s = +y here) is reached exactly, never exceeded.
    double max_half = 0.0;
    for (const Vec3& v : t.vertices) max_half = std::max(max_half, std::abs(v.y()));
    const double c0 = 1.0 + (1.0 - 0.5) * 0.1 / 1.0;
    EXPECT_NEAR(max_half, 0.05 * c0 / 2.0, 1e-15);
}

TEST(Fins, PositiveCantProducesPositiveRoll) {
    FinSetSpec tails = rm1_tails();
    ASSERT_GT(tails.cant, 0.0);
    const Triangulation t = make_fin_set(tails);
    for (int i = 0; i < tails.surface.count; ++i) {
        SCOPED_TRACE(t.components[static_cast<std::size_t>(i)].name);
        // Geometry: the leading edge (the most forward vertex) moves toward t = -x cross s,
        // the direction the fin travels in positive roll; the trailing edge the other way.
        const Vec3 s = span_direction(tails.surface.roll + 90.0 * i);
        const Vec3 travel = (-Vec3::UnitX()).cross(s);
        Vec3 le(1e9, 0, 0), te(-1e9, 0, 0);
        for (std::size_t f = 0; f < t.facet_count(); ++f) {
            if (t.facet_component[f] != i) continue;
            for (auto v : t.facets[f]) {
                if (t.vertices[v].x() < le.x()) le = t.vertices[v];
                if (t.vertices[v].x() > te.x()) te = t.vertices[v];
            }
        }
        EXPECT_GT(le.dot(travel), 0.0);
        EXPECT_LT(te.dot(travel), 0.0);
        // Load: the rolling moment about -x (positive roll) of an impact model is positive.
        EXPECT_GT(newtonian_load(t, i).moment.dot(-Vec3::UnitX()), 0.0);
    }
    tails.cant = -1.0;
    const Triangulation opposite = make_fin_set(tails);
    EXPECT_LT(newtonian_load(opposite, 0).moment.dot(-Vec3::UnitX()), 0.0);
}

TEST(Canards, PositiveDeflectionIsLeadingEdgeUpAndNoseUp) {
    CanardSetSpec c = rm1_canards();
    c.deflection = 10.0;
    const Triangulation t = make_canard_set(c);
    ASSERT_EQ(t.components.size(), 2u);
    EXPECT_EQ(t.components[0].name, "canard_right");
    EXPECT_EQ(t.components[1].name, "canard_left");
    for (int i = 0; i < 2; ++i) {
        SCOPED_TRACE(t.components[static_cast<std::size_t>(i)].name);
        Vec3 le(1e9, 0, 0), te(-1e9, 0, 0);
        double y_sum = 0.0;
        for (std::size_t f = 0; f < t.facet_count(); ++f) {
            if (t.facet_component[f] != i) continue;
            for (auto v : t.facets[f]) {
                y_sum += t.vertices[v].y();
                if (t.vertices[v].x() < le.x()) le = t.vertices[v];
                if (t.vertices[v].x() > te.x()) te = t.vertices[v];
            }
        }
        EXPECT_GT(y_sum * (i == 0 ? 1.0 : -1.0), 0.0); // right spans +y, left -y
        EXPECT_GT(le.z(), 0.0);                        // leading edge up
        EXPECT_LT(te.z(), 0.0);
        // Impact-model load: lift up on both canards, ahead of the centre of gravity, which
        // raises the nose.
        EXPECT_GT(newtonian_load(t, i).force.z(), 0.0);
    }
    // The volume is unchanged by the rigid deflection.
    EXPECT_NEAR(enclosed_volume(t, 0), fin_volume(c.surface), 1e-13 * fin_volume(c.surface));
    expect_valid_surface(t, "canards", 2);
}

TEST(Canards, RotatingAboutTheHingeEqualsRebuilding) {
    CanardSetSpec c = rm1_canards();
    const Triangulation level = make_canard_set(c);
    c.deflection = 15.0;
    const Triangulation deflected = make_canard_set(c);
    Triangulation turned = level;
    const std::vector<HingeLine> hinges = canard_hinge_lines(c);
    ASSERT_EQ(hinges.size(), 2u);
    for (const HingeLine& h : hinges) {
        EXPECT_EQ(h.direction, Vec3(0.0, 1.0, 0.0));
        EXPECT_EQ(h.point, Vec3(3.0, 0.0, 0.0));
        rotate_components(turned, {h.component}, h.point, h.direction, 15.0);
    }
    ASSERT_EQ(turned.vertex_count(), deflected.vertex_count());
    ASSERT_EQ(turned.facets, deflected.facets);
    double worst = 0.0;
    for (std::size_t v = 0; v < turned.vertex_count(); ++v)
        worst = std::max(worst, (turned.vertices[v] - deflected.vertices[v]).norm());
    EXPECT_LT(worst, 1e-14);
    // Any direction length and a pair at once: same result.
    Triangulation both = level;
    rotate_components(both, {"canard_right", "canard_left"}, Vec3(3, 0, 0), Vec3(0, 2, 0), 15.0);
    for (std::size_t v = 0; v < both.vertex_count(); ++v)
        EXPECT_LT((both.vertices[v] - deflected.vertices[v]).norm(), 1e-14);
}

TEST(Canards, RotateComponentsRejectsWhatWouldTearTheSurface) {
    Triangulation t = make_canard_set(rm1_canards());
    EXPECT_THAT(input_error_of([&] {
                    rotate_components(t, {"canard_middle"}, Vec3::Zero(), Vec3::UnitY(), 1.0);
                }),
                ::testing::HasSubstr("no component 'canard_middle'"));
    EXPECT_THAT(input_error_of([&] {
                    rotate_components(t, {"canard_left"}, Vec3::Zero(), Vec3::Zero(), 1.0);
                }),
                ::testing::HasSubstr("non-zero"));
    // A vertex shared by a moving and a fixed component.
    Triangulation shared = t;
    shared.facets.back()[0] = shared.facets.front()[0];
    EXPECT_THAT(input_error_of([&] {
                    rotate_components(shared, {"canard_right"}, Vec3::Zero(), Vec3::UnitY(), 1.0);
                }),
                ::testing::HasSubstr("shared"));
}
