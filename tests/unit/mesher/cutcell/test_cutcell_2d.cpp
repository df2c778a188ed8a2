// 2D cut cells: half-plane cuts against a quad-precision reference, the NACA 0012 trailing
// edge (split and joined cells), a circle centred on a cell vertex, exact polygon cuts on grid
// lines and vertices.
#include "tests/unit/mesher/cutcell/cutcell_test_support.hpp"

#include "common/shapes/airfoils.hpp"

#include <random>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

__extension__ typedef __float128 Quad;

TEST(CutCell2d, HalfPlaneAtArbitraryOrientationsMatchesAnalyticGeometry) {
    std::mt19937_64 rng(777);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double worst_area = 0.0, worst_moment = 0.0, worst_aperture = 0.0, worst_closure = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
        const double angle = M_PI * unit(rng);
        const Vec2 n(std::cos(angle), std::sin(angle));
        const double h = trial % 2 ? 1.0 : 0.01;
        Bounds<2> box;
        box.lo = Vec2(unit(rng), unit(rng)) * 2.0;
        box.hi = box.lo + Vec2::Constant(h);
        const Vec2 p0 = 0.5 * (box.lo + box.hi) + 0.45 * h * Vec2(unit(rng), unit(rng));
        const Vec2 t(-n[1], n[0]); // body on n . x <= n . p0: its loop runs along +t there
        const Polyline tri = test::polygon({p0 - 10 * h * t, p0 + 10 * h * t, p0 - 20 * h * n});
        ASSERT_GT(enclosed_volume(tri), 0.0);
        // Exact line of the edge as stored, in quad precision.
        const Vec2 a = tri.vertices[0], b = tri.vertices[1];
        const Quad m0 = Quad(b[1]) - Quad(a[1]), m1 = Quad(a[0]) - Quad(b[0]);
        const Quad d = m0 * Quad(a[0]) + m1 * Quad(a[1]);
        // Reflect so that m > 0; body = {m . x <= d}.
        Quad m[2] = {m0, m1}, lo[2], hi[2];
        int flip[2];
        for (int i = 0; i < 2; ++i) {
            flip[i] = m[i] < 0 ? -1 : 1;
            m[i] *= flip[i];
            lo[i] = flip[i] > 0 ? Quad(box.lo[i]) : -Quad(box.hi[i]);
            hi[i] = flip[i] > 0 ? Quad(box.hi[i]) : -Quad(box.lo[i]);
        }
        Quad area = 0, mom[2] = {0, 0};
        for (int c = 0; c < 4; ++c) {
            const Quad v[2] = {c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1]};
            const Quad s = d - m[0] * v[0] - m[1] * v[1];
            if (s <= 0) continue;
            const int sign = (c == 1 || c == 2) ? -1 : 1;
            const Quad piece = s * s / (2 * m[0] * m[1]);
            area += sign * piece;
            for (int i = 0; i < 2; ++i) mom[i] += sign * piece * (v[i] + s / (3 * m[i]));
        }
        const Quad box_area = Quad(h) * Quad(h);
        const double fluid = static_cast<double>(box_area - area);
        Vec2 centroid;
        for (int i = 0; i < 2; ++i)
            centroid[i] = static_cast<double>(flip[i] * (box_area * (lo[i] + hi[i]) / 2 - mom[i]) /
                                              (box_area - area));

        const CutCell<2> cell = compute_cut_cell<2>(box, tri, test::all_facets(tri), false);
        ASSERT_EQ(cell.regions.size(), 1u);
        const FluidRegion<2>& r = cell.regions[0];
        worst_area = std::max(worst_area, std::abs(r.volume - fluid) / (h * h));
        worst_moment =
            std::max(worst_moment, (r.volume * (r.centroid - centroid)).norm() / (h * h * h));
        for (int f = 0; f < 4; ++f) {
            const int ax = f / 2, k = 1 - ax;
            const Quad c = f % 2 ? Quad(box.hi[ax]) : Quad(box.lo[ax]);
            // Body part of the side: m_k x_k <= d - m_ax c (m_ax c reflection invariant).
            const Quad lim = (d - (ax == 0 ? m0 : m1) * c) / m[k];
            Quad cut = lim - lo[k];
            if (cut < 0) cut = 0;
            if (cut > hi[k] - lo[k]) cut = hi[k] - lo[k];
            const double ref = h - static_cast<double>(cut);
            worst_aperture = std::max(worst_aperture, std::abs(r.faces[f].aperture - ref) / h);
        }
        worst_closure = std::max(worst_closure, test::closure_error(cell, box));
    }
    auto& t = test::cutcell_table();
    EXPECT_TRUE(t.record("half_plane_400_orientations", "area_error_rel", 0.0, worst_area, 1e-12));
    EXPECT_TRUE(
        t.record("half_plane_400_orientations", "moment_error_rel", 0.0, worst_moment, 1e-12));
    EXPECT_TRUE(
        t.record("half_plane_400_orientations", "aperture_error_rel", 0.0, worst_aperture, 1e-12));
    EXPECT_TRUE(t.record("half_plane_400_orientations", "closure_rel", 0.0, worst_closure, 1e-12));
}

