// Robustness campaign of the surface union (issue 23): seeded random arrangements of the
// components users make, each meshed end to end. Every arrangement must mesh, with the
// volume identity fluid + body = box to 1e-12 relative, every control volume closed to 1e-12
// of its face area, and the union's volume between the largest shell's and the sum of the
// shells'. A failure prints the seed and the case text (or placement) that reproduces it.
//
// 3D: missiles from the recipe (cone, hemisphere or ogive nose; 64 to 512 azimuthal
// segments, so fin planes fall on body vertices and edges; 3, 4, 6 or 8 tails at rolls of
// exactly 0, 11.25, 22.5, 30, 45, 60 or 90 deg, mostly uncanted; roots flush with the base,
// overhanging it or ahead of it; none, two or four canards at 0, +-15 (the actuator's limit)
// or 7.3 deg), and two copies of a real Cart3D file placed to intersect.
// 2D: an airfoil with a flap, and circles touching or overlapping at exact angles.
// Touching parts (3D and 2D): boxes sharing part of a face, a fin whose root face lies in a
// flat facet of a polygonal cylinder, boxes touching along an edge, a wedge lying on its edge
// on a face or along an edge, a box or a pyramid touching at a point, a face and an edge
// contact in one group, a U of bars that touches itself along edges, a ring of bars that
// touches itself at a point; rectangles sharing part
// of a side, touching at a corner, a U of bars closed at two corners. Each is moved by an
// exact symmetry and a shift, so the contacts stay exact, and its union's volume is known.
//
// Counts: `Campaign.*` runs the CI share (label unit); the DISABLED_ `CampaignSlow.*` tests
// run ten times as many other seeds (ctest label slow, test_union_campaign_slow).
#include "common/geometry/checks.hpp"
#include "common/geometry/surface_io.hpp"
#include "mesher/build_mesh.hpp"
#include "mesher/case_geometry.hpp"

#include "tests/support/fpe.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/unit/mesher/contact_shapes.hpp"
#include "tests/unit/mesher/mesh_case.hpp"
#include "tests/unit/mesher/mesh_invariants.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <numeric>
#include <random>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

using namespace cartwheel;

