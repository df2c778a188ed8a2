#include "common/shapes/solids.hpp"

#include "common/core/error.hpp"
#include "common/shapes/mesh_builder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace cartwheel {

namespace {

using shapes_detail::MeshBuilder;
using shapes_detail::Ring;

/// One station of the meridian profile: axial position (relative to the nose tip), radius.
struct ProfilePoint {
    double x;
    double r;
};

/// The nose generator from the tip (r = 0) to the shoulder (r = R), `segments` pieces of
/// equal arc length. Hemisphere and tangent ogive are both circular arcs tangent to the
/// cylinder at the shoulder: centre (Ln, R - rho), radius rho = (R^2 + Ln^2) / (2 R), points
/// (Ln - rho cos b, R - rho + rho sin b) for b from asin((rho - R) / rho) (the tip) to pi/2;
/// the hemisphere is the case Ln = R (rho = R).
std::vector<ProfilePoint> nose_profile(NoseKind kind, double length, double radius, int segments) {
    std::vector<ProfilePoint> p;
    p.push_back({0.0, 0.0});
    if (kind == NoseKind::cone) {
        for (int k = 1; k < segments; ++k) {
            const double f = static_cast<double>(k) / segments;
            p.push_back({f * length, f * radius});
        }
    } else {
        const double rho = (radius * radius + length * length) / (2.0 * radius);
        const double b_tip = std::asin((rho - radius) / rho);
        for (int k = 1; k < segments; ++k) {
            const double b = b_tip + (std::numbers::pi / 2.0 - b_tip) * k / segments;
            p.push_back({length - rho * std::cos(b), radius - rho + rho * std::sin(b)});
        }
    }
    p.push_back({length, radius}); // exactly on the shoulder, whatever the round-off above
    return p;
}

/// Length of the nose generator (arc or straight line).
double generator_length(NoseKind kind, double length, double radius) {
    if (kind == NoseKind::cone) return std::hypot(length, radius);
    const double rho = (radius * radius + length * length) / (2.0 * radius);
    const double b_tip = std::asin((rho - radius) / rho);
    return rho * (std::numbers::pi / 2.0 - b_tip);
}

} // namespace

double effective_nose_length(const BodySpec& spec) {
    return spec.nose == NoseKind::hemisphere ? spec.diameter / 2.0 : spec.nose_length;
}

double shoulder_x(const BodySpec& spec) { return spec.nose_tip.x() + effective_nose_length(spec); }

double faceted_radius(double r, int n) { return r * std::cos(std::numbers::pi / n); }

Triangulation make_body_of_revolution(const BodySpec& spec) {
    const double radius = spec.diameter / 2.0;
    const double nose_length = effective_nose_length(spec);
    const int n = spec.azimuthal_segments;
    if (!(radius > 0.0) || !(nose_length > 0.0) || n < 8 || n > 4096 ||
        !(spec.axial_spacing > 0.0) || spec.nose_segments < 0)
        throw std::logic_error("make_body_of_revolution: parameters out of range");
    if (!(spec.length > nose_length))
        throw InputError(fmt::format("body of revolution: length {} must exceed the nose length {}",
                                     spec.length, nose_length));

    // Target edge: the full-ring edge, so that nose and base triangles are near-equilateral.
    const double edge = 2.0 * std::numbers::pi * radius / n;
    const int nose_segments =
        spec.nose_segments > 0
            ? spec.nose_segments
            : std::max(2, static_cast<int>(
                              std::ceil(generator_length(spec.nose, nose_length, radius) / edge)));
    const double cylinder = spec.length - nose_length;
    const double cylinder_rings = std::ceil(cylinder / spec.axial_spacing);
    const int base_rings = std::max(1, static_cast<int>(std::ceil(radius / edge)));
    if (nose_segments > 100000 || cylinder_rings > 100000)
        throw InputError(fmt::format("body of revolution: {} nose and {} cylinder rings: too many "
                                     "(limit 100000); coarsen the resolution",
                                     nose_segments, cylinder_rings));

    // Meridian profile from the nose tip to the base centre, the body on its right.
    std::vector<ProfilePoint> profile = nose_profile(spec.nose, nose_length, radius, nose_segments);
    const int cylinder_segments = static_cast<int>(cylinder_rings);
    for (int k = 1; k < cylinder_segments; ++k)
        profile.push_back({nose_length + cylinder * k / cylinder_segments, radius});
    profile.push_back({spec.length, radius});
    for (int k = 1; k < base_rings; ++k)
        profile.push_back({spec.length, radius * (1.0 - static_cast<double>(k) / base_rings)});
    profile.push_back({spec.length, 0.0});

    MeshBuilder mesh;
    std::vector<Ring> rings;
    rings.reserve(profile.size());
    for (std::size_t k = 0; k < profile.size(); ++k) {
        const bool on_axis = k == 0 || k + 1 == profile.size();
        const int count =
            on_axis ? 1 : shapes_detail::ring_count_for_radius(profile[k].r, radius, n);
        rings.push_back(shapes_detail::add_ring(mesh, profile[k].x, profile[k].r, count));
    }
    for (std::size_t k = 0; k + 1 < rings.size(); ++k)
        shapes_detail::stitch_rings(mesh, rings[k], rings[k + 1]);
    for (Vec3& v : mesh.vertices()) v += spec.nose_tip;
    return mesh.finish(spec.name);
}

} // namespace cartwheel
