#pragma once
/// \file
/// Exact cut-cell geometry of one Cartesian cell (docs/mesher.md, step 4).
///
/// Conventions (owned here, after docs/mesher.md):
/// - The cell is the axis-aligned box [lo, hi] (Bounds<Dim>). Face index f = 2 * axis + side,
///   side 0 the lower face (outward normal -e_axis), side 1 the upper face (+e_axis).
///   Corner index c: bit `axis` of c is 1 where the corner sits at hi[axis].
/// - **Symbolic perturbation.** Every topological decision is taken exactly (CGAL filtered
///   predicates on the input doubles) as if the whole grid were translated by (e0, e1, e2),
///   e0 >> e1 >> e2 > 0, infinitesimal. So a surface vertex with x[a] == lo[a] lies *outside*
///   the cell (below its lower face), one with x[a] == hi[a] inside; a facet lying in a face
///   plane belongs to the cell below that plane. All geometry is then evaluated at zero
///   translation. Neighbouring cells (same or different levels) take the same decisions, and
///   the same (surface edge, plane) or (facet, grid line) pair gives bit-identical points.
/// - **Fluid region**: a connected component of the cell's fluid (the cell minus the body).
///   A cell split by a thin body (trailing edge, canard tip, canard-body gap) has several.
/// - **Aperture** of a face for a region: the area (2D: length) of the part of the face that
///   bounds that region, >= 0. Its centroid is in the global frame.
/// - **Wall piece**: the part of one surface facet inside the cell (3D: a convex polygon, 2D: a
///   segment). Its area vector points out of the fluid into the body (minus the facet's
///   outward normal times its area), so for every region
///   sum_f (+-e_axis(f)) * aperture_f + sum_walls area_vector = 0 (closure, to round-off).
/// - Volumes are areas in 2D; lengths are in the case's geometry units.
///
/// Input contract: the surface is closed, outward oriented, free of self-intersections and of
/// zero-area facets (the union step guarantees it); `facets` lists (at least) every facet whose
/// closed facet touches the closed box, each once.
///
/// Corner status contract: whenever the surface crosses a cell edge, the status of every
/// corner follows exactly from the crossings and the facets' orientation, and the caller's
/// seed is ignored. Only when no cell edge is crossed (the surface pierces faces or lies
/// inside the cell; all corners then share one status) is `lo_corner_inside` used: the
/// status of the perturbed lo corner, which the caller gets from a neighbour's
/// CutCell::corner_inside (corners are shared and perturbed identically), from the flood fill,
/// or exactly from is_inside_perturbed().

#include "common/geometry/surface.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace cartwheel {

/// Fluid part of one Cartesian face belonging to one region.
template <int Dim> struct FaceFluid {
    double aperture = 0.0;                ///< area (2D: length), >= 0
    Vec<Dim> centroid = Vec<Dim>::Zero(); ///< global frame; the face centre if aperture == 0
};

/// One connected fluid piece of a Cartesian face (a polygon with holes in 3D, an interval in
/// 2D). Pieces of the same face of two same-level neighbours are identical and carry the same
/// `key`, so the lead pairs the regions on both sides by (face, key).
template <int Dim> struct FacePiece {
    std::int32_t face = 0; ///< 2 * axis + side
    /// Owner: regions[region] if >= 0, slivers[-1 - region] if < 0.
    std::int32_t region = 0;
    double area = 0.0;
    Vec<Dim> centroid = Vec<Dim>::Zero();
    /// Smallest facet index among the surface traces bounding the piece; -1 for a piece bounded
    /// only by the face's own edges (then it is the only piece of that face).
    std::int32_t key = -1;
};

/// The part of one surface facet inside the cell.
template <int Dim> struct WallPiece {
    Vec<Dim> area_vector = Vec<Dim>::Zero(); ///< out of the fluid, into the body
    Vec<Dim> centroid = Vec<Dim>::Zero();    ///< global frame
    std::int32_t facet = 0;                  ///< index into Surface::facets
    std::int32_t component = 0;              ///< Surface::facet_component of the facet
    /// Owner: regions[region] if >= 0, slivers[-1 - region] if < 0.
    std::int32_t region = 0;
};

/// One control volume of a cut cell.
template <int Dim> struct FluidRegion {
    double volume = 0.0;                         ///< > 0 for CutCell::regions
    Vec<Dim> centroid = Vec<Dim>::Zero();        ///< global frame
    std::array<FaceFluid<Dim>, 2 * Dim> faces{}; ///< indexed by face 2 * axis + side
    /// Bit c set: corner c of the cell is fluid and belongs to this region.
    std::uint32_t corners = 0;
    /// For slivers: the face with the largest aperture, through which the lead merges the
    /// sliver (its wall pieces) into the neighbour's region. -1 for regular regions.
    std::int32_t merge_face = -1;
};

