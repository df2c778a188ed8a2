// 2D shapes: NACA 4-digit (Vassberg-Jameson closure), wedge, circle.
#include "common/shapes/airfoils.hpp"
#include "shape_test_support.hpp"

#include <cmath>
#include <numbers>

using namespace cartwheel;
using cartwheel::test::expect_valid_surface;

namespace {

constexpr double pi = std::numbers::pi;

/// Exact area of the closed symmetric section: twice the integral of the half-thickness.
/// With x_end the polynomial's root, T(x) = y(x x_end) / x_end, so
/// A = 2 / x_end^2 * 5 t [0.2969 (2/3) X^1.5 - 0.1260 X^2/2 - 0.3516 X^3/3 + 0.2843 X^4/4
///     - 0.1015 X^5/5] at X = x_end.
double naca00_area(double t) {
    const double x = naca4_extended_chord();
    const double integral = 0.2969 * 2.0 / 3.0 * std::pow(x, 1.5) - 0.1260 * x * x / 2.0 -
                            0.3516 * std::pow(x, 3) / 3.0 + 0.2843 * std::pow(x, 4) / 4.0 -
                            0.1015 * std::pow(x, 5) / 5.0;
    return 2.0 / (x * x) * 5.0 * t * integral;
}

/// The leading term of the inscribed-polygon area deficit: each segment between parameter
/// values beta and beta + h (x = (1 - cos beta) / 2, the cosine spacing, h = pi / n) cuts off
/// (h^3 / 12) |x' y'' - y' x''|, so the deficit is (h^2 / 12) times the integral of
/// |x' y'' - y' x''| over beta in [0, pi], for each of the two surfaces.
double polygon_deficit_estimate(double t, int n) {
    auto y = [&](double b) {
        return naca4_half_thickness(t, NacaClosure::extended, 0.5 * (1.0 - std::cos(b)));
    };
    const int m = 20000;
    const double db = pi / m;
    double integral = 0.0;
    for (int i = 1; i < m; ++i) { // central differences; the end points carry no weight
        const double b = i * db;
        const double e = 1e-4;
        const double xp = 0.5 * std::sin(b), xpp = 0.5 * std::cos(b);
        const double yp = (y(b + e) - y(b - e)) / (2 * e);
        const double ypp = (y(b + e) - 2 * y(b) + y(b - e)) / (e * e);
        integral += std::abs(xp * ypp - yp * xpp) * db;
    }
    const double h = pi / n;
    return 2.0 * h * h / 12.0 * integral;
}

} // namespace

TEST(Naca4, ExtendedChordIsVassbergJameson) {
    EXPECT_NEAR(naca4_extended_chord(), 1.008930411365, 1e-12);
    EXPECT_NEAR(naca4_half_thickness(0.12, NacaClosure::extended, 1.0), 0.0, 1e-16);
    EXPECT_NEAR(naca4_half_thickness(0.12, NacaClosure::modified, 1.0), 0.0, 1e-16);
    EXPECT_GT(naca4_half_thickness(0.12, NacaClosure::extended, 0.3), 0.059);
}

TEST(Naca4, Naca0012IsClosedUnitChordSharpAndHasTheIntegralArea) {
    Naca4Spec a; // 0012, extended closure, 257 points a side
    const Polyline p = make_naca4(a);
    ASSERT_EQ(p.vertex_count(), 512u);
    expect_valid_surface(p, "naca0012", 1);
    const Bounds<2> box = bounds(p);
    EXPECT_EQ(box.lo.x(), 0.0);
    EXPECT_EQ(box.hi.x(), 1.0);
    EXPECT_EQ(p.vertices[0], Vec2(1.0, 0.0)); // the trailing edge
    // Sharp: the two segments meeting at the TE are a finite angle apart (the closed
    // polynomial's slope at x_end gives about 16 deg) and no other segment touches it.
    const Vec2 upper = p.vertices[1] - p.vertices[0];
    const Vec2 lower = p.vertices.back() - p.vertices[0];
    const double angle = std::acos(upper.normalized().dot(lower.normalized())) * 180.0 / pi;
    EXPECT_GT(angle, 14.0);
    EXPECT_LT(angle, 18.0);
    int at_te = 0;
    for (const auto& f : p.facets) at_te += (f[0] == 0) + (f[1] == 0);
    EXPECT_EQ(at_te, 2);

    // Area: the inscribed polygon's deficit is O(1/n^2); bound it by its leading term.
    const double exact = naca00_area(0.12);
    const double deficit = exact - enclosed_volume(p);
    const double estimate = polygon_deficit_estimate(0.12, 256);
    EXPECT_GT(deficit, 0.5 * estimate);
    EXPECT_LT(deficit, 1.5 * estimate);
    EXPECT_LT(deficit, 5e-5 * exact); // 2.5e-5 with 256 segments a side
    // ... and it falls at second order.
    a.points_per_side = 1025;
    const double finer = exact - enclosed_volume(make_naca4(a));
    EXPECT_NEAR(std::log2(deficit / finer) / 2.0, 2.0, 0.1); // 4x the points
}

