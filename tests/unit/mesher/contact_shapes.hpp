#pragma once
// Components that touch (issue 23): exact boxes, rectangles, wedges, pyramids and a polygonal
// cylinder whose contacts (shared faces, coplanar faces, edges, points) are exact in double,
// and meshing a surface with the invariants every mesh must satisfy. Shared by the union's unit
// tests and the robustness campaign.
#include "common/casefile/case.hpp"
#include "common/geometry/checks.hpp"
#include "mesher/build_mesh.hpp"
#include "tests/support/fpe.hpp"
#include "tests/unit/mesher/mesh_case.hpp"
#include "tests/unit/mesher/mesh_invariants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

namespace cartwheel::test {

/// The axis-aligned box [lo, hi], 12 triangles oriented outward, one component.
inline Triangulation box(const std::string& name, const Vec3& lo, const Vec3& hi) {
    Triangulation t;
    t.components.push_back({1, name});
    for (int c = 0; c < 8; ++c)
        t.vertices.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                                c & 4 ? hi.z() : lo.z());
    // Faces -x, +x, -y, +y, -z, +z, each counter-clockwise seen from outside.
    const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads) {
        t.facets.push_back({q[0], q[1], q[2]});
        t.facets.push_back({q[0], q[2], q[3]});
    }
    t.facet_component.assign(t.facets.size(), 0);
    return t;
}

/// A prism along x (x0 to x1) of triangular section: apex edge at (y0, z0), the opposite
/// face at z = z1 from y0 - h to y0 + h (z1 > z0: the wedge stands on its edge).
inline Triangulation wedge(const std::string& name, double x0, double x1, double y0, double z0,
                           double h, double z1) {
    Triangulation t;
    t.components.push_back({1, name});
    for (double x : {x0, x1}) {
        t.vertices.emplace_back(x, y0, z0);
        t.vertices.emplace_back(x, y0 + h, z1);
        t.vertices.emplace_back(x, y0 - h, z1);
    }
    t.facets = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
    t.facet_component.assign(t.facets.size(), 0);
    return t;
}

/// A prism along x (x0 to x1) on the triangle `section` of (y, z) points, oriented outward
/// whichever way the triangle turns.
inline Triangulation prism(const std::string& name, double x0, double x1,
                           std::array<Vec2, 3> section) {
    const Vec2 u = section[1] - section[0], v = section[2] - section[0];
    if (u.x() * v.y() - u.y() * v.x() > 0) std::swap(section[1], section[2]);
    Triangulation t;
    t.components.push_back({1, name});
    for (double x : {x0, x1})
        for (const Vec2& p : section) t.vertices.emplace_back(x, p.x(), p.y());
    // The section now turns clockwise in (y, z), i.e. counter-clockwise seen from -x.
    t.facets = {{0, 1, 2}, {3, 5, 4}, {0, 3, 4}, {0, 4, 1},
                {1, 4, 5}, {1, 5, 2}, {2, 5, 3}, {2, 3, 0}};
    t.facet_component.assign(t.facets.size(), 0);
    return t;
}

/// A pyramid standing on its apex `apex`: square top at z = apex.z + h, half-width w.
inline Triangulation pyramid(const std::string& name, const Vec3& apex, double w, double h) {
    Triangulation t;
    t.components.push_back({1, name});
    t.vertices = {apex, apex + Vec3(-w, -w, h), apex + Vec3(w, -w, h), apex + Vec3(w, w, h),
                  apex + Vec3(-w, w, h)};
    t.facets = {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3}, {1, 3, 4}};
    t.facet_component.assign(t.facets.size(), 0);
    return t;
}