namespace {

template <class T> const T& pick(std::mt19937_64& rng, const std::vector<T>& options) {
    return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
}

bool chance(std::mt19937_64& rng, double p) {
    return std::uniform_real_distribution<>(0, 1)(rng) < p;
}

/// The [[geometry.part]] of a random missile. The light mix (CI) draws 384 and 512 azimuthal
/// segments rarely: their nose and base caps make 200-400k triangles, 5-10 s an arrangement.
std::string random_missile(std::uint64_t seed, bool light) {
    std::mt19937_64 rng(seed);
    std::string body;
    double nose_length = 0.5;
    const std::string nose = pick<std::string>(rng, {"cone", "hemisphere", "tangent_ogive"});
    if (nose == "cone") {
        const double angle = pick<double>(rng, {10.0, 15.0, 20.0});
        nose_length = 0.5 / std::tan(angle * std::numbers::pi / 180.0);
        body = fmt::format("nose = \"cone\", half_angle = {}", angle);
    } else if (nose == "tangent_ogive") {
        nose_length = pick<double>(rng, {1.5, 2.5});
        body = fmt::format("nose = \"tangent_ogive\", nose_length = {}", nose_length);
    } else {
        body = "nose = \"hemisphere\"";
    }
    const double length = pick<double>(rng, {6.0, 8.0, 10.0});
    const int segments = light ? pick<int>(rng, {64, 64, 64, 64, 96, 96, 96, 128, 128, 128, 128,
                                                 192, 192, 192, 256, 256, 256, 384, 512})
                               : pick<int>(rng, {64, 96, 128, 192, 256, 384, 512});
    body += fmt::format(", length = {}, azimuthal_segments = {}, axial_spacing = 0.5", length,
                        segments);

    const int tails = pick<int>(rng, {3, 4, 6, 8});
    const double roll = pick<double>(rng, {0.0, 11.25, 22.5, 30.0, 45.0, 60.0, 90.0});
    const double cant = chance(rng, 0.75) ? 0.0 : pick<double>(rng, {0.5, 1.0, -1.0});
    const double root = pick<double>(rng, {0.5, 0.6, 1.0, 1.5});
    const double tip = std::min(root, pick<double>(rng, {0.3, 0.5, 1.0}));
    const double span = pick<double>(rng, {0.5, 1.0});
    const std::string section = pick<std::string>(rng, {"wedged_plate", "double_wedge"});
    std::string position; // flush with the base by default
    const int where = std::uniform_int_distribution<>(0, 4)(rng);
    if (where == 0)
        position = fmt::format(", root_te_x = {}", length + pick<double>(rng, {0.1, 0.25}));
    if (where == 1) position = fmt::format(", root_te_x = {}", length - 1.0);
    const std::string tail_text =
        fmt::format("count = {}, roll = {}, cant = {}, root_chord = {}, tip_chord = {}, span = {}, "
                    "section = \"{}\", spacing = 0.25{}",
                    tails, roll, cant, root, tip, span, section, position);

    const int canards = pick<int>(rng, {0, 0, 2, 4});
    std::string canard_text = "count = 0";
    if (canards > 0)
        canard_text =
            fmt::format("count = {}, roll = {}, deflection = {}, hinge_x = {}, spacing = 0.125",
                        canards, pick<double>(rng, {0.0, 45.0}),
                        pick<double>(rng, {0.0, 15.0, -15.0, 7.3}), std::ceil(nose_length) + 1.0);
    return fmt::format("[[geometry.part]]\nshape = \"missile\"\nbody = {{ {} }}\n"
                       "canards = {{ {} }}\ntails = {{ {} }}\n",
                       body, canard_text, tail_text);
}

const test::TestDomain missile_domain{"[-6.0, -8.0, -8.0]", "[26.0, 8.0, 8.0]", "[2, 1, 1]"};

/// A copy of `a` whose components are named NAME_copy and tagged 1000 higher, to be appended
/// to `a` as other components.
Triangulation renamed_copy(const Triangulation& a) {
    Triangulation b = a;
    for (auto& comp : b.components) {
        comp.name += "_copy";
        comp.tag += 1000;
    }
    return b;
}

/// Meshes `surface` (checked: `report`) in the domain of `c` and checks the invariants;
/// returns "" or what failed.
template <int Dim> std::string mesh_and_check(const Case& c, const Surface<Dim>& surface,
                                              const SurfaceReport& report) {
    test::FpeTrapsOff traps;
    double largest = 0.0, sum = 0.0;
    for (const Shell& s : report.shells) {
        largest = std::max(largest, s.volume);
        sum += s.volume;
    }
    MeshSummary s;
    const CartesianMesh<Dim> m = build_cut_cell_mesh(c, surface, MeshOptions{2, {}, 0}, s);
    const double balance = (s.fluid_volume + s.body_volume - s.box_volume) / s.box_volume;
    const double closure = test::worst_closure(m);
    std::string problems;
    if (const std::string bad = check_mesh(m); !bad.empty())
        problems += "check_mesh: " + bad + "; ";
    if (!(std::abs(balance) <= 1e-12)) problems += fmt::format("volume identity {:.3g}; ", balance);
    if (!(closure <= 1e-12)) problems += fmt::format("closure {:.3g}; ", closure);
    if (!(s.body_volume >= largest * (1 - 1e-12) && s.body_volume <= sum * (1 + 1e-12)))
        problems += fmt::format("union volume {} outside [{}, {}]; ", s.body_volume, largest, sum);
    return problems;
}

/// Runs `count` missile arrangements from `first_seed`; returns the failures.
int missile_campaign(std::uint64_t first_seed, int count, bool light) {
    if (!std::getenv("CAMPAIGN_VERBOSE")) spdlog::set_level(spdlog::level::warn);
    int failures = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
        const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
        const std::string part = random_missile(seed, light);
        std::string what;
        const auto one = std::chrono::steady_clock::now();
        try {
            const Case c = test::mesh_case_3d(fmt::format("campaign_missile_{}", first_seed), 4,
                                              part, missile_domain);
            test::FpeTrapsOff traps;
            const CaseSurface<3> placed = assemble_case_surface<3>(c, 0);
            what = mesh_and_check<3>(c, placed.surface, placed.report);
        } catch (const std::exception& e) {
            what = e.what();
        }
        if (std::getenv("CAMPAIGN_VERBOSE"))
            std::printf(
                "seed %llu: %.3f s\n%s", static_cast<unsigned long long>(seed),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - one).count(),
                part.c_str());
        if (!what.empty()) {
            ++failures;
            ADD_FAILURE() << "missile seed " << seed << ": " << what
                          << "\nto reproduce, mesh this geometry (max_level 4) in the domain lo = "
                          << missile_domain.lo << ", hi = " << missile_domain.hi
                          << ", root_cells = " << missile_domain.root_cells << ":\n"
                          << part;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("missile campaign: %d arrangements from seed %llu, %d failures, %.3f s each\n",
                count, static_cast<unsigned long long>(first_seed), failures, seconds / count);
    spdlog::set_level(spdlog::level::info);
    return failures;
}

/// Two copies of a Cart3D file, the second turned about a random axis by an exact angle and
/// moved by a fraction of its size, so that they intersect. (Two bullets a diameter apart,
/// which touch along a line, are TwoBulletsADiameterApartMesh.)
int cart3d_campaign(std::uint64_t first_seed, int count) {
    if (!std::getenv("CAMPAIGN_VERBOSE")) spdlog::set_level(spdlog::level::warn);
    int failures = 0;
    const std::vector<std::string> files = {"bullet.tri", "bullet-components.tri",
                                            "ellipsoid-binary-le.lr4.tri"};
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
        const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
        std::mt19937_64 rng(seed);
        const std::string file = pick(rng, files);
        const double angle = pick<double>(rng, {0.0, 30.0, 45.0, 90.0, 180.0});
        const int axis = std::uniform_int_distribution<>(0, 2)(rng);
        const double shift = pick<double>(rng, {0.0, 0.0625, 0.125, 0.2});
        const int shift_axis = std::uniform_int_distribution<>(0, 2)(rng);
        const std::string recipe = fmt::format(
            "{} and a copy turned {} deg about axis {} (about its box centre) and moved by {} "
            "of its size along axis {}",
            file, angle, axis, shift, shift_axis);
        std::string what;
        try {
            test::FpeTrapsOff traps;
            Triangulation a = read_surface(test::shared_dir() / "data/cart3d" / file);
            Triangulation b = renamed_copy(a);
            const Bounds<3> box = bounds(a);
            const Vec3 centre = (box.lo + box.hi) / 2.0;
            const double size = (box.hi - box.lo).maxCoeff();
            // Quarter turns exactly (a rounded cos 90 deg would move every vertex by an ulp:
            // two copies an ulp apart are a different test, see the note on issue 23).
            Eigen::Matrix3d turn =
                Eigen::AngleAxisd(angle * std::numbers::pi / 180.0, Vec3::Unit(axis))
                    .toRotationMatrix();
            if (std::fmod(angle, 90.0) == 0.0) turn = turn.array().round().matrix();
            if (angle != 0.0)
                for (Vec3& v : b.vertices) v = centre + turn * (v - centre);
            for (Vec3& v : b.vertices) v += shift * size * Vec3::Unit(shift_axis);
            a.append(b);
            const Vec3 lo = centre - Vec3::Constant(2.0 * size);
            const Vec3 hi = centre + Vec3::Constant(2.0 * size);
            const test::TestDomain domain{fmt::format("[{}, {}, {}]", lo.x(), lo.y(), lo.z()),
                                          fmt::format("[{}, {}, {}]", hi.x(), hi.y(), hi.z()),
                                          "[1, 1, 1]"};
            const Case c = test::mesh_case_3d(fmt::format("campaign_cart3d_{}", first_seed), 6,
                                              "[[geometry.part]]\nshape = \"sphere\"\n", domain);
            what = mesh_and_check<3>(c, a, check_surface(a, recipe));
        } catch (const std::exception& e) {
            what = e.what();
        }
        if (!what.empty()) {
            ++failures;
            ADD_FAILURE() << "cart3d seed " << seed << ": " << what << "\n" << recipe;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("cart3d campaign: %d arrangements from seed %llu, %d failures, %.3f s each\n",
                count, static_cast<unsigned long long>(first_seed), failures, seconds / count);
    spdlog::set_level(spdlog::level::info);
    return failures;
}

/// The [[geometry.part]] tables of a random 2D arrangement: an airfoil with an overlapping
/// flap (deflections of exactly 0 to 45 deg), or two overlapping circles whose centres lie at
/// an exact angle (their polygons' vertices then fall on each other's edges and vertices).
std::string random_2d(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    if (chance(rng, 0.5)) {
        const std::string main = pick<std::string>(rng, {"0012", "2412", "4412"});
        const double pitch = pick<double>(rng, {0.0, 5.0, 10.0});
        const double flap = pick<double>(rng, {0.0, 10.0, 20.0, 30.0, 45.0});
        const double x = pick<double>(rng, {0.8, 0.85, 0.9, 0.95});
        const double y = pick<double>(rng, {-0.03, -0.01, 0.0});
        const int points = pick<int>(rng, {65, 129, 257});
        return fmt::format(
            "[[geometry.part]]\nshape = \"naca4\"\nname = \"main\"\ndigits = \"{}\"\n"
            "pitch = {}\npitch_axis = 1.0\npoints_per_side = {}\n"
            "[[geometry.part]]\nshape = \"naca4\"\nname = \"flap\"\ndigits = \"0012\"\n"
            "chord = 0.3\nleading_edge = [{}, {}]\npitch = {}\npitch_axis = 0.0\n"
            "points_per_side = {}\n",
            main, pitch, points, x, y, flap, points);
    }
    const int n = pick<int>(rng, {64, 128, 256, 360});
    const double rb = pick<double>(rng, {0.25, 0.5});
    const double d = pick<double>(rng, {0.3, 0.5, 0.6, 0.7});
    const double angle = pick<double>(rng, {0.0, 22.5, 30.0, 45.0, 90.0, 180.0});
    const double t = angle * std::numbers::pi / 180.0;
    return fmt::format("[[geometry.part]]\nshape = \"circle\"\nname = \"a\"\nradius = 0.5\n"
                       "segments = {}\n"
                       "[[geometry.part]]\nshape = \"circle\"\nname = \"b\"\nradius = {}\n"
                       "segments = {}\ncentre = [{:.17g}, {:.17g}]\n",
                       n, rb, n, d * std::cos(t), d * std::sin(t));
}

int campaign_2d(std::uint64_t first_seed, int count) {
    if (!std::getenv("CAMPAIGN_VERBOSE")) spdlog::set_level(spdlog::level::warn);
    int failures = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
        const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
        const std::string parts = random_2d(seed);
        const std::string text = "[case]\nname = \"campaign_2d\"\ndimension = 2\n[geometry]\n"
                                 "max_level = 7\n" +
                                 parts +
                                 "[domain]\nlo = [-4.0, -4.0]\nhi = [4.0, 4.0]\n"
                                 "root_cells = [1, 1]\n[freestream]\nmach = 0.5\n"
                                 "[reference]\nlength = 1.0\nmoment_centre = [0.0, 0.0]\n";
        std::string what;
        try {
            const Case c = test::mesh_case(fmt::format("campaign_2d_{}", first_seed), text);
            test::FpeTrapsOff traps;
            const CaseSurface<2> placed = assemble_case_surface<2>(c, 0);
            what = mesh_and_check<2>(c, placed.surface, placed.report);
        } catch (const std::exception& e) {
            what = e.what();
        }
        if (!what.empty()) {
            ++failures;
            ADD_FAILURE() << "2D seed " << seed << ": " << what << "\ncase:\n" << text;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("2D campaign: %d arrangements from seed %llu, %d failures, %.3f s each\n", count,
                static_cast<unsigned long long>(first_seed), failures, seconds / count);
    spdlog::set_level(spdlog::level::info);
    return failures;
}

/// A random arrangement of parts that touch (issue 23), 3D or 2D, with the exact volume of
/// their union (the parts overlap nowhere, or in boxes whose volume is known), and the text
/// that reproduces it.
template <int Dim> struct ContactArrangement {
    Surface<Dim> surface;
    double volume = 0.0;
    std::string recipe;
};

/// "(x, y, z)" of a point, for the recipes.
template <int Dim> std::string coords(const Vec<Dim>& v) {
    return fmt::format("({})", fmt::join(v.data(), v.data() + Dim, ", "));
}

/// Volume of the intersection of the boxes [alo, ahi] and [blo, bhi].
template <int Dim> double box_overlap(const Vec<Dim>& alo, const Vec<Dim>& ahi, const Vec<Dim>& blo,
                                      const Vec<Dim>& bhi) {
    double v = 1.0;
    for (int d = 0; d < Dim; ++d)
        v *= std::max(0.0, std::min(ahi[d], bhi[d]) - std::max(alo[d], blo[d]));
    return v;
}

/// Moves `s` by an exact symmetry (axes permuted, signs flipped) and a translation, both the
/// same for every part, so that coordinates equal before are equal after: every contact stays
/// exact. The translation is 0 or off the dyadic numbers (then no grid plane meets a contact).
template <int Dim> void exact_move(std::mt19937_64& rng, Surface<Dim>& s, std::string& recipe) {
    std::array<int, Dim> axes;
    std::iota(axes.begin(), axes.end(), 0);
    std::shuffle(axes.begin(), axes.end(), rng);
    Vec<Dim> sign, shift;
    for (int d = 0; d < Dim; ++d) {
        sign[d] = chance(rng, 0.5) ? -1.0 : 1.0;
        shift[d] = 0.0;
    }
    const bool off_grid = chance(rng, 0.5);
    if (off_grid)
        for (int d = 0; d < Dim; ++d) shift[d] = pick<double>(rng, {0.1, 0.3, -0.7, 1.0 / 3.0});
    for (Vec<Dim>& v : s.vertices) {
        Vec<Dim> w;
        for (int d = 0; d < Dim; ++d)
            w[d] = sign[d] * v[axes[static_cast<std::size_t>(d)]] + shift[d];
        v = w;
    }
    // A reflection turns the orientation inside out.
    double det = 1.0;
    for (int d = 0; d < Dim; ++d) det *= sign[d];
    for (int i = 0; i < Dim; ++i)
        for (int j = i + 1; j < Dim; ++j)
            if (axes[static_cast<std::size_t>(i)] > axes[static_cast<std::size_t>(j)]) det = -det;
    if (det < 0)
        for (auto& f : s.facets) std::swap(f[0], f[1]);
    recipe += fmt::format("; then axes ({}), signs {}, shifted by {}", fmt::join(axes, ", "),
                          coords<Dim>(sign), coords<Dim>(shift));
}

ContactArrangement<3> random_contact_3d(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    ContactArrangement<3> a;
    const auto eighths = [&](int lo, int hi) {
        return std::uniform_int_distribution<>(lo, hi)(rng) / 8.0;
    };
    const Vec3 lo(0, 0, 0), hi(1, 1, 1);
    Triangulation base = test::box("a", lo, hi);
    const int kind = std::uniform_int_distribution<>(0, 5)(rng);
    if (kind == 0) { // face contact: b on the face x = 1, any part of it, or standing on it
        const Vec3 blo(1.0, eighths(-4, 6), eighths(-4, 6));
        const Vec3 bhi(1.0 + eighths(1, 8), blo.y() + eighths(1, 8), blo.z() + eighths(1, 8));
        a.surface = test::joined<3>({base, test::box("b", blo, bhi)});
        a.volume = 1.0 + (bhi - blo).prod();
        a.recipe = fmt::format("box a [0, 1]^3, box b [{}, {}]", coords(blo), coords(bhi));
    } else if (kind == 1) { // a fin's root face in the top facet of a polygonal cylinder
        const int n = pick<int>(rng, {16, 32, 64, 128});
        const double r = 0.5;
        const Triangulation body = test::ngon_prism("body", n, r, -1.0, 2.0);
        const double z = test::top_facet_z(r, n), w = test::top_facet_half_width(r, n);
        const double half = chance(rng, 0.3) ? w : w * pick<double>(rng, {0.25, 0.5, 0.75});
        const double x0 = eighths(-8, 8), chord = eighths(1, 8), span = eighths(2, 8);
        const Triangulation fin = test::box("fin", {x0, -half, z}, {x0 + chord, half, z + span});
        a.surface = test::joined<3>({body, fin});
        a.volume = enclosed_volume(body) + enclosed_volume(fin);
        a.recipe = fmt::format("{}-gon cylinder r 0.5 x in [-1, 2], fin x in [{}, {}], half "
                               "width {} of the facet's {}, span {}",
                               n, x0, x0 + chord, half, w, span);
    } else if (kind == 2) { // edge contact: b across the edge x = y = 1, all or part of it
        const Vec3 blo(1.0, 1.0, eighths(-4, 6));
        const Vec3 bhi(1.0 + eighths(1, 8), 1.0 + eighths(1, 8), blo.z() + eighths(1, 8));
        a.surface = test::joined<3>({base, test::box("b", blo, bhi)});
        a.volume = 1.0 + (bhi - blo).prod();
        a.recipe = fmt::format("box a [0, 1]^3, box b [{}, {}]", coords(blo), coords(bhi));
    } else if (kind == 3) { // a wedge on its edge: on the top face, along its edge, across it
        const double y0 = pick<double>(rng, {0.5, 1.0, 0.25});
        const double x0 = eighths(-4, 6), len = eighths(1, 8), h = eighths(1, 4);
        const double z1 = 1.0 + eighths(1, 8);
        a.surface = test::joined<3>({base, test::wedge("w", x0, x0 + len, y0, 1.0, h, z1)});
        a.volume = 1.0 + len * h * (z1 - 1.0);
        a.recipe = fmt::format("box a [0, 1]^3, wedge x in [{}, {}], edge y {} z 1, top z {} "
                               "half width {}",
                               x0, x0 + len, y0, z1, h);
    } else if (kind == 4) { // point contact: a box at a vertex, a pyramid's apex on the top
        if (chance(rng, 0.3)) {
            const Vec3 bhi(1.0 + eighths(1, 8), 1.0 + eighths(1, 8), 1.0 + eighths(1, 8));
            a.surface = test::joined<3>({base, test::box("b", hi, bhi)});
            a.volume = 1.0 + (bhi - hi).prod();
            a.recipe = fmt::format("box a [0, 1]^3, box b [(1, 1, 1), {}]", coords(bhi));
        } else {
            const Vec3 apex(pick<double>(rng, {0.5, 1.0, 0.375}), pick<double>(rng, {0.5, 1.0}),
                            1.0);
            const double w = eighths(1, 4), h = eighths(1, 8);
            a.surface = test::joined<3>({base, test::pyramid("p", apex, w, h)});
            a.volume = 1.0 + 4.0 * w * w * h / 3.0;
            a.recipe = fmt::format("box a [0, 1]^3, pyramid apex {}, half width {}, height {}",
                                   coords(apex), w, h);
        }
    } else { // mixed: b sharing part of a's face x = 1, c touching b along an edge; a U of
             // overlapping bars closed by one touching two of them along an edge each; or a
             // ring of bars whose last touches the first at a corner (a shell touching itself
             // at a point)
        const int mixed = std::uniform_int_distribution<>(0, 2)(rng);
        if (mixed == 2) {
            const double h = pick<double>(rng, {1.0, 1.5});
            const Vec3 alo(0, 0, 0), ahi(3, 1, 1), blo(2, 0, 0), bhi(3, 3, 1 + h);
            const Vec3 flo(-1, 2, 1), fhi(2.5, 3, 1 + h), clo(-1, 1, 1), chi(0, 2, 1 + h);
            a.surface = test::joined<3>({test::box("a", alo, ahi), test::box("b", blo, bhi),
                                         test::box("f", flo, fhi), test::box("c", clo, chi)});
            a.volume = (ahi - alo).prod() + (bhi - blo).prod() + (fhi - flo).prod() +
                       (chi - clo).prod() - box_overlap<3>(alo, ahi, blo, bhi) -
                       box_overlap<3>(blo, bhi, flo, fhi);
            a.recipe = fmt::format("ring of boxes [0, 3]x[0, 1]x[0, 1], [2, 3]x[0, 3]x[0, {0}], "
                                   "[-1, 2.5]x[2, 3]x[1, {0}], [-1, 0]x[1, 2]x[1, {0}]",
                                   1 + h);
        } else if (mixed == 0) {
            const Vec3 blo(1.0, eighths(0, 4), 0.0), bhi(2.0, blo.y() + eighths(2, 8), 1.0);
            const Vec3 clo(2.0, bhi.y(), eighths(-4, 4));
            const Vec3 chi(2.0 + eighths(1, 8), bhi.y() + eighths(1, 8), clo.z() + eighths(2, 8));
            a.surface = test::joined<3>({base, test::box("b", blo, bhi), test::box("c", clo, chi)});
            a.volume = 1.0 + (bhi - blo).prod() + (chi - clo).prod();
            a.recipe = fmt::format("box a [0, 1]^3, b [{}, {}], c [{}, {}]", coords(blo),
                                   coords(bhi), coords(clo), coords(chi));
        } else {
            const double t = pick<double>(rng, {1.0, 0.5, 0.75});
            const Vec3 alo(0, 0, 0), ahi(3, t, 1), blo(2, 0, 0), bhi(3, 3, 1);
            const Vec3 clo(0, 2, 0), chi(2.5, 3, 1), dlo(-1, t, 0), dhi(0, 2, 1);
            a.surface = test::joined<3>({test::box("a", alo, ahi), test::box("b", blo, bhi),
                                         test::box("c", clo, chi), test::box("d", dlo, dhi)});
            a.volume = (ahi - alo).prod() + (bhi - blo).prod() + (chi - clo).prod() +
                       (dhi - dlo).prod() - box_overlap<3>(alo, ahi, blo, bhi) -
                       box_overlap<3>(blo, bhi, clo, chi);
            a.recipe = fmt::format("U of boxes [0, 3]x[0, {0}]x[0, 1], [2, 3]x[0, 3]x[0, 1], "
                                   "[0, 2.5]x[2, 3]x[0, 1] closed by [-1, 0]x[{0}, 2]x[0, 1]",
                                   t);
        }
    }
    exact_move<3>(rng, a.surface, a.recipe);
    return a;
}

ContactArrangement<2> random_contact_2d(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    ContactArrangement<2> a;
    const auto eighths = [&](int lo, int hi) {
        return std::uniform_int_distribution<>(lo, hi)(rng) / 8.0;
    };
    const Polyline base = test::rectangle("a", Vec2(0, 0), Vec2(1, 1));
    const int kind = std::uniform_int_distribution<>(0, 2)(rng);
    if (kind == 0) { // sharing part of the side x = 1, or standing on it
        const Vec2 blo(1.0, eighths(-4, 6)), bhi(1.0 + eighths(1, 8), blo.y() + eighths(1, 8));
        a.surface = test::joined<2>({base, test::rectangle("b", blo, bhi)});
        a.volume = 1.0 + (bhi - blo).prod();
        a.recipe = fmt::format("square a [0, 1]^2, rectangle b [{}, {}]", coords(blo), coords(bhi));
    } else if (kind == 1) { // touching at a corner
        const Vec2 bhi(1.0 + eighths(1, 8), 1.0 + eighths(1, 8));
        a.surface = test::joined<2>({base, test::rectangle("b", Vec2(1, 1), bhi)});
        a.volume = 1.0 + (bhi - Vec2(1, 1)).prod();
        a.recipe = fmt::format("square a [0, 1]^2, rectangle b [(1, 1), {}]", coords(bhi));
    } else { // a U closed at two corners: the pocket is sealed and counts as body
        const double t = pick<double>(rng, {1.0, 0.5});
        a.surface = test::joined<2>({test::rectangle("a", Vec2(0, 0), Vec2(3, t)),
                                     test::rectangle("b", Vec2(2, 0), Vec2(3, 3)),
                                     test::rectangle("c", Vec2(0, 2), Vec2(2.5, 3)),
                                     test::rectangle("d", Vec2(-1, t), Vec2(0, 2))});
        a.volume = 9.0 + (2.0 - t);
        a.recipe = fmt::format("U of rectangles [0, 3]x[0, {0}], [2, 3]x[0, 3], [0, 2.5]x[2, 3] "
                               "closed by [-1, 0]x[{0}, 2]",
                               t);
    }
    exact_move<2>(rng, a.surface, a.recipe);
    return a;
}

/// Runs `count` contact arrangements from `first_seed` (3D if `Dim` is 3), each meshed in a box
/// of 6 about the parts (grid planes through the contacts when the parts were not shifted):
/// the invariants of mesh_problems and the union's exact volume; returns the failures.
template <int Dim> int contact_campaign(std::uint64_t first_seed, int count) {
    if (!std::getenv("CAMPAIGN_VERBOSE")) spdlog::set_level(spdlog::level::warn);
    int failures = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
        const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
        std::string what, recipe;
        try {
            ContactArrangement<Dim> a;
            if constexpr (Dim == 3)
                a = random_contact_3d(seed);
            else
                a = random_contact_2d(seed);
            recipe = a.recipe;
            if (std::getenv("CAMPAIGN_VERBOSE"))
                std::printf("%dD contact seed %llu: %s\n", Dim,
                            static_cast<unsigned long long>(seed), recipe.c_str());
            const Bounds<Dim> b = bounds(a.surface);
            Vec<Dim> lo, hi;
            for (int d = 0; d < Dim; ++d) {
                lo[d] = std::floor(b.lo[d]) - 2.0;
                hi[d] = lo[d] + 6.0 * std::ceil((b.hi[d] - lo[d] + 1.0) / 6.0);
            }
            const auto array = [](const Vec<Dim>& v) {
                return fmt::format("[{}]", fmt::join(v.data(), v.data() + Dim, ", "));
            };
            test::FpeTrapsOff traps;
            check_surface(a.surface, recipe);
            what = test::mesh_problems<Dim>(fmt::format("campaign_contact_{}_{}", Dim, first_seed),
                                            a.surface, Dim == 3 ? 6 : 8, array(lo), array(hi),
                                            a.volume);
        } catch (const std::exception& e) {
            what = e.what();
        }
        if (!what.empty()) {
            ++failures;
            ADD_FAILURE() << Dim << "D contact seed " << seed << ": " << what << "\n" << recipe;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%dD contact campaign: %d arrangements from seed %llu, %d failures, %.3f s each\n",
                Dim, count, static_cast<unsigned long long>(first_seed), failures, seconds / count);
    spdlog::set_level(spdlog::level::info);
    return failures;
}

/// CAMPAIGN_COUNT overrides the number of arrangements (to reproduce or extend by hand).
int count_or(int fallback) {
    const char* text = std::getenv("CAMPAIGN_COUNT");
    return text ? std::atoi(text) : fallback;
}

/// CAMPAIGN_FIRST_SEED overrides the first seed (to reproduce one seed, or to run a seed range
/// of the slow set beside another: the scratch folders are named by it).
std::uint64_t first_seed_or(std::uint64_t fallback) {
    const char* text = std::getenv("CAMPAIGN_FIRST_SEED");
    return text ? std::strtoull(text, nullptr, 10) : fallback;
}

} // namespace

TEST(Campaign, MissileArrangementsMesh) {
    EXPECT_EQ(missile_campaign(first_seed_or(1), count_or(100), true), 0);
}
TEST(Campaign, IntersectingCart3dFilesMesh) {
    EXPECT_EQ(cart3d_campaign(first_seed_or(1), count_or(40)), 0);
}

// Two copies of the bullet an ulp or so apart (the copy's vertices are centre + (v - centre),
// which moves 764 of its 2447 vertices by rounding). Unwelded, nearly every facet of the exact
// union is a sliver below round-off (the exact stage of the repair mended it: 32 collapses,
// 7 flips); now the 764 vertices are welded back onto the original's and the union is the
// bullet itself, with no new vertex.
TEST(Campaign, BulletAndItsCopyAnUlpApartMesh) {
    test::FpeTrapsOff traps;
    Triangulation a = read_surface(test::shared_dir() / "data/cart3d/bullet.tri");
    Triangulation b = renamed_copy(a);
    const Bounds<3> box = bounds(a);
    const Vec3 centre = (box.lo + box.hi) / 2.0;
    for (Vec3& v : b.vertices) v = centre + (v - centre);
    ASSERT_NE(a.vertices, b.vertices);
    a.append(b);
    const Case c =
        test::mesh_case_3d("campaign_bullet_ulp", 5, "[[geometry.part]]\nshape = \"sphere\"\n",
                           {"[-12.0, -12.0, -12.0]", "[20.0, 20.0, 20.0]", "[1, 1, 1]"});
    EXPECT_EQ(mesh_and_check<3>(c, a, check_surface(a, "bullet and copy")), "");
}

// Slow-set seed 100290: bullet-components.tri and a copy turned exactly 90 deg about x about
// its box centre. Its square back part maps onto itself, 57 vertices within 3.6e-15 of the
// original's (the centre is not exactly 0), so the two copies nearly coincide there. Without
// the weld, the repair mended the rounded union or not depending on the order CGAL emits it
// in (which depends on heap addresses: its box intersection breaks ties by box address); with
// the 57 vertices welded it meshes. Checked for several facet orders of the input (4, or
// CAMPAIGN_COUNT), so that a pass does not rest on one order.
TEST(Campaign, BulletComponentsAndItsQuarterTurnMesh) {
    test::FpeTrapsOff traps;
    const Triangulation a = read_surface(test::shared_dir() / "data/cart3d/bullet-components.tri");
    Triangulation b = renamed_copy(a);
    const Bounds<3> box = bounds(a);
    const Vec3 centre = (box.lo + box.hi) / 2.0;
    Eigen::Matrix3d turn;
    turn << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    for (Vec3& v : b.vertices) v = centre + turn * (v - centre);
    Triangulation both = a;
    both.append(b);
    const Case c =
        test::mesh_case_3d("campaign_bullet_quarter", 6, "[[geometry.part]]\nshape = \"sphere\"\n",
                           {"[-13.5, -18.0, -18.0]", "[22.5, 18.0, 18.0]", "[1, 1, 1]"});
    std::mt19937_64 rng(23);
    const int orders = count_or(4);
    for (int order = 0; order < orders; ++order) {
        Triangulation shuffled = both;
        if (order > 0) {
            std::vector<std::size_t> perm(both.facets.size());
            std::iota(perm.begin(), perm.end(), std::size_t{0});
            std::shuffle(perm.begin(), perm.end(), rng);
            for (std::size_t i = 0; i < perm.size(); ++i) {
                auto f = both.facets[perm[i]];
                std::rotate(f.begin(), f.begin() + static_cast<long>(i % 3), f.end());
                shuffled.facets[i] = f;
                shuffled.facet_component[i] = both.facet_component[perm[i]];
            }
        }
        std::string what;
        try {
            what =
                mesh_and_check<3>(c, shuffled, check_surface(shuffled, "bullet and turned copy"));
        } catch (const std::exception& e) {
            what = e.what();
        }
        EXPECT_EQ(what, "") << "facet order " << order;
    }
}

TEST(Campaign, TouchingArrangementsMesh) {
    EXPECT_EQ(contact_campaign<3>(first_seed_or(1), count_or(120)), 0);
    EXPECT_EQ(contact_campaign<2>(first_seed_or(1), count_or(500)), 0);
}

TEST(Campaign, TwoDimensionalArrangementsMesh) {
    EXPECT_EQ(campaign_2d(first_seed_or(1), count_or(1000)), 0);
}

TEST(CampaignSlow, DISABLED_MissileArrangementsMesh) {
    EXPECT_EQ(missile_campaign(first_seed_or(100001), count_or(1500), false), 0);
}
TEST(CampaignSlow, DISABLED_IntersectingCart3dFilesMesh) {
    EXPECT_EQ(cart3d_campaign(first_seed_or(100001), count_or(400)), 0);
}
TEST(CampaignSlow, DISABLED_TouchingArrangementsMesh) {
    EXPECT_EQ(contact_campaign<3>(first_seed_or(100001), count_or(1200)), 0);
    EXPECT_EQ(contact_campaign<2>(first_seed_or(100001), count_or(5000)), 0);
}
TEST(CampaignSlow, DISABLED_TwoDimensionalArrangementsMesh) {
    EXPECT_EQ(campaign_2d(first_seed_or(100001), count_or(20000)), 0);
}

// Issue 23: two bullets a diameter apart, side by side (the copy turned half a turn about the
// axis, exactly, then moved by its extent across it). Along y they touch along the line of
// their extreme vertices (22 edges of four triangles: the union is not a manifold, and used to
// be refused); along z their flat extreme facets coincide (a face contact).
TEST(Campaign, TwoBulletsADiameterApartMesh) {
    test::FpeTrapsOff traps;
    for (const int axis : {1, 2}) {
        Triangulation a = read_surface(test::shared_dir() / "data/cart3d/bullet.tri");
        Triangulation b = renamed_copy(a);
        const Bounds<3> box = bounds(a);
        const double shift = box.hi[axis] - box.lo[axis];
        for (Vec3& v : b.vertices) {
            v.y() = -v.y(); // half a turn about the x axis: exact
            v.z() = -v.z();
            v[axis] += shift;
        }
        a.append(b);
        const double sum = enclosed_volume(a);
        MeshSummary s;
        EXPECT_EQ(test::mesh_problems<3>(fmt::format("campaign_bullets_apart_{}", axis), a, 6,
                                         "[-12.0, -12.0, -12.0]", "[20.0, 20.0, 20.0]", 0.0, &s),
                  "")
            << "axis " << axis;
        EXPECT_NEAR(s.body_volume, sum, 1e-12 * sum) << "axis " << axis;
        std::printf("two bullets %.17g apart along axis %d: body %.17g, sum %.17g\n", shift, axis,
                    s.body_volume, sum);
    }
}