TEST(Naca4, CamberedAndPitchedSections) {
    Naca4Spec a;
    ASSERT_EQ(set_naca4_digits(a, "2412"), "");
    EXPECT_DOUBLE_EQ(a.max_camber, 0.02);
    EXPECT_DOUBLE_EQ(a.camber_position, 0.4);
    const Polyline p = make_naca4(a);
    expect_valid_surface(p, "naca2412", 1);
    // Upper and lower vertices of the same station straddle the mean line, whose maximum is
    // 0.02 at x = 0.4: the mid-point of the station nearest 0.4 is at about 0.02.
    const int n = a.points_per_side - 1;
    int best = 1;
    for (int i = 1; i < n; ++i)
        if (std::abs(0.5 * (1 - std::cos(pi * i / n)) - 0.4) <
            std::abs(0.5 * (1 - std::cos(pi * best / n)) - 0.4))
            best = i;
    const Vec2 up = p.vertices[static_cast<std::size_t>(n - best)];
    const Vec2 low = p.vertices[static_cast<std::size_t>(n + best)];
    EXPECT_NEAR(0.5 * (up.y() + low.y()), 0.02, 2e-4);
    EXPECT_EQ(set_naca4_digits(a, "2012").empty(), false);
    EXPECT_EQ(set_naca4_digits(a, "00x2").empty(), false);

    // Pitch nose up 10 deg about the quarter chord: the LE rises, the TE drops, area kept.
    Naca4Spec pitched;
    pitched.pitch = 10.0;
    pitched.chord = 2.0;
    const Polyline q = make_naca4(pitched);
    const Vec2 le = q.vertices[static_cast<std::size_t>(pitched.points_per_side - 1)];
    EXPECT_NEAR(le.y(), 0.5 * std::sin(10.0 * pi / 180.0), 1e-15);
    EXPECT_LT(q.vertices[0].y(), 0.0);
    EXPECT_NEAR(enclosed_volume(q), 4.0 * enclosed_volume(make_naca4(Naca4Spec{})), 1e-14);
}

TEST(Wedge, AreaIsExact) {
    for (double angle : {5.0, 20.0, 45.0}) {
        WedgeSpec w;
        w.half_angle = angle;
        w.length = 1.5;
        w.apex = Vec2(-0.3, 0.1);
        w.segments = 7;
        const Polyline p = make_wedge(w);
        const double exact = 1.5 * 1.5 * std::tan(angle * pi / 180.0);
        EXPECT_NEAR(enclosed_volume(p), exact, 1e-14 * exact);
        expect_valid_surface(p, "wedge", 1);
        EXPECT_EQ(bounds(p).lo.x(), -0.3);
    }
}

TEST(Circle, AreaIsTheInscribedPolygon) {
    for (int n : {3, 4, 17, 256, 4096}) {
        CircleSpec c;
        c.segments = n;
        c.radius = 0.8;
        c.centre = Vec2(2.0, -1.0);
        const Polyline p = make_circle(c);
        const double exact = 0.5 * n * 0.64 * std::sin(2.0 * pi / n);
        EXPECT_NEAR(enclosed_volume(p), exact, 1e-14 * exact) << n;
        expect_valid_surface(p, "circle", 1);
    }
}