/// A prism along x (x0 to x1) on the regular n-gon of circumradius r about the x axis, n even,
/// vertices at the angles (j + 1/2) 2 pi / n from +z toward +y, mirrored exactly in y: the top
/// facet lies in the plane z = top_facet_z(r, n) exactly. End caps are fans about the axis.
inline Triangulation ngon_prism(const std::string& name, int n, double r, double x0, double x1) {
    Triangulation t;
    t.components.push_back({1, name});
    std::vector<Vec2> ring(static_cast<std::size_t>(n));
    for (int j = 0; j < n / 2; ++j) {
        const double a = (j + 0.5) * 2.0 * std::numbers::pi / n;
        ring[static_cast<std::size_t>(j)] = Vec2(r * std::sin(a), r * std::cos(a));
        ring[static_cast<std::size_t>(n - 1 - j)] = Vec2(-r * std::sin(a), r * std::cos(a));
    }
    for (double x : {x0, x1})
        for (const Vec2& p : ring) t.vertices.emplace_back(x, p.x(), p.y());
    t.vertices.emplace_back(x0, 0.0, 0.0);
    t.vertices.emplace_back(x1, 0.0, 0.0);
    const int c0 = 2 * n, c1 = 2 * n + 1;
    for (int j = 0; j < n; ++j) {
        const int k = (j + 1) % n;
        t.facets.push_back({j, n + j, n + k});
        t.facets.push_back({j, n + k, k});
        t.facets.push_back({c0, j, k});
        t.facets.push_back({c1, n + k, n + j});
    }
    t.facet_component.assign(t.facets.size(), 0);
    return t;
}

/// z of the top facet of ngon_prism(r, n), and its half-width in y.
inline double top_facet_z(double r, int n) { return r * std::cos(std::numbers::pi / n); }
inline double top_facet_half_width(double r, int n) { return r * std::sin(std::numbers::pi / n); }

/// The rectangle [lo, hi], counter-clockwise, one component.
inline Polyline rectangle(const std::string& name, const Vec2& lo, const Vec2& hi) {
    Polyline p;
    p.components.push_back({1, name});
    p.vertices = {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
    p.facets = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    p.facet_component.assign(4, 0);
    return p;
}

template <int Dim> Surface<Dim> joined(std::initializer_list<Surface<Dim>> parts) {
    Surface<Dim> out;
    for (const Surface<Dim>& p : parts) out.append(p);
    return out;
}

/// Meshes `surface` (max level `max_level`, `root_cells` root cells per axis, in the box
/// [lo, hi] given as TOML arrays) and checks the invariants: check_mesh, fluid + body = box
/// to 1e-12 relative, every control volume closed to 1e-12 of its face area, and the body
/// volume `body_volume` (when > 0) to 1e-12 relative. Returns "" or what failed.
template <int Dim> std::string mesh_problems(const std::string& name, const Surface<Dim>& surface,
                                             int max_level, const std::string& lo,
                                             const std::string& hi, double body_volume,
                                             MeshSummary* summary_out = nullptr) {
    FpeTrapsOff traps;
    Case c;
    if constexpr (Dim == 3) {
        c = mesh_case_3d(name, max_level, "[[geometry.part]]\nshape = \"sphere\"\n",
                         {lo, hi, "[1, 1, 1]"});
    } else {
        c = mesh_case(name, fmt::format("[case]\nname = \"{}\"\ndimension = 2\n[geometry]\n"
                                        "max_level = {}\n[[geometry.part]]\nshape = \"circle\"\n"
                                        "[domain]\nlo = {}\nhi = {}\nroot_cells = [1, 1]\n"
                                        "[freestream]\nmach = 0.5\n[reference]\nlength = 1.0\n"
                                        "moment_centre = [0.0, 0.0]\n",
                                        name, max_level, lo, hi));
    }
    MeshSummary s;
    const CartesianMesh<Dim> m = build_cut_cell_mesh(c, surface, MeshOptions{2, {}, 0}, s);
    if (summary_out) *summary_out = s;
    const double balance = (s.fluid_volume + s.body_volume - s.box_volume) / s.box_volume;
    const double closure = worst_closure(m);
    std::string problems;
    if (const std::string bad = check_mesh(m); !bad.empty())
        problems += "check_mesh: " + bad + "; ";
    if (!(std::abs(balance) <= 1e-12)) problems += fmt::format("volume identity {:.3g}; ", balance);
    if (!(closure <= 1e-12)) problems += fmt::format("closure {:.3g}; ", closure);
    if (body_volume > 0.0 && !(std::abs(s.body_volume - body_volume) <= 1e-12 * body_volume))
        problems += fmt::format("body volume {:.17g}, exact {:.17g}; ", s.body_volume, body_volume);
    return problems;
}

} // namespace cartwheel::test
