// Exact predicates of the perturbed grid (detail/predicates.hpp). The orientation tests are
// CGAL's filtered ones (Epick); the crossing comparison, which no CGAL kernel offers, is an
// interval-filtered polynomial with an exact rational fallback (taken only at exact ties).
#include "mesher/cutcell/detail/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

namespace cartwheel::cutcell_detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;

int sign_of(double v) { return (v > 0.0) - (v < 0.0); }

int orient3(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
    return static_cast<int>(CGAL::orientation(Point3(p[0], p[1], p[2]), Point3(q[0], q[1], q[2]),
                                              Point3(r[0], r[1], r[2]), Point3(s[0], s[1], s[2])));
}

int orient2(double px, double py, double qx, double qy, double rx, double ry) {
    return static_cast<int>(CGAL::orientation(Point2(px, py), Point2(qx, qy), Point2(rx, ry)));
}

/// Normal of the facet in number type NT: 3D (q - p) x (r - p), 2D (dy, -dx).
template <class NT, int Dim> std::array<NT, Dim> normal_in(const FacetPoints<Dim>& f) {
    if constexpr (Dim == 3) {
        std::array<NT, 3> u, v;
        for (int i = 0; i < 3; ++i) {
            u[i] = NT(f[1][i]) - NT(f[0][i]);
            v[i] = NT(f[2][i]) - NT(f[0][i]);
        }
        return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    } else {
        return {NT(f[1][1]) - NT(f[0][1]), NT(f[0][0]) - NT(f[1][0])};
    }
}

/// D0 of compare_crossings in NT: -g1 N2k + g2 N1k, g_f = (c - p_f) . N_f.
template <class NT, int Dim>
NT crossing_difference(const FacetPoints<Dim>& f1, const FacetPoints<Dim>& f2, const Vec<Dim>& c,
                       int k, std::array<NT, Dim>& n1, std::array<NT, Dim>& n2) {
    n1 = normal_in<NT, Dim>(f1);
    n2 = normal_in<NT, Dim>(f2);
    NT g1(0), g2(0);
    for (int m = 0; m < Dim; ++m) {
        g1 += (NT(c[m]) - NT(f1[0][m])) * n1[m];
        g2 += (NT(c[m]) - NT(f2[0][m])) * n2[m];
    }
    return g2 * n1[k] - g1 * n2[k];
}

} // namespace

int orient2d_perturbed(const double* s, const double* t, int a, int b, double ca, double cb) {
    const int primary = orient2(s[a], s[b], t[a], t[b], ca, cb);
    if (primary != 0) return primary;
    // d/dc_a orient = -(t_b - s_b), d/dc_b orient = t_a - s_a; the lower axis dominates.
    const int coef_a = sign_of(s[b] - t[b]);
    const int coef_b = sign_of(t[a] - s[a]);
    if (a < b) return coef_a != 0 ? coef_a : coef_b;
    return coef_b != 0 ? coef_b : coef_a;
}

template <> int normal_sign<3>(const FacetPoints<3>& f, int k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    return orient2(f[0][i], f[0][j], f[1][i], f[1][j], f[2][i], f[2][j]);
}

template <> int normal_sign<2>(const FacetPoints<2>& f, int k) {
    return k == 0 ? sign_of(f[1][1] - f[0][1]) : sign_of(f[0][0] - f[1][0]);
}

template <> int facet_side<3>(const FacetPoints<3>& f, const Vec3& c) {
    const int primary = orient3(f[0], f[1], f[2], c);
    if (primary != 0) return primary;
    for (int k = 0; k < 3; ++k)
        if (const int s = normal_sign<3>(f, k); s != 0) return s;
    return 0;
}

template <> int facet_side<2>(const FacetPoints<2>& f, const Vec2& c) {
    return -orient2d_perturbed(f[0].data(), f[1].data(), 0, 1, c[0], c[1]);
}

template <int Dim> int compare_crossings(const FacetPoints<Dim>& f1, const FacetPoints<Dim>& f2,
                                         const Vec<Dim>& c, int k) {
    const int s12 = normal_sign<Dim>(f1, k) * normal_sign<Dim>(f2, k);
    {
        using Interval = CGAL::Interval_nt<false>;
        CGAL::Protect_FPU_rounding<true> rounding;
        std::array<Interval, Dim> n1, n2;
        const Interval d0 = crossing_difference<Interval, Dim>(f1, f2, c, k, n1, n2);
        const CGAL::Uncertain<CGAL::Sign> s = CGAL::sign(d0);
        if (CGAL::is_certain(s) && CGAL::get_certain(s) != CGAL::ZERO)
            return static_cast<int>(CGAL::get_certain(s)) * s12;
    }
    using Exact = CGAL::Exact_rational;
    std::array<Exact, Dim> n1, n2;
    const Exact d0 = crossing_difference<Exact, Dim>(f1, f2, c, k, n1, n2);
    if (const int s = static_cast<int>(CGAL::sign(d0)); s != 0) return s * s12;
    // Tie at zero translation: the coefficient of e_m in D is N2m N1k - N1m N2k.
    for (int m = 0; m < Dim; ++m) {
        if (m == k) continue;
        const Exact dm = n2[m] * n1[k] - n1[m] * n2[k];
        if (const int s = static_cast<int>(CGAL::sign(dm)); s != 0) return s * s12;
    }
    return 0;
}

template <> bool crosses_line<3>(const FacetPoints<3>& f, const Vec3& c, int k) {
    const int a = k == 0 ? 1 : 0, b = k == 2 ? 1 : 2; // the other two axes, ascending
    const int s0 = orient2d_perturbed(f[0].data(), f[1].data(), a, b, c[a], c[b]);
    const int s1 = orient2d_perturbed(f[1].data(), f[2].data(), a, b, c[a], c[b]);
    const int s2 = orient2d_perturbed(f[2].data(), f[0].data(), a, b, c[a], c[b]);
    return s0 != 0 && s0 == s1 && s1 == s2;
}

template <> bool crosses_line<2>(const FacetPoints<2>& f, const Vec2& c, int k) {
    const int a = 1 - k;
    return (f[0][a] > c[a]) != (f[1][a] > c[a]);
}

template int compare_crossings<2>(const FacetPoints<2>&, const FacetPoints<2>&, const Vec2&, int);
template int compare_crossings<3>(const FacetPoints<3>&, const FacetPoints<3>&, const Vec3&, int);

} // namespace cartwheel::cutcell_detail
