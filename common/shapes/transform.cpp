#include "common/shapes/transform.hpp"

#include "common/core/error.hpp"
#include "common/shapes/mesh_builder.hpp"

#include <fmt/format.h>

namespace cartwheel {

void rotate_components(Triangulation& surface, const std::vector<std::string>& names,
                       const Vec3& axis_point, const Vec3& axis_direction, double angle_deg) {
    const double length = axis_direction.norm();
    if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(angle_deg))
        throw InputError("rotate_components: the axis direction must be finite and non-zero");
    std::vector<char> moving_component(surface.components.size(), 0);
    for (const std::string& name : names) {
        const int c = surface.find_component(name);
        if (c < 0) throw InputError(fmt::format("rotate_components: no component '{}'", name));
        moving_component[static_cast<std::size_t>(c)] = 1;
    }
    // 0: unused, 1: used by moving facets only, 2: used by a fixed facet.
    std::vector<char> state(surface.vertices.size(), 0);
    for (std::size_t f = 0; f < surface.facets.size(); ++f) {
        const bool moving = moving_component[static_cast<std::size_t>(surface.facet_component[f])];
        for (std::int32_t v : surface.facets[f]) {
            char& s = state[static_cast<std::size_t>(v)];
            if (!moving)
                s = 2;
            else if (s == 0)
                s = 1;
        }
    }
    for (std::size_t f = 0; f < surface.facets.size(); ++f) {
        if (!moving_component[static_cast<std::size_t>(surface.facet_component[f])]) continue;
        for (std::int32_t v : surface.facets[f])
            if (state[static_cast<std::size_t>(v)] == 2)
                throw InputError(fmt::format(
                    "rotate_components: vertex {} of component '{}' is shared with a component "
                    "that does not move",
                    v + 1,
                    surface.components[static_cast<std::size_t>(surface.facet_component[f])].name));
    }
    if (angle_deg == 0.0) return;
    const Eigen::Matrix3d rotation =
        shapes_detail::rotation_matrix(axis_direction / length, angle_deg);
    for (std::size_t v = 0; v < surface.vertices.size(); ++v)
        if (state[v] == 1)
            surface.vertices[v] =
                shapes_detail::rotate_about(rotation, axis_point, surface.vertices[v]);
}

} // namespace cartwheel
