// 3D cut cells: plane cuts against a quad-precision reference, degenerate placements (cube on
// cell faces, edges, corners; sphere centred on a cell vertex), split cells (thin plate,
// double wedge).
#include "tests/unit/mesher/cutcell/cutcell_test_support.hpp"

#include "common/shapes/fins.hpp"
#include "common/shapes/solids.hpp"

#include <chrono>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

__extension__ typedef __float128 Quad;

/// Flips the facets if the surface encloses a negative volume.
void orient_outward(Triangulation& t) {
    if (enclosed_volume(t) < 0.0)
        for (auto& f : t.facets) std::swap(f[1], f[2]);
}

/// Fluid geometry of box minus {m . x <= d} (quad precision, orthant inclusion-exclusion).
struct PlaneReference {
    double volume = 0.0;
    Vec3 centroid = Vec3::Zero();
    std::array<double, 6> aperture{};
};

PlaneReference plane_reference(const Bounds<3>& box, const std::array<Quad, 3>& m_in, Quad d_in) {
    // Reflect axes so that m > 0.
    std::array<Quad, 3> m = m_in, lo, hi;
    std::array<int, 3> flip{};
    for (int i = 0; i < 3; ++i) {
        flip[i] = m[i] < 0 ? -1 : 1;
        m[i] *= flip[i];
        lo[i] = flip[i] > 0 ? Quad(box.lo[i]) : -Quad(box.hi[i]);
        hi[i] = flip[i] > 0 ? Quad(box.hi[i]) : -Quad(box.lo[i]);
    }
    const Quad d = d_in;
    Quad vol = 0, mom[3] = {0, 0, 0};
    for (int b = 0; b < 8; ++b) {
        Quad v[3], t = d;
        int sign = 1;
        for (int i = 0; i < 3; ++i) {
            v[i] = (b >> i) & 1 ? hi[i] : lo[i];
            if ((b >> i) & 1) sign = -sign;
            t -= m[i] * v[i];
        }
        if (t <= 0) continue;
        const Quad s = t * t * t / (6 * m[0] * m[1] * m[2]);
        vol += sign * s;
        for (int i = 0; i < 3; ++i) mom[i] += sign * s * (v[i] + t / (4 * m[i]));
    }
    Quad box_vol = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    PlaneReference r;
    const Quad fluid = box_vol - vol;
    r.volume = static_cast<double>(fluid);
    for (int i = 0; i < 3; ++i) {
        const Quad centre = (lo[i] + hi[i]) / 2;
        r.centroid[i] = static_cast<double>(flip[i] * (box_vol * centre - mom[i]) / fluid);
    }
    for (int f = 0; f < 6; ++f) {
        const int a = f / 2, u = (a + 1) % 3, v = (a + 2) % 3;
        const Quad c = f % 2 ? Quad(box.hi[a]) : Quad(box.lo[a]);
        const Quad da = d - m_in[a] * c; // m_a c is reflection invariant
        Quad area = 0;
        for (int b = 0; b < 4; ++b) {
            const Quad vu = b & 1 ? hi[u] : lo[u], vv = b & 2 ? hi[v] : lo[v];
            const Quad t = da - m[u] * vu - m[v] * vv;
            if (t <= 0) continue;
            area += ((b == 1 || b == 2) ? -1 : 1) * t * t / (2 * m[u] * m[v]);
        }
        r.aperture[f] = static_cast<double>((hi[u] - lo[u]) * (hi[v] - lo[v]) - area);
    }
    return r;
}

