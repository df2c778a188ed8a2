#pragma once
// Spheres for the union and inside tests.
#include "common/shapes/solids.hpp"

#include <string>

namespace cartwheel::test {

/// A subdivided-icosahedron sphere named `name`.
inline Triangulation sphere(const std::string& name, const Vec3& centre, double radius,
                            int subdivisions) {
    SphereSpec spec;
    spec.name = name;
    spec.centre = centre;
    spec.radius = radius;
    spec.subdivisions = subdivisions;
    return make_sphere(spec);
}

} // namespace cartwheel::test
