#pragma once
/// \file
/// ParaView output of a flow solution: the volume .vtu of the fine control volumes and the
/// surface .vtp of the wetted surface with its pressure coefficient (common/io/vtk_output.hpp
/// writes both, compressed binary, atomically).
///
/// Conventions:
/// - Coordinates are those of the mesh: geometry units, body frame (steady runs have no
///   roll, so the body and inertial frames agree). 2D output lies in the plane z = 0.
/// - Quantities are non-dimensional as in solver/physics/gas.hpp. Cp = (p - p_inf) / q_inf with
///   q_inf = rho_inf |u_inf|^2 / 2 (M_inf^2 / 2); entropy error = s / s_inf - 1 with
///   s = p / rho^gamma (0 in isentropic flow; it measures numerical entropy production).
/// - A control volume is drawn as its octree leaf box (the regions of a split leaf overlap);
///   its values are those of the cell (centroid values, no reconstruction).
/// - Wall pressure of a control volume: the normal momentum flux through its wall pieces
///   divided by their area, from the last residual evaluation (the pressure the loads
///   integrate, solver/loads/loads.hpp); the cell pressure where it has no wall piece.
/// - Each facet of the wetted surface takes the wall pressure of the control volume containing
///   its centroid, located by its leaf key (common/mesh/grid.hpp cells_at); of the regions of
///   a split leaf, the one with a wall piece facing the facet's way whose plane passes nearest
///   the centroid (the mesher merges coplanar pieces, so their centroids can lie far from it). A
///   centroid on a leaf face goes to the upper leaf (half-open rule); if that leaf has no wall
///   piece (a facet lying in a grid plane: the missile's base), the facet takes the nearest wall
///   piece's cell among the leaves a small nudge away (along its normal, both ways, and along the
///   axes): the fluid side, or the neighbour to which the mesher gave the wall of a zero-volume
///   sliver.

#include "common/io/vtk_output.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "solver/discretization/level_residual.hpp"
#include "solver/mesh/flow_level.hpp"
#include "solver/physics/gas.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace cartwheel {

/// Per control volume of `fine` (its level): the wall pressure (see above) of the state `q`
/// the slot fluxes were last computed for (LevelResidual::residual at `q`).
template <int Dim> std::vector<double> wall_pressures(const LevelResidual<Dim>& fine,
                                                      const std::vector<Conserved<Dim>>& q);

/// Per facet of `mesh.wetted_surface`: the control volume (cell of `fine`) whose wall pressure
/// it takes (see above), or -1 if none contains its centroid (a facet outside the mesh's fluid
/// leaves).
template <int Dim>
std::vector<std::int64_t> facet_cells(const CartesianMesh<Dim>& mesh, const FlowLevel<Dim>& fine);

/// Writes the volume .vtu of state `q` (per control volume of `fine`, the fine level of `mesh`;
/// a mesh cell merged into a neighbour's volume shows that volume's values) with cell arrays
/// density, velocity (3 components), pressure, mach, cp, entropy_error, level, region, cut
/// (1 for cut cells), residual (density residual of `r` divided by the volume). Atomic;
/// throws InputError if the file cannot be written. With `placement` (a moving domain drawn in
/// the inertial frame) the cells are placed by it and the velocity turned by its rotation.
template <int Dim>
void write_solution_vtu(const std::filesystem::path& path, const CartesianMesh<Dim>& mesh,
                        const FlowLevel<Dim>& fine, const Gas& gas,
                        const Primitive<Dim>& freestream, const std::vector<Conserved<Dim>>& q,
                        const std::vector<Conserved<Dim>>& r,
                        const PointPlacement* placement = nullptr);

/// Writes the wetted surface of `mesh` as a .vtp with cell arrays cp, pressure, cell (the
/// control volume each facet took its pressure from, -1 if none: those facets get p_inf) and
/// the component index and tag. `facet_cell` is facet_cells(mesh, fine) (fixed for a mesh:
/// computed once for a series of snapshots), `wall_pressure` per control volume
/// (wall_pressures). Atomic; throws InputError if the file cannot be written. `placement`
/// places the points (see write_solution_vtu).
template <int Dim> void write_surface_cp_vtp(const std::filesystem::path& path,
                                             const CartesianMesh<Dim>& mesh,
                                             const Primitive<Dim>& freestream,
                                             const std::vector<std::int64_t>& facet_cell,
                                             const std::vector<double>& wall_pressure,
                                             const PointPlacement* placement = nullptr);

} // namespace cartwheel
