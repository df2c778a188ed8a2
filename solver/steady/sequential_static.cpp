#include "solver/steady/sequential_static.hpp"

#include "common/core/error.hpp"
#include "solver/unsteady/case_motion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cartwheel {

namespace {

double rad_to_deg(double a) { return a * 180.0 / std::numbers::pi; }

/// `f` with its angles set to those of direction `d` (unit, in the mesh axes; Freestream::
/// direction's convention: 3D (cos a cos b, -sin b, sin a cos b), 2D (cos a, sin a)).
void point_freestream_along(Freestream& f, const Vec3& d, int dimension) {
    if (dimension == 2) {
        f.alpha_deg = rad_to_deg(std::atan2(d.y(), d.x()));
        f.beta_deg = 0.0;
        return;
    }
    f.beta_deg = rad_to_deg(std::asin(std::clamp(-d.y(), -1.0, 1.0)));
    f.alpha_deg = rad_to_deg(std::atan2(d.z(), d.x()));
}

} // namespace

template <int Dim> StaticPoint
static_point_of(const Case& unsteady, const std::vector<Component>& components, std::int64_t step) {
    if (unsteady.time.mode != TimeSettings::Mode::unsteady)
        throw InputError(unsteady.info.file.string() +
                         ": a sequential-static solve holds an unsteady case at one of its steps; "
                         "this case is steady already");
    if (step < 0) throw InputError(fmt::format("static step {}: must be >= 0", step));
    if (unsteady.motion.free_roll)
        throw InputError(unsteady.info.file.string() +
                         ": a free roll's angle at a step is known only by running it "
                         "(motion.roll.free = true): no sequential-static solve");
    const CaseMotion<Dim> motion(unsteady, components);
    // Solver time units (geometry units / a_inf): dt_nd is in reference.length / V_inf.
    const double to_nd = unsteady.freestream.mach / unsteady.reference.length;
    const double t = static_cast<double>(step) * unsteady.time.dt_nd / to_nd;
    const MotionState<Dim> m = motion.at(t);

    StaticPoint point;
    point.step = step;
    point.steady = unsteady;
    Vec<Dim> wind = unsteady.freestream.direction(Dim).template head<Dim>();
    wind = m.body_to_inertial.transpose() * wind;
    Vec3 d = Vec3::Zero();
    d.head<Dim>() = wind;
    point_freestream_along(point.steady.freestream, d.normalized(), Dim);
    point.steady.motion = MotionSettings{};
    // The case's snapshot and restart cadences count the dynamic run's steps, not cycles: a
    // static solve writes its final snapshot and restart only.
    point.steady.output.vtk_every = 0;
    point.steady.output.restart_every = 0;
    TimeSettings& time = point.steady.time;
    const TimeSettings::StaticSolve& rules = unsteady.time.static_solve;
    time = TimeSettings{};
    time.mode = TimeSettings::Mode::steady;
    time.cycles = rules.cycles;
    time.residual_drop = rules.residual_drop;
    time.divergence_orders = rules.divergence_orders;
    time.loads_window = rules.loads_window;
    time.loads_tolerance = rules.loads_tolerance;

    point.held.loads_frame = m.loads_frame;
    point.held.incidence_deg = m.incidence_deg;
    point.held.time = unsteady.time_scale ? t * motion.seconds_per_unit() : t * to_nd;
    point.held.phi_deg = m.roll_deg;
    point.held.delta_deg = m.deflection_deg;
    return point;
}

template StaticPoint static_point_of<2>(const Case&, const std::vector<Component>&, std::int64_t);
template StaticPoint static_point_of<3>(const Case&, const std::vector<Component>&, std::int64_t);

} // namespace cartwheel
