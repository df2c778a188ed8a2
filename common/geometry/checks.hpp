#pragma once
/// \file
/// Validity checks of a surface before it is meshed, and the safe repairs.
///
/// Every failed check gives one line naming the source (file or recipe), the component and
/// the facet (1-based, as in the file) at fault, for example
///   `wing.tri: component 'canard_left': triangle 1207: edge (88, 91) is open (one triangle)`.
/// Checks, in this order: non-finite coordinates; degenerate facets (zero area/length, or a
/// repeated vertex); open and non-manifold edges (vertices in 2D); inconsistent orientation
/// within a shell; inward-facing shells (negative enclosed volume); self-intersections within
/// a component (facets of different components may overlap: the mesher takes the union).

#include "common/geometry/surface.hpp"

#include <string>
#include <vector>

namespace cartwheel {

/// One closed shell: facets connected through shared edges (3D) or vertices (2D).
struct Shell {
    std::vector<std::int32_t> facets;
    std::vector<std::int32_t> components; ///< component indices present in the shell
    double volume = 0.0;                  ///< enclosed volume (area in 2D), signed
};

struct SurfaceReport {
    std::vector<Shell> shells;
    double total_volume = 0.0; ///< sum of the shells' volumes
};

/// Runs every check; throws InputError on the first failure. `source` names the file or
/// recipe in messages.
template <int Dim>
SurfaceReport check_surface(const Surface<Dim>& surface, const std::string& source);

/// What repair_surface changed, one line each (empty if nothing).
struct RepairLog {
    std::vector<std::string> changes;
};

/// Safe repairs only: merges duplicate vertices (exactly equal coordinates), drops facets that
/// are exact duplicates, makes orientation consistent within each shell and turns inward-facing
/// shells outward. Anything else is left for check_surface to report.
template <int Dim> RepairLog repair_surface(Surface<Dim>& surface);

} // namespace cartwheel