/// Integral over [x0, x1] of the polyline y(x) through pts (x increasing), long double.
long double polyline_integral(const std::vector<Vec2>& pts, double x0, double x1) {
    long double sum = 0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const long double a = pts[i][0], b = pts[i + 1][0];
        const long double lo = std::max<long double>(a, x0), hi = std::min<long double>(b, x1);
        if (hi <= lo) continue;
        const auto y = [&](long double x) {
            return pts[i][1] + (x - a) / (b - a) * (pts[i + 1][1] - pts[i][1]);
        };
        sum += 0.5L * (y(lo) + y(hi)) * (hi - lo);
    }
    return sum;
}

TEST(CutCell2d, NacaTrailingEdgeSplitsAndJoinsCells) {
    const Naca4Spec spec; // NACA 0012, sharp trailing edge at (1, 0)
    const Polyline foil = make_naca4(spec);
    // Upper surface from the leading edge to the trailing edge, lower likewise.
    std::vector<Vec2> upper, lower;
    const std::size_t n = static_cast<std::size_t>(spec.points_per_side);
    for (std::size_t i = 0; i < n; ++i) upper.push_back(foil.vertices[n - 1 - i]);
    lower.push_back(foil.vertices[n - 1]);
    for (std::size_t i = n; i < foil.vertices.size(); ++i) lower.push_back(foil.vertices[i]);
    lower.push_back(foil.vertices[0]);
    ASSERT_LT(upper.front()[0], 1e-12);
    ASSERT_NEAR(upper.back()[0], 1.0, 1e-12);
    const auto facets = test::all_facets(foil);
    auto& t = test::cutcell_table();
    {
        const Bounds<2> box{Vec2(0.95, -0.02), Vec2(0.99, 0.02)};
        const CutCell<2> cell = compute_cut_cell<2>(box, foil, facets, false);
        ASSERT_EQ(cell.regions.size(), 2u);
        const double above =
            static_cast<double>(0.04L * 0.02L - polyline_integral(upper, 0.95, 0.99));
        const double below =
            static_cast<double>(0.04L * 0.02L + polyline_integral(lower, 0.95, 0.99));
        const auto& r = cell.regions;
        const bool first_above = r[0].centroid[1] > r[1].centroid[1];
        EXPECT_TRUE(t.record("naca0012_te_split", "area_above", above,
                             r[first_above ? 0 : 1].volume, 1e-12 * 0.0016));
        EXPECT_TRUE(t.record("naca0012_te_split", "area_below", below,
                             r[first_above ? 1 : 0].volume, 1e-12 * 0.0016));
        EXPECT_LE(test::closure_error(cell, box), 1e-12);
    }
    {
        const Bounds<2> box{Vec2(0.99, -0.01), Vec2(1.01, 0.01)};
        const CutCell<2> cell = compute_cut_cell<2>(box, foil, facets, false);
        ASSERT_EQ(cell.regions.size(), 1u);
        const double body = static_cast<double>(polyline_integral(upper, 0.99, 1.01) -
                                                polyline_integral(lower, 0.99, 1.01));
        EXPECT_TRUE(t.record("naca0012_te_joined", "area", 0.0004 - body, cell.regions[0].volume,
                             1e-12 * 0.0004));
    }
}

