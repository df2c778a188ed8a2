// Sphere and bodies of revolution: closure, orientation, vertices on the analytic surface,
// second-order convergence of the polyhedral volume.
#include "common/shapes/solids.hpp"
#include "shape_test_support.hpp"

#include <cmath>
#include <numbers>

using namespace cartwheel;
using cartwheel::test::expect_valid_surface;

namespace {
constexpr double pi = std::numbers::pi;
}

TEST(Sphere, VerticesOnTheSphereAndClosed) {
    SphereSpec s;
    s.centre = Vec3(1.0, -2.0, 3.0);
    s.radius = 0.7;
    s.subdivisions = 3;
    const Triangulation t = make_sphere(s);
    EXPECT_EQ(t.facet_count(), 20u * 64u);
    EXPECT_EQ(t.vertex_count(), 10u * 64u + 2u); // Euler: V = F / 2 + 2
    for (const Vec3& v : t.vertices) EXPECT_NEAR((v - s.centre).norm(), 0.7, 1e-14);
    expect_valid_surface(t, "sphere", 1);
    EXPECT_EQ(t.components.at(0).name, "sphere");
}

TEST(Sphere, VolumeConvergesAtSecondOrder) {
    // Each subdivision halves the edge h; the inscribed polyhedron misses O(h^2) of the
    // volume, so successive errors fall by 4: observed order log2(e_n / e_n+1) ~ 2.
    const double r = 0.5;
    const double exact = 4.0 / 3.0 * pi * r * r * r;
    std::vector<double> error;
    for (int n = 1; n <= 5; ++n) {
        SphereSpec s;
        s.radius = r;
        s.subdivisions = n;
        const double v = enclosed_volume(make_sphere(s));
        EXPECT_LT(v, exact); // inscribed
        error.push_back(exact - v);
    }
    for (std::size_t i = 1; i + 1 < error.size(); ++i) { // 3 refinements: 2->3, 3->4, 4->5
        const double order = std::log2(error[i] / error[i + 1]);
        EXPECT_GT(order, 1.8) << "refinement " << i;
        EXPECT_LT(order, 2.2) << "refinement " << i;
    }
    EXPECT_LT(error.back() / exact, 2e-3);
}

namespace {

/// Volume of the solid of revolution r(x), x in [0, l], by composite Simpson.
template <class F> double revolution_volume(F r, double l, int n = 20000) {
    const double h = l / n;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        s += w * pi * r(i * h) * r(i * h);
    }
    return s * h / 3.0;
}

struct NoseCase {
    const char* name;
    NoseKind kind;
    double nose_length;
};

} // namespace

TEST(BodyOfRevolution, EveryNoseIsClosedOutwardAndOnTheProfile) {
    const double radius = 0.5;
    for (const NoseCase& c : {NoseCase{"hemisphere", NoseKind::hemisphere, 0.5},
                              NoseCase{"cone", NoseKind::cone, 0.5 / std::tan(15.0 * pi / 180.0)},
                              NoseCase{"tangent_ogive", NoseKind::tangent_ogive, 2.0}}) {
        SCOPED_TRACE(c.name);
        BodySpec b;
        b.nose = c.kind;
        b.nose_length = c.nose_length;
        b.length = 6.0;
        b.azimuthal_segments = 96;
        b.axial_spacing = 0.1;
        b.nose_tip = Vec3(-1.0, 0.25, 0.0);
        const Triangulation t = make_body_of_revolution(b);
        expect_valid_surface(t, c.name, 1);

        // Analytic meridian radius at distance x from the tip.
        const double ln = c.nose_length;
        const double rho = (radius * radius + ln * ln) / (2.0 * radius);
        auto profile = [&](double x) {
            if (x >= ln) return radius;
            if (c.kind == NoseKind::cone) return radius * x / ln;
            return std::sqrt(std::max(0.0, rho * rho - (ln - x) * (ln - x))) + radius - rho;
        };
        for (const Vec3& v : t.vertices) {
            const Vec3 d = v - b.nose_tip;
            const double r = std::hypot(d.y(), d.z());
            if (std::abs(d.x() - b.length) < 1e-12) { // base disk
                EXPECT_LE(r, radius + 1e-12);
                continue;
            }
            EXPECT_NEAR(r, profile(d.x()), 1e-12) << "x = " << d.x();
        }
        // The faceted volume converges to the analytic one; with 96 facets a ring's polygon
        // misses (2 pi / 96)^2 / 6 = 7e-4 of the disc area.
        const double exact = revolution_volume(profile, b.length);
        const double v = enclosed_volume(t);
        EXPECT_LT(v, exact);
        EXPECT_NEAR(v / exact, 1.0, 1.2e-3);
        const Bounds<3> box = bounds(t);
        EXPECT_DOUBLE_EQ(box.lo.x(), -1.0);
        EXPECT_DOUBLE_EQ(box.hi.x(), 5.0);
    }
}

TEST(BodyOfRevolution, CylinderIsTheExactPrism) {
    // Between the shoulder and the base every ring has the full count: the cylinder part is
    // the regular prism, whose cross-section is the inscribed n-gon of area n/2 r^2 sin(2pi/n).
    BodySpec b;
    b.nose = NoseKind::cone;
    b.nose_length = 1.0;
    b.length = 4.0;
    b.azimuthal_segments = 64;
    const Triangulation t = make_body_of_revolution(b);
    int on_cylinder = 0;
    for (const Vec3& v : t.vertices)
        if (v.x() >= 1.0 && v.x() < 4.0) {
            ++on_cylinder;
            EXPECT_NEAR(std::hypot(v.y(), v.z()), 0.5, 1e-15);
        }
    EXPECT_EQ(on_cylinder % 64, 0);
    // Cone + prism: the cone's rings halve toward the tip, so compare the prism part only by
    // subtracting the cone made of the same rings, built as a cone of length 1 + short tube.
    BodySpec shorter = b;
    shorter.length = 2.0;
    const double prism = enclosed_volume(t) - enclosed_volume(make_body_of_revolution(shorter));
    EXPECT_NEAR(prism, 2.0 * 32.0 * 0.25 * std::sin(2.0 * pi / 64.0), 1e-13);
    EXPECT_NEAR(faceted_radius(0.5, 64), 0.5 * std::cos(pi / 64.0), 0.0);
}
