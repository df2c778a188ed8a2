#include "solver/loads/loads.hpp"

#include <cmath>
#include <numbers>

namespace cartwheel {

template <int Dim>
std::vector<ForceMoment> integrate_wall_loads(const LevelResidual<Dim>& fine, double p_inf,
                                              const Vec3& moment_centre, std::size_t components) {
    std::vector<ForceMoment> loads(components);
    const FlowLevel<Dim>& level = fine.level();
    const auto& flux = fine.wall_fluxes();
    for (std::size_t w = 0; w < level.wall_count(); ++w) {
        const Vec<Dim> f = flux[w].template segment<Dim>(1) - p_inf * level.wall_area[w];
        Vec3 force = Vec3::Zero();
        Vec3 arm = Vec3::Zero();
        for (int d = 0; d < Dim; ++d) {
            force[d] = f[d];
            arm[d] = level.wall_centroid[w][d] - moment_centre[d];
        }
        if (Dim == 2) arm[2] = 0.0;
        ForceMoment& l = loads[static_cast<std::size_t>(level.wall_component[w])];
        l.force += force;
        l.moment += arm.cross(force);
    }
    return loads;
}

std::vector<double> load_coefficients(int dimension, const ForceMoment& l, const LoadReference& r) {
    const double qs = r.dynamic_pressure * r.area;
    const double qsl = qs * r.length;
    if (dimension == 3)
        return {l.force.x() / qs,    l.force.z() / qs,   l.force.y() / qs,
                -l.moment.x() / qsl, l.moment.y() / qsl, -l.moment.z() / qsl};
    const double a = r.alpha_deg * std::numbers::pi / 180.0;
    const double ca = l.force.x() / qs;
    const double cn = l.force.y() / qs;
    const double cm = -l.moment.z() / qsl;
    return {cn, ca, cm, cn * std::cos(a) - ca * std::sin(a), ca * std::cos(a) + cn * std::sin(a)};
}

LoadReference load_reference(const Case& c, double alpha_deg) {
    LoadReference r;
    r.dynamic_pressure = 0.5 * c.freestream.mach * c.freestream.mach;
    r.area = c.reference.area;
    r.length = c.reference.length;
    r.alpha_deg = alpha_deg;
    return r;
}

std::vector<std::string> load_coefficient_names(int dimension) {
    if (dimension == 3) return {"CA", "CN", "CY", "Cl", "Cm", "Cn"};
    return {"CN", "CA", "Cm", "CL", "CD"};
}

template std::vector<ForceMoment> integrate_wall_loads(const LevelResidual<2>&, double, const Vec3&,
                                                       std::size_t);
template std::vector<ForceMoment> integrate_wall_loads(const LevelResidual<3>&, double, const Vec3&,
                                                       std::size_t);

} // namespace cartwheel
