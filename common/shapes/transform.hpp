#pragma once
/// \file
/// Rigid motions of named components of a surface, for the premeshed relative motion
/// (canards turning about their hinge lines, fins.hpp for the sign conventions).

#include "common/geometry/surface.hpp"

#include <string>
#include <vector>

namespace cartwheel {

/// Rotates the vertices of the facets of the components named in `names` by `angle_deg`
/// (right-handed) about the line through `axis_point` along `axis_direction` (any non-zero
/// length; it is normalised). The rotation is Eigen::AngleAxisd, applied as the shape builders
/// apply it, so rotating a canard built at 0 deg by delta equals building it at delta to
/// round-off. Throws InputError if a name is unknown, if the direction is zero, or if a moved
/// vertex is also used by a facet of a component that does not move (it would tear the surface).
void rotate_components(Triangulation& surface, const std::vector<std::string>& names,
                       const Vec3& axis_point, const Vec3& axis_direction, double angle_deg);

} // namespace cartwheel