TEST(CutCell2d, CircleCentredOnCellVertexSumsExactly) {
    CircleSpec spec;
    spec.radius = 0.7;
    spec.segments = 64; // vertices at 0, 90, 180, 270 deg lie on grid lines
    const Polyline circle = make_circle(spec);
    const double body = enclosed_volume(circle);
    auto& t = test::cutcell_table();
    const test::BlockSums four = test::cut_block<2>(circle, Vec2(-1, -1), 1.0, 2);
    EXPECT_TRUE(t.record("circle_on_vertex_4_cells", "fluid_area_error", 0.0,
                         (four.fluid_volume) - (4.0 - body), 4e-12));
    EXPECT_EQ(four.regions, 4);
    const test::BlockSums fine = test::cut_block<2>(circle, Vec2(-1, -1), 0.0625, 32);
    EXPECT_TRUE(t.record("circle_on_vertex_1024_cells", "fluid_area_error", 0.0,
                         (fine.fluid_volume) - (4.0 - body), 4e-12));
    EXPECT_TRUE(
        t.record("circle_on_vertex_1024_cells", "closure_rel", 0.0, fine.worst_closure, 1e-12));
}

TEST(CutCell2d, PolygonsOnGridLinesAndVerticesCutExactly) {
    struct Case {
        const char* name;
        std::vector<Vec2> pts;
    };
    const Case cases[] = {
        {"square_on_cell_sides", {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}},
        {"diamond_on_vertices", {Vec2(1, 0), Vec2(2, 1), Vec2(1, 2), Vec2(0, 1)}},
        {"l_shape_on_lines",
         {Vec2(0, 0), Vec2(2, 0), Vec2(2, 0.5), Vec2(0.5, 0.5), Vec2(0.5, 2), Vec2(0, 2)}},
        {"thin_strip_split", {Vec2(-1, 0.5), Vec2(3, 0.5), Vec2(3, 0.51), Vec2(-1, 0.51)}},
    };
    auto& t = test::cutcell_table();
    for (const Case& c : cases) {
        const Polyline p = test::polygon(c.pts);
        const double body = enclosed_volume(p);
        ASSERT_GT(body, 0.0) << c.name;
        const test::BlockSums sums = test::cut_block<2>(p, Vec2(-2, -2), 1.0, 6);
        EXPECT_TRUE(
            t.record(c.name, "fluid_area_error", 0.0, (sums.fluid_volume) - (36.0 - body), 36e-12))
            << c.name;
        EXPECT_TRUE(t.record(c.name, "closure_rel", 0.0, sums.worst_closure, 1e-12)) << c.name;
        EXPECT_GT(sums.smallest_region, 1e-12) << c.name;
    }
    // The strip splits the cells it crosses into two regions.
    const Polyline strip = test::polygon(cases[3].pts);
    const Bounds<2> box{Vec2(0, 0), Vec2(1, 1)};
    const CutCell<2> cell = compute_cut_cell<2>(box, strip, test::all_facets(strip), false);
    ASSERT_EQ(cell.regions.size(), 2u);
    EXPECT_NEAR(cell.regions[0].volume + cell.regions[1].volume, 0.99, 1e-14);
    EXPECT_NEAR(std::min(cell.regions[0].volume, cell.regions[1].volume), 0.49, 1e-14);
}

} // namespace
} // namespace cartwheel