/// Result of compute_cut_cell. Vectors keep their capacity when the object is reused.
template <int Dim> struct CutCell {
    /// Fluid regions of positive volume (empty: the cell is solid).
    std::vector<FluidRegion<Dim>> regions;
    /// Regions whose volume vanishes in the perturbation limit (a body face lying in a cell
    /// face leaves a fluid film of zero thickness): never control volumes. The lead merges
    /// their wall pieces into the neighbour across `merge_face`.
    std::vector<FluidRegion<Dim>> slivers;
    std::vector<WallPiece<Dim>> walls;       ///< every wall piece, with its owner
    std::vector<FacePiece<Dim>> face_pieces; ///< every fluid face piece, with its owner
    /// Bit c set: corner c (perturbed) is inside the body.
    std::uint32_t corner_inside = 0;
    /// True if the corner status came from the caller's seed (no cell edge is crossed).
    bool used_seed = false;
    /// True if a closed shell lying wholly inside the cell had several candidate regions and
    /// was attached to the first one without an exact containment test (see limitations in
    /// cut_cell_3d.cpp); never seen in the project's cases.
    bool ambiguous_nesting = false;
};

/// Tuning of compute_cut_cell.
struct CutCellOptions {
    /// A region whose volume is <= this fraction of the box volume is a sliver (its exact
    /// volume is zero in the perturbation limit; round-off leaves ~1e-16).
    double sliver_fraction = 1e-13;
};

/// Computes the fluid regions of the box `box` cut by `surface`, from the facets `facets`
/// (contract at the top of this file). `lo_corner_inside` is used only when no box edge is
/// crossed (CutCell::used_seed). Reuses `out`'s storage. Throws std::invalid_argument on a
/// zero-area facet and std::runtime_error if the facets do not close inside the box (input
/// contract violated: a facet touching the box was left out, or the surface is open).
template <int Dim> void compute_cut_cell(const Bounds<Dim>& box, const Surface<Dim>& surface,
                                         std::span<const std::int32_t> facets,
                                         bool lo_corner_inside, CutCell<Dim>& out,
                                         const CutCellOptions& options = {});

/// Convenience overload returning a fresh CutCell.
template <int Dim>
CutCell<Dim> compute_cut_cell(const Bounds<Dim>& box, const Surface<Dim>& surface,
                              std::span<const std::int32_t> facets, bool lo_corner_inside,
                              const CutCellOptions& options = {});

/// What face_fluid_pieces needs of a coarse cell's CutCell to give sub-face pieces their
/// owners: the corner status, which corners each region and sliver holds, and the owner of each
/// facet's wall piece. A view: the spans belong to the caller and must outlive its use.
template <int Dim> struct CellOwners {
    std::uint32_t corner_inside = 0;               ///< CutCell::corner_inside
    std::span<const std::uint32_t> region_corners; ///< FluidRegion::corners of every region
    std::span<const std::uint32_t> sliver_corners; ///< FluidRegion::corners of every sliver
    std::span<const std::int32_t> wall_facets;     ///< WallPiece::facet of every wall piece
    std::span<const std::int32_t> wall_regions;    ///< WallPiece::region, in the same order
};

/// Fluid pieces of a sub-face shared with a finer neighbour: `sub_face` is a degenerate box
/// (lo[a] == hi[a] == the plane of face `face` of `box`) inside that face, on the finer grid.
/// Each piece gets its area, centroid, key (as in FacePiece; identical to the finer cell's own
/// piece on that face) and the coarse owner `region` (index into `cell`'s regions, or
/// -1 - sliver). `cell` must be the result of compute_cut_cell for `box` with the same
/// `facets`. Appends to `out`.
template <int Dim>
void face_fluid_pieces(const Bounds<Dim>& box, int face, const Bounds<Dim>& sub_face,
                       const Surface<Dim>& surface, std::span<const std::int32_t> facets,
                       const CutCell<Dim>& cell, std::vector<FacePiece<Dim>>& out);

/// As above, from the owners of the coarse cell's CutCell only (for callers that keep the
/// cut-cell results compact); the same pieces, bit for bit.
template <int Dim>
void face_fluid_pieces(const Bounds<Dim>& box, int face, const Bounds<Dim>& sub_face,
                       const Surface<Dim>& surface, std::span<const std::int32_t> facets,
                       const CellOwners<Dim>& cell, std::vector<FacePiece<Dim>>& out);

/// Exact inside test of the perturbed grid point `point` (+ (e0, e1, e2)): parity of the
/// crossings of the ray from it along +x. `facets` must contain every facet that meets that
/// ray (more is fine, each once).
template <int Dim> bool is_inside_perturbed(const Vec<Dim>& point, const Surface<Dim>& surface,
                                            std::span<const std::int32_t> facets);

} // namespace cartwheel
