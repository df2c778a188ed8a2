#pragma once
/// \file
/// The geometry of a case at one time step: every [[geometry.part]] read or built, the
/// file components named as the case says, the moving components placed where the motion
/// puts them at that step (canards turned about their hinge line by delta(t_n), relative to the
/// geometry as given), and the result checked (watertight, outward, no self-intersection
/// within a component). Overlapping components stay separate surfaces: the mesher meshes
/// their union.

#include "common/casefile/case.hpp"
#include "common/geometry/checks.hpp"
#include "common/geometry/surface.hpp"

#include <cstdint>

namespace cartwheel {

template <int Dim> struct CaseSurface {
    Surface<Dim> surface;
    SurfaceReport report;
    std::int64_t step = 0;
    double time_s = 0.0;                ///< physical time of the step
    double canard_deflection_deg = 0.0; ///< delta(t_n) applied to the canards (0 if none)
};

/// Physical time of step n, seconds: n dt for an unsteady case; a steady case has step 0 only.
/// Throws InputError for a step out of range.
double step_time(const Case& c, std::int64_t step);

/// Assembles, places and checks the case's surface at `step`. Dim must equal the case's
/// dimension. Throws InputError (one line) for any defect of the inputs.
template <int Dim> CaseSurface<Dim> assemble_case_surface(const Case& c, std::int64_t step);

/// Logs the per-component and per-shell summary of `s` (facets, enclosed volumes).
template <int Dim> void log_surface_summary(const CaseSurface<Dim>& s);

} // namespace cartwheel
