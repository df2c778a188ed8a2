// Conservative facet-box and region-box overlap tests (see overlap.hpp).
#include "mesher/octree/overlap.hpp"

#include <algorithm>
#include <cmath>

namespace cartwheel {

namespace {

/// Separated along `axis` if the projections of the vertices miss [-r, r], r the projected
/// half-size of the (grown) box; all coordinates relative to the box centre.
template <int Dim>
bool separated(const Vec<Dim>& axis, const FacetVertices<Dim>& v, const Vec<Dim>& half) {
    double lo = axis.dot(v[0]), hi = lo;
    for (std::size_t i = 1; i < Dim; ++i) {
        const double p = axis.dot(v[i]);
        lo = std::min(lo, p);
        hi = std::max(hi, p);
    }
    const double r = half.dot(axis.cwiseAbs());
    return lo > r || hi < -r;
}

} // namespace

template <int Dim> bool facet_touches_box(const FacetVertices<Dim>& facet, const Box<Dim>& box) {
    const Vec<Dim> centre = 0.5 * (box.lo + box.hi);
    Vec<Dim> half = 0.5 * (box.hi - box.lo);
    FacetVertices<Dim> v;
    double extent = centre.cwiseAbs().maxCoeff();
    for (std::size_t i = 0; i < Dim; ++i) {
        v[i] = facet[i] - centre;
        extent = std::max(extent, v[i].cwiseAbs().maxCoeff());
    }
    const double tol = 1e-9 * half.maxCoeff() * 2.0 + 1e-12 * extent;
    half.array() += tol;

    // Box normals: the facet's bounding box against the box.
    for (int a = 0; a < Dim; ++a) {
        double lo = v[0][a], hi = lo;
        for (std::size_t i = 1; i < Dim; ++i) {
            lo = std::min(lo, v[i][a]);
            hi = std::max(hi, v[i][a]);
        }
        if (lo > half[a] || hi < -half[a]) return false;
    }
    if constexpr (Dim == 2) {
        const Vec2 e = v[1] - v[0];
        return !separated<2>(Vec2(-e.y(), e.x()), v, half);
    } else {
        const std::array<Vec3, 3> edges{v[1] - v[0], v[2] - v[1], v[0] - v[2]};
        if (separated<3>(edges[0].cross(edges[1]), v, half)) return false;
        for (const Vec3& e : edges)
            for (int a = 0; a < 3; ++a)
                if (separated<3>(e.cross(Vec3::Unit(a)), v, half)) return false;
        return true;
    }
}

template <int Dim> bool region_touches_box(const RefineRegion& region, const Box<Dim>& box) {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    lo.template head<Dim>() = box.lo;
    hi.template head<Dim>() = box.hi;
    if (region.kind == RefineRegion::Kind::box)
        return (lo.array() <= region.hi.array()).all() && (hi.array() >= region.lo.array()).all();

    const Vec3 axis = region.end - region.start;
    const double len2 = axis.squaredNorm();
    if (!(len2 > 0.0)) return false; // no axis, no region (the case reader rejects start == end)
    const double len = std::sqrt(len2);
    // Corners: exact extremes of the (linear) axial position and of the (convex) distance.
    double smin = INFINITY, smax = -INFINITY, rmax = 0.0;
    double scale = region.start.cwiseAbs().maxCoeff() + region.end.cwiseAbs().maxCoeff() +
                   std::max(region.radius_start, region.radius_end);
    for (int corner = 0; corner < (1 << Dim); ++corner) {
        Vec3 x = lo;
        for (int a = 0; a < Dim; ++a)
            if ((corner >> a) & 1) x[a] = hi[a];
        const Vec3 d = x - region.start;
        const double s = d.dot(axis) / len2;
        smin = std::min(smin, s);
        smax = std::max(smax, s);
        rmax = std::max(rmax, (d - s * axis).norm());
        scale = std::max(scale, x.cwiseAbs().maxCoeff());
    }
    const double tol = 1e-12 * scale;
    if (smax < -tol / len || smin > 1.0 + tol / len) return false;
    if (rmax < region.inner_radius - tol) return false;
    const double s0 = std::clamp(smin, 0.0, 1.0), s1 = std::clamp(smax, 0.0, 1.0);
    auto outer = [&](double s) {
        return region.radius_start + s * (region.radius_end - region.radius_start);
    };
    const double outer_max = std::max(outer(s0), outer(s1)) + tol;

    // Smallest distance from the axis segment s in [s0, s1] to the box: convex in s.
    auto distance = [&](double s) {
        const Vec3 p = region.start + s * axis;
        return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
    };
    const Vec3 centre = 0.5 * (lo + hi);
    const double radius = 0.5 * (hi - lo).norm();
    const double s_centre = std::clamp((centre - region.start).dot(axis) / len2, s0, s1);
    if (distance(s_centre) <= outer_max) return true; // a point of the box is close enough
    const double centre_distance = (centre - (region.start + s_centre * axis)).norm();
    // distance(s) >= |centre - p(s)| - radius, and s_centre minimises |centre - p(s)|.
    if (centre_distance - radius > outer_max) return false;
    // Golden section keeps a bracket [a, b] holding a minimiser; f is len-Lipschitz, so
    // min f >= f(x) - len (b - a) for x in the bracket.
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = s0, b = s1;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = distance(x1), f2 = distance(x2);
    for (int it = 0; it < 48 && b - a > 0.0; ++it) {
        if (f1 <= f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = distance(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = distance(x2);
        }
        if (std::min(f1, f2) <= outer_max) return true;
    }
    return std::min(f1, f2) - len * (b - a) <= outer_max;
}

template bool facet_touches_box<2>(const FacetVertices<2>&, const Box<2>&);
template bool facet_touches_box<3>(const FacetVertices<3>&, const Box<3>&);
template bool region_touches_box<2>(const RefineRegion&, const Box<2>&);
template bool region_touches_box<3>(const RefineRegion&, const Box<3>&);

} // namespace cartwheel