TEST(CutCell3d, PlaneAtArbitraryOrientationsMatchesAnalyticGeometry) {
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double worst_volume = 0.0, worst_moment = 0.0, worst_aperture = 0.0, worst_closure = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
        Vec3 n(normal(rng), normal(rng), normal(rng));
        n.normalize();
        const double h = trial % 2 ? 1.0 : 0.0625;
        Bounds<3> box;
        box.lo = Vec3(unit(rng), unit(rng), unit(rng)) * 3.0;
        box.hi = box.lo + Vec3::Constant(h);
        const Vec3 p0 = 0.5 * (box.lo + box.hi) + 0.45 * h * Vec3(unit(rng), unit(rng), unit(rng));
        Vec3 e = Vec3::Unit(0);
        if (std::abs(n[0]) > 0.5) e = Vec3::Unit(1);
        const Vec3 t1 = n.cross(e).normalized(), t2 = n.cross(t1);
        Triangulation tet;
        const double big = 12.0 * h;
        for (int i = 0; i < 3; ++i) {
            const double th = 2.0 * M_PI * i / 3.0;
            tet.vertices.push_back(p0 + big * (std::cos(th) * t1 + std::sin(th) * t2));
        }
        tet.vertices.push_back(p0 - 40.0 * h * n);
        tet.facets = {{0, 1, 2}, {1, 0, 3}, {2, 1, 3}, {0, 2, 3}};
        test::set_single_component(tet);
        orient_outward(tet);
        ASSERT_GT(enclosed_volume(tet), 0.0);
        // The exact plane of the top facet as stored (after rounding of its vertices).
        const auto& top = tet.facets[0];
        std::array<Quad, 3> a, b, c, m;
        for (int i = 0; i < 3; ++i) {
            a[i] = tet.vertices[top[0]][i];
            b[i] = tet.vertices[top[1]][i];
            c[i] = tet.vertices[top[2]][i];
        }
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            m[i] = (b[j] - a[j]) * (c[k] - a[k]) - (b[k] - a[k]) * (c[j] - a[j]);
        }
        const Quad d = m[0] * a[0] + m[1] * a[1] + m[2] * a[2];
        const PlaneReference ref = plane_reference(box, m, d);

        const auto facets = test::all_facets(tet);
        const CutCell<3> cell = compute_cut_cell<3>(box, tet, facets, false);
        ASSERT_EQ(cell.regions.size(), 1u) << "trial " << trial;
        const FluidRegion<3>& r = cell.regions[0];
        const double vol = h * h * h;
        worst_volume = std::max(worst_volume, std::abs(r.volume - ref.volume) / vol);
        worst_moment =
            std::max(worst_moment, (r.volume * (r.centroid - ref.centroid)).norm() / (vol * h));
        for (int f = 0; f < 6; ++f)
            worst_aperture =
                std::max(worst_aperture, std::abs(r.faces[f].aperture - ref.aperture[f]) / (h * h));
        worst_closure = std::max(worst_closure, test::closure_error(cell, box));
        EXPECT_LE(test::aperture_consistency(cell), 1e-14 * h * h);
    }
    auto& t = test::cutcell_table();
    EXPECT_TRUE(t.record("plane_400_orientations", "volume_error_rel", 0.0, worst_volume, 1e-12));
    EXPECT_TRUE(t.record("plane_400_orientations", "moment_error_rel", 0.0, worst_moment, 1e-12));
    EXPECT_TRUE(
        t.record("plane_400_orientations", "aperture_error_rel", 0.0, worst_aperture, 1e-12));
    EXPECT_TRUE(t.record("plane_400_orientations", "closure_rel", 0.0, worst_closure, 1e-12));
}

struct CubeCase {
    const char* name;
    Vec3 lo;
    double size;
};

TEST(CutCell3d, CubeOnCellFacesEdgesAndCornersGivesExactVolumes) {
    // Cells of size 1 on the integer grid; the cube's faces, edges and corners on cell faces,
    // edges and corners, or halfway.
    const CubeCase cases[] = {{"cube_on_faces", Vec3(0, 0, 0), 1.0},
                              {"cube_2cells_on_faces", Vec3(0, 0, 0), 2.0},
                              {"cube_faces_on_edges", Vec3(0.5, 0, 0), 1.0},
                              {"cube_on_edges", Vec3(0.5, 0.5, 0), 1.0},
                              {"cube_on_corners", Vec3(0.5, 0.5, 0.5), 1.0},
                              {"cube_half_cell", Vec3(0, 0.5, 0), 0.5},
                              {"cube_quarter_shift", Vec3(0.25, 0, 0.75), 1.5}};
    for (const CubeCase& c : cases) {
        const Triangulation cube = test::box_mesh(c.lo, c.lo + Vec3::Constant(c.size));
        const test::BlockSums sums = test::cut_block<3>(cube, Vec3(-1, -1, -1), 1.0, 5);
        const double expected = 125.0 - c.size * c.size * c.size;
        auto& t = test::cutcell_table();
        EXPECT_TRUE(t.record(c.name, "fluid_volume_error", 0.0, (sums.fluid_volume) - (expected),
                             1e-12 * 125.0))
            << c.name;
        EXPECT_TRUE(t.record(c.name, "closure_rel", 0.0, sums.worst_closure, 1e-12)) << c.name;
        EXPECT_GT(sums.smallest_region, 1e-12) << c.name;
        EXPECT_GT(sums.cut_cells, 0) << c.name;
    }
}

