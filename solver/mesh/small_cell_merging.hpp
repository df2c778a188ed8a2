#pragma once
/// \file
/// Small-cell merging: a cut cell whose fluid volume is a tiny fraction of its leaf box (a
/// sliver where the surface just clips a leaf, down to 1e-9 of the box at RM-1's tail fins)
/// is solved as part of a neighbouring control volume, as Cart3D does. Left alone, such a
/// cell takes a pseudo-time step cfl V / lambda of order its volume fraction, and its
/// residual per volume R / V, of order (the change of its neighbours) x (face area) / V,
/// dominates the residual norm long after the flow has converged.
///
/// Rule: a cut cell with V < fraction x (its leaf box volume) joins the neighbour across its
/// interior face of largest aperture (all of them where several tie, to 1e-9 relative, so
/// that a symmetric mesh merges symmetrically); chains and clusters of small
/// cells join into one control volume (union-find), which is a cell of the fine flow level.
/// The merged control volume has the summed volume and the volume-weighted centroid; its
/// faces, boundary faces and wall pieces are those of its members (faces between two members
/// dropped), each kept with its own centroid, so its closure holds exactly when theirs does.

#include "common/mesh/cartesian_mesh.hpp"
#include "solver/mesh/flow_level.hpp"

#include <cstdint>
#include <vector>

namespace cartwheel {

/// Which control volume every mesh cell is solved in.
struct CellMerging {
    std::vector<std::int32_t> control_volume; ///< per mesh cell
    std::vector<std::int32_t> representative; ///< per control volume: its largest mesh cell
    std::size_t merged_cells = 0;             ///< mesh cells that joined another's volume
    std::size_t small_cells = 0;              ///< cut cells below the fraction
    std::size_t isolated = 0;                 ///< of those, cells without an interior face
    /// Control volumes still below the fraction of their representative's leaf box (clusters
    /// of small cells with no larger neighbour).
    std::size_t small_volumes = 0;
};

/// The default fraction in `dim` dimensions. On 3D RM-1 at M 1.6 (CFL 3, 4 damped levels,
/// 150 W-cycles) 0.1 takes the residual from 5.07 to 5.96 orders on 0.31M cells (2.5e-4 ->
/// 3.6e-6); on 0.97M cells from 1.1e-3 to 4.7e-5 (4.95 orders against 5.05: the first
/// cycle's residual, which unmerged slivers inflate, falls more). 0.25 gives 3.3e-5 there,
/// 5.05 orders. In 2D (NACA 0012 at M 0.8) merging slows the multigrid (5.69 orders in 150
/// cycles instead of 6.01), so 2D merges nothing unless asked.
inline double default_small_cell_fraction(int dim) { return dim == 3 ? 0.1 : 0.0; }

/// The merging of `mesh` for `fraction` (>= 0; 0: none, every cell its own volume). `fine` is
/// the unmerged fine level of `mesh` (one control volume per cell). Control volumes are
/// numbered in the order of their representatives (the mesh's space-filling-curve order).
template <int Dim> CellMerging small_cell_merging(const CartesianMesh<Dim>& mesh,
                                                  const FlowLevel<Dim>& fine, double fraction);

/// The fine level of control volumes `merging` defines on the unmerged level `fine`; its
/// `control_volume` map is set (empty when nothing merged: then `fine` itself is returned).
template <int Dim> FlowLevel<Dim> merge_cells(FlowLevel<Dim> fine, const CellMerging& merging);

} // namespace cartwheel
