#pragma once
/// \file
/// The sequential-static problem of an unsteady case at one of its time steps: the airframe
/// held where the dual-time run has it at t_n, in a steady flow (the method paper's
/// "sequential-static" loads, which its dynamic ones are compared against).
///
/// - The mesh is the step's own: components that move relative to the body (canards on a
///   schedule, a relative pitching) are meshed where they are at t_n (the premeshed plan's mesh
///   of step n).
/// - The rigid motion of the whole domain (a roll, a pitching with treatment = "domain") is held
///   by turning the freestream into the mesh axes, R(t_n)^T V_inf, instead of turning the mesh.
///   Nothing moves, so no grid speed enters: the flow is steady.
/// - The loads are reported in the frame the dual-time run reports them in (case_motion.hpp:
///   the non-rolling body frame of a roll, a relatively pitching body's own axes), with its
///   forces.csv attitude columns, so the two tables compare column by column.
///
/// The steady case it returns stops by the unsteady case's [time.static] rules.

#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "solver/steady/steady_solver.hpp"

#include <cstdint>
#include <vector>

namespace cartwheel {

struct StaticPoint {
    std::int64_t step = 0;
    /// The steady case: the unsteady case with its freestream's angles turned into the mesh
    /// axes of step `step`, no motion, and time.static's stopping rules as its steady [time].
    Case steady;
    HeldAttitude held; ///< the reporting frame and the attitude columns of step `step`
};

/// The sequential-static point of `unsteady` (mode = "unsteady") at its time step `step` >= 0
/// (t = step dt), for a mesh with components `components` (the mesh's order). Throws
/// InputError for a steady case or a negative step.
template <int Dim> StaticPoint
static_point_of(const Case& unsteady, const std::vector<Component>& components, std::int64_t step);

} // namespace cartwheel
