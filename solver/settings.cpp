#include "solver/settings.hpp"

namespace cartwheel {

SpatialScheme spatial_scheme_of(const SolverSettings& s) {
    SpatialScheme scheme;
    scheme.flux = flux_scheme_from_name(s.flux);
    scheme.order = s.order;
    scheme.limiter = parse_limiter(s.limiter);
    scheme.venkatakrishnan_k = s.venkatakrishnan_k;
    scheme.positivity_floor = s.positivity_floor;
    return scheme;
}

MultigridSettings multigrid_settings_of(const SolverSettings& s, int dimension) {
    MultigridSettings m;
    m.rk_coefficients = s.rk_coefficients;
    m.cfl = s.cfl.value_or(default_cfl(dimension));
    m.wall_cfl = s.wall_cfl.value_or(m.cfl);
    m.w_cycle = s.cycle == "W";
    m.pre_smoothing = s.pre_smoothing;
    m.post_smoothing = s.post_smoothing;
    m.coarsest_smoothing = s.coarsest_smoothing;
    m.correction_damping = s.correction_damping;
    m.correction_smoothing = s.correction_smoothing;
    return m;
}

template <int Dim> BoundaryData<Dim> boundary_data_of(const Case& c, const Gas& gas) {
    BoundaryData<Dim> b;
    const Vec3 direction = c.freestream.direction(Dim);
    b.freestream = freestream_state<Dim>(gas, c.freestream.mach, direction.head<Dim>());
    for (int side = 0; side < 2 * Dim; ++side)
        b.symmetry[static_cast<std::size_t>(side)] =
            c.domain.symmetry[static_cast<std::size_t>(side)];
    return b;
}

template BoundaryData<2> boundary_data_of(const Case&, const Gas&);
template BoundaryData<3> boundary_data_of(const Case&, const Gas&);

} // namespace cartwheel
