#pragma once
/// \file
/// The geometry of a case at one time step: every [[geometry.part]] read or built, the
/// file components named as the case says, the moving components placed where the motion
/// puts them at that step (canards turned about their hinge line by delta(t_n); the components
/// of a relative pitching turned about the pitch point by alpha(t_n), in the (x, z) plane in 3D,
/// the (x, y) plane in 2D; both relative to the geometry as given), and the result checked
/// (watertight, outward, no self-intersection within a component). Overlapping components stay
/// separate surfaces: the mesher meshes their union.

#include "common/casefile/case.hpp"
#include "common/geometry/checks.hpp"
#include "common/geometry/surface.hpp"

#include <cstdint>
#include <optional>

namespace cartwheel {

/// Placements whose angles agree to within this (degrees) are one position and share a mesh.
/// 1e-9 deg moves an RM-1 canard tip by 1e-11 D, far below the surface's own float precision,
/// while the dither schedule's reversal and second ramp pass the first ramp's angles only up to
/// a few ulps: grouped bitwise, schedule 1 would need 49 meshes instead of 22.
inline constexpr double position_tolerance_deg = 1e-9;

/// What the motion moves at one step, relative to the geometry as given (frames and signs:
/// common/motion/frames.hpp). The one place these angles are computed: the mesher places the
/// components with them and the step plan (step_plan.hpp) groups steps by them, so equal
/// placements give bit-identical surfaces.
struct StepPlacement {
    std::int64_t step = 0;
    double time_s = 0.0;              ///< step_time(c, step)
    std::optional<double> canard_deg; ///< delta(t_n) of the canards, when the case has canards
    std::optional<double> pitch_deg;  ///< alpha(t_n) of a relative pitching, degrees
    /// True if the two placements are one position: each angle present in both or in neither,
    /// and equal to within position_tolerance_deg.
    bool same_position(const StepPlacement& other) const;
};

template <int Dim> struct CaseSurface {
    Surface<Dim> surface;
    SurfaceReport report;
    std::int64_t step = 0;
    double time_s = 0.0;                ///< physical time of the step
    double canard_deflection_deg = 0.0; ///< delta(t_n) applied to the canards (0 if none)
    double pitch_deg = 0.0; ///< alpha(t_n) applied to relatively pitching components (0 if none)
};

/// Physical time of step n, seconds: n dt for an unsteady case; a steady case has step 0 only.
/// Throws InputError for a step out of range.
double step_time(const Case& c, std::int64_t step);

/// The placement of `step` (time, canard deflection, relative pitch angle). Throws InputError
/// for a step out of range.
StepPlacement step_placement(const Case& c, std::int64_t step);

/// Assembles, places and checks the case's surface at `step`. Dim must equal the case's
/// dimension. Throws InputError (one line) for any defect of the inputs.
template <int Dim> CaseSurface<Dim> assemble_case_surface(const Case& c, std::int64_t step);

/// Logs the per-component and per-shell summary of `s` (facets, enclosed volumes).
template <int Dim> void log_surface_summary(const CaseSurface<Dim>& s);

} // namespace cartwheel
