#pragma once
/// \file
/// Validity checks of a surface before it is meshed, and the safe repairs.
///
/// Every failed check gives one line naming the source (file or recipe), the component and
/// the facet (1-based, as in the file) at fault, for example
///   `wing.tri: component 'canard_left': triangle 1207: edge (88, 91) is open (one triangle)`.
/// Checks, in this order: non-finite coordinates; degenerate facets (zero area/length, or a
/// repeated vertex); open and non-manifold edges (vertices in 2D); inconsistent orientation
/// within a shell; inward-facing shells (negative enclosed volume); self-intersections.
///
/// Intersection rule: facets of one shell must not intersect (other than in the vertices and
/// edges they share); two shells that have a component in common must not intersect each
/// other (touching at a point counts); shells with no component in common may overlap (a
/// canard root inside the body: the mesher meshes the union). The first offending pair (lowest
/// facet numbers) is reported with both facets and their components. Predicates are exact
/// (CGAL: `collinear` for zero area, Polygon Mesh Processing's self_intersections in 3D,
/// segment predicates in 2D); no tolerance is involved.
///
/// Cost: O(n log n) plus the intersection tests, about 1 s for 330,000 triangles.

#include "common/geometry/surface.hpp"

#include <string>
#include <vector>

namespace cartwheel {

/// One closed shell: facets connected through shared edges (3D) or vertices (2D). Shells are
/// numbered (from 1 in messages) in the order of their lowest facet.
struct Shell {
    std::vector<std::int32_t> facets;     ///< 0-based facet indices, increasing
    std::vector<std::int32_t> components; ///< component indices present in the shell
    double volume = 0.0;                  ///< enclosed volume (area in 2D), signed
};

/// What check_surface found on a valid surface.
struct SurfaceReport {
    std::vector<Shell> shells; ///< in the order of their lowest facet
    double total_volume = 0.0; ///< sum of the shells' volumes
};

/// What check_surface allows beyond the rules above (by default nothing).
struct SurfaceCheckOptions {
    /// Facets of one shell may also touch where they have vertices at the same coordinates
    /// (distinct vertex indices), provided they meet nowhere else: the surface union of
    /// components that touch along an edge or at a point is split there, each copy of a
    /// contact vertex or edge bounding one fluid wedge (mesher/surface/union.hpp). Exact.
    bool allow_contact_at_coincident_vertices = false;
};

/// Runs every check; throws InputError on the first failure. `source` names the file or
/// recipe in messages.
template <int Dim> SurfaceReport check_surface(const Surface<Dim>& surface,
                                               const std::string& source,
                                               const SurfaceCheckOptions& options = {});

/// What repair_surface changed, one line each (empty if nothing).
struct RepairLog {
    std::vector<std::string> changes;
};

/// Safe repairs only: merges duplicate vertices (exactly equal coordinates), drops facets that
/// are exact duplicates (same component, same oriented vertices; see surface_cleanup.hpp),
/// makes orientation consistent within each shell (breadth-first through edges used by exactly
/// two facets, flipping the minority) and turns closed inward-facing shells outward. Shell
/// numbers in the log are those check_surface would report on the result. Anything else
/// (open or non-manifold edges, degenerate facets, intersections, a non-orientable shell) is
/// left for check_surface to report. Throws InputError if a facet has an invalid vertex or
/// component index.
template <int Dim> RepairLog repair_surface(Surface<Dim>& surface);

} // namespace cartwheel
