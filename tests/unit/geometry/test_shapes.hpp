#pragma once
// Small surfaces built in code for the geometry tests (outward oriented unless said otherwise).
#include "common/geometry/surface.hpp"

#include <string>

namespace cartwheel::test {

/// Axis-aligned cube [lo, lo + size]^3, 8 vertices, 12 triangles, one component.
Triangulation make_cube(const Vec3& lo = Vec3::Zero(), double size = 1.0,
                        const std::string& name = "cube", int tag = 1);

/// Icosahedron subdivided `levels` times (20 * 4^levels triangles), vertices projected on the
/// sphere of `radius` about `centre`; one component.
Triangulation make_icosphere(int levels, double radius = 1.0, const Vec3& centre = Vec3::Zero(),
                             const std::string& name = "sphere");

/// Regular n-gon of circumradius `radius` about `centre`, counter-clockwise; one component.
Polyline make_polygon(int n, double radius = 1.0, const Vec2& centre = Vec2::Zero(),
                      const std::string& name = "loop", int tag = 1);

} // namespace cartwheel::test
