#pragma once
/// \file
/// Closed solids: the sphere and the body of revolution (nose + cylinder + flat base).
///
/// Frame: cartwheel's body frame (core/vec.hpp): x along the body axis from the nose toward
/// the base, z up, y starboard. A body of revolution has its axis on the x axis through its
/// nose tip, its nose pointing to -x. Every surface returned here is one closed component,
/// oriented outward, every vertex exactly on the analytic surface (so the polyhedral volume is
/// below the analytic one, converging at second order in the edge length).
///
/// Azimuthal vertex placement (shared with the fins): ring vertex j of n is at the roll angle
/// 2 pi j / n measured counter-clockwise seen from the nose from +y (fins.hpp), so a ring
/// of n = 8k vertices has vertices at 0, 45, 90, ... deg and the fins of RM-1 root on a vertex
/// line. The faceted cylinder of radius R with n facets has the inscribed radius
/// R cos(pi / n) (faceted_radius()), the radius that matters for embedding fin roots.

#include "common/geometry/surface.hpp"

#include <string>

namespace cartwheel {

/// A sphere: subdivided icosahedron, vertices projected onto the sphere.
struct SphereSpec {
    std::string name = "sphere"; ///< component name
    Vec3 centre = Vec3::Zero();  ///< geometry units
    double radius = 0.5;         ///< > 0
    /// Times every edge is halved, in [0, 8]; 20 * 4^subdivisions triangles.
    int subdivisions = 4;
};

/// Builds the sphere (one component, 20 * 4^subdivisions triangles).
Triangulation make_sphere(const SphereSpec& spec);

/// The nose shapes of a body of revolution.
enum class NoseKind {
    hemisphere,   ///< radius D/2, nose length D/2
    cone,         ///< straight generator, sharp tip, sharp shoulder edge
    tangent_ogive ///< circular-arc generator tangent to the cylinder at the shoulder
};

/// A body of revolution: nose + cylinder + flat base, axis along +x from the nose tip.
struct BodySpec {
    std::string name = "body";
    Vec3 nose_tip = Vec3::Zero();
    NoseKind nose = NoseKind::hemisphere;
    /// Nose length (tip to shoulder) for cone and tangent_ogive; ignored for the hemisphere
    /// (always diameter / 2). A cone's half-angle theta gives nose_length = (D/2) / tan(theta).
    double nose_length = 1.5;
    double diameter = 1.0; ///< > 0
    double length = 20.0;  ///< tip to base, > nose length
    /// Vertices on every full ring (cylinder, shoulder, base rim), in [8, 4096]. Toward the
    /// nose tip and the base centre the count halves as the radius halves (while divisible).
    int azimuthal_segments = 192;
    /// Largest axial spacing of the cylinder rings; they are evenly spaced.
    double axial_spacing = 0.0625;
    /// Segments along the nose generator (equal arc length); 0 picks the count that makes
    /// them as long as a full-ring edge, pi D / azimuthal_segments.
    int nose_segments = 0;
};

/// Builds the body (one component). Throws InputError if the parameters are inconsistent
/// (nose longer than the body, too many rings).
Triangulation make_body_of_revolution(const BodySpec& spec);

/// Axial station of the shoulder (end of the nose, start of the cylinder), absolute x.
double shoulder_x(const BodySpec& spec);
/// Nose length actually used (diameter / 2 for the hemisphere).
double effective_nose_length(const BodySpec& spec);

/// Inscribed radius of a regular n-gon of circumradius r: r cos(pi / n). A point of the
/// cylinder part at distance < faceted_radius from the axis is inside the faceted body.
double faceted_radius(double r, int n);

} // namespace cartwheel