TEST(CutCell3d, SphereCentredOnCellVertexSumsExactly) {
    SphereSpec spec;
    spec.radius = 0.7;
    spec.subdivisions = 3;
    const Triangulation sphere = make_sphere(spec);
    const double body = enclosed_volume(sphere);
    auto& t = test::cutcell_table();
    // 8 cells around the centre.
    const test::BlockSums eight = test::cut_block<3>(sphere, Vec3(-1, -1, -1), 1.0, 2);
    EXPECT_TRUE(t.record("sphere_on_vertex_8_cells", "fluid_volume_error", 0.0,
                         (eight.fluid_volume) - (8.0 - body), 1e-12 * 8.0));
    EXPECT_TRUE(
        t.record("sphere_on_vertex_8_cells", "closure_rel", 0.0, eight.worst_closure, 1e-12));
    EXPECT_EQ(eight.regions, 8);
    // A finer block: many cut cells, vertices of the sphere on grid planes.
    const test::BlockSums fine = test::cut_block<3>(sphere, Vec3(-1, -1, -1), 0.125, 16);
    EXPECT_TRUE(t.record("sphere_on_vertex_4096_cells", "fluid_volume_error", 0.0,
                         (fine.fluid_volume) - (8.0 - body), 1e-12 * 8.0));
    EXPECT_TRUE(
        t.record("sphere_on_vertex_4096_cells", "closure_rel", 0.0, fine.worst_closure, 1e-12));
    EXPECT_GT(fine.smallest_region, 0.0);
}

/// Extrudes the (x, z) polygon along y from y0 to y1 into a closed prism.
Triangulation prism(const std::vector<Vec2>& xz, double y0, double y1) {
    Triangulation t;
    const auto m = static_cast<std::int32_t>(xz.size());
    for (const double y : {y0, y1})
        for (const Vec2& p : xz) t.vertices.emplace_back(p[0], y, p[1]);
    for (std::int32_t i = 0; i < m; ++i) {
        const std::int32_t j = (i + 1) % m;
        t.facets.push_back({i, j, m + j});
        t.facets.push_back({i, m + j, m + i});
    }
    for (std::int32_t i = 1; i + 1 < m; ++i) {
        t.facets.push_back({0, i + 1, i});
        t.facets.push_back({m, m + i, m + i + 1});
    }
    test::set_single_component(t);
    orient_outward(t);
    return t;
}

TEST(CutCell3d, ThinPlateAndDoubleWedgeSplitTheCell) {
    const Bounds<3> box{Vec3(0, 0, 0), Vec3(1, 1, 1)};
    auto& t = test::cutcell_table();
    {
        const double th = 0.01;
        const Triangulation plate =
            test::box_mesh(Vec3(-3, -3, 0.5 - th / 2), Vec3(3, 3, 0.5 + th / 2));
        const CutCell<3> cell = compute_cut_cell<3>(box, plate, test::all_facets(plate), false);
        ASSERT_EQ(cell.regions.size(), 2u);
        for (const auto& r : cell.regions) {
            EXPECT_TRUE(t.record("flat_plate", "region_volume", 0.5 - th / 2, r.volume, 1e-13));
            EXPECT_NEAR(r.faces[0].aperture, 0.5 - th / 2, 1e-13);
        }
        EXPECT_LE(test::closure_error(cell, box), 1e-12);
        // The same plate ending inside the cell: the fluid joins around its edge.
        const Triangulation tip =
            test::box_mesh(Vec3(-3, -3, 0.5 - th / 2), Vec3(0.5, 3, 0.5 + th / 2));
        const CutCell<3> joined = compute_cut_cell<3>(box, tip, test::all_facets(tip), false);
        ASSERT_EQ(joined.regions.size(), 1u);
        EXPECT_TRUE(t.record("flat_plate_tip_in_cell", "region_volume", 1.0 - 0.5 * th,
                             joined.regions[0].volume, 1e-13));
    }
    {
        // Double wedge, chord 4 from x = -1.5, ridge at x = 0.5, half thickness 0.05 there.
        const Triangulation wedge =
            prism({Vec2(-1.5, 0.5), Vec2(0.5, 0.45), Vec2(2.5, 0.5), Vec2(0.5, 0.55)}, -3.0, 3.0);
        const CutCell<3> cell = compute_cut_cell<3>(box, wedge, test::all_facets(wedge), false);
        ASSERT_EQ(cell.regions.size(), 2u);
        for (const auto& r : cell.regions)
            EXPECT_TRUE(t.record("double_wedge", "region_volume", 0.45625, r.volume, 1e-13));
        EXPECT_LE(test::closure_error(cell, box), 1e-12);
    }
}

TEST(CutCell3d, CanardBlockVolumeAndTiming) {
    // RM-1's right canard (the canards recipe defaults) in every cell of size 1/64 D of a block
    // around it, the grid offset so that thin parts straddle cells: the fluid volumes must add
    // up to the block minus the canard, split cells included.
    CanardSetSpec spec;
    Triangulation canard = make_canard_set(spec);
    // Keep the first canard (component 0, spanning +y) only.
    Triangulation one;
    one.vertices = canard.vertices;
    for (std::size_t f = 0; f < canard.facet_count(); ++f)
        if (canard.facet_component[f] == 0) one.facets.push_back(canard.facets[f]);
    canard = std::move(one);
    test::set_single_component(canard);
    const Bounds<3> b = bounds(canard);
    const double h = 1.0 / 64.0;
    const std::size_t nf = canard.facet_count();
    std::vector<Vec3> lo_f(nf), hi_f(nf);
    for (std::size_t f = 0; f < nf; ++f) {
        lo_f[f] = hi_f[f] = canard.vertices[canard.facets[f][0]];
        for (int i = 1; i < 3; ++i) {
            lo_f[f] = lo_f[f].cwiseMin(canard.vertices[canard.facets[f][i]]);
            hi_f[f] = hi_f[f].cwiseMax(canard.vertices[canard.facets[f][i]]);
        }
    }
    const Vec3 origin = b.lo - Vec3(1.21, 1.0, 1.37) * h;
    const Eigen::Vector3i n = ((b.hi - origin) / h).array().ceil().cast<int>() + 1;
    std::vector<std::pair<Bounds<3>, std::vector<std::int32_t>>> cut;
    double fluid = 0.0;
    for (int i = 0; i < n[0]; ++i)
        for (int j = 0; j < n[1]; ++j)
            for (int k = 0; k < n[2]; ++k) {
                const Vec3 lo = origin + h * Vec3(i, j, k);
                const Bounds<3> box{lo, lo + Vec3::Constant(h)};
                std::vector<std::int32_t> touching;
                for (std::size_t f = 0; f < nf; ++f)
                    if ((lo_f[f].array() <= box.hi.array()).all() &&
                        (hi_f[f].array() >= box.lo.array()).all())
                        touching.push_back(static_cast<std::int32_t>(f));
                if (!touching.empty()) {
                    cut.emplace_back(box, std::move(touching));
                    continue;
                }
                std::vector<std::int32_t> ray; // facets that may meet the +x ray from lo
                for (std::size_t f = 0; f < nf; ++f)
                    if (lo_f[f][1] <= lo[1] && hi_f[f][1] >= lo[1] && lo_f[f][2] <= lo[2] &&
                        hi_f[f][2] >= lo[2] && hi_f[f][0] >= lo[0])
                        ray.push_back(static_cast<std::int32_t>(f));
                if (!is_inside_perturbed<3>(lo, canard, ray)) fluid += h * h * h;
            }
    ASSERT_GT(cut.size(), 1000u);
    std::vector<char> seeds;
    const auto all = test::all_facets(canard);
    for (const auto& c : cut) seeds.push_back(is_inside_perturbed<3>(c.first.lo, canard, all));
    CutCell<3> cell;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t c = 0; c < cut.size(); ++c)
        compute_cut_cell<3>(cut[c].first, canard, cut[c].second, seeds[c] != 0, cell);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double worst_closure = 0.0;
    std::size_t split = 0, slivers = 0;
    for (std::size_t c = 0; c < cut.size(); ++c) {
        compute_cut_cell<3>(cut[c].first, canard, cut[c].second, seeds[c] != 0, cell);
        worst_closure = std::max(worst_closure, test::closure_error(cell, cut[c].first));
        split += cell.regions.size() > 1;
        slivers += cell.slivers.size();
        for (const auto& r : cell.regions) fluid += r.volume;
    }
    std::printf("canard: %zu facets, %zu cut cells, %.2f us per cut cell, %zu split, %zu slivers\n",
                nf, cut.size(), 1e6 * seconds / static_cast<double>(cut.size()), split, slivers);
    const double block = n.cast<double>().prod() * h * h * h;
    auto& t = test::cutcell_table();
    EXPECT_TRUE(t.record("rm1_canard_block", "fluid_volume_error", 0.0,
                         (fluid) - (block - enclosed_volume(canard)), 1e-12 * block));
    EXPECT_TRUE(t.record("rm1_canard_block", "closure_rel", 0.0, worst_closure, 1e-12));
    EXPECT_GT(split, 0u);
}

} // namespace
} // namespace cartwheel
