#pragma once
/// \file
/// What every solve on one mesh sets up, steady or dual time: the flow levels (small cut cells
/// merged, coarse levels agglomerated), the multigrid over them with its boundary data, and the
/// loads on the walls; plus the residual figures both drivers monitor. The drivers
/// (solver/steady/, solver/unsteady/) add their loops, tables and outputs.

#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "solver/loads/loads.hpp"
#include "solver/mesh/flow_level.hpp"
#include "solver/multigrid/multigrid.hpp"
#include "solver/physics/gas.hpp"

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace cartwheel {

/// The levels and multigrid of one mesh. Keeps no reference to the mesh after construction.
template <int Dim> class FlowSession {
  public:
    /// Builds the flow levels of `mesh` (`multigrid_levels` >= 0 overrides the case's
    /// solver.multigrid_levels) and the multigrid from the freestream. With `releasable` (the
    /// mesh itself, non-const), the mesh's flow geometry is freed once the levels hold it
    /// (release_flow_geometry).
    FlowSession(const Case& c, const CartesianMesh<Dim>& mesh, int multigrid_levels,
                CartesianMesh<Dim>* releasable = nullptr);

    const Gas& gas() const { return m_gas; }
    const std::vector<FlowLevel<Dim>>& levels() const { return m_levels; }
    const FlowLevel<Dim>& fine() const { return m_levels.front(); }
    /// The boundary data at construction (the case's freestream in the mesh frame at rest).
    const BoundaryData<Dim>& boundary() const { return m_boundary; }
    Multigrid<Dim>& multigrid() { return *m_multigrid; }
    const Multigrid<Dim>& multigrid() const { return *m_multigrid; }
    bool has_multigrid() const { return m_multigrid != nullptr; }
    /// Frees the multigrid's working memory (before a large final snapshot).
    void release_multigrid() { m_multigrid.reset(); }

    /// Forces and moments of the last residual evaluation on the fine level, per mesh
    /// component and in total, in the mesh frame (solver units).
    std::pair<ForceMoment, std::vector<ForceMoment>> loads() const;

  private:
    const Case& m_case;
    Gas m_gas;
    std::size_t m_components;
    std::vector<FlowLevel<Dim>> m_levels;
    BoundaryData<Dim> m_boundary;
    std::unique_ptr<Multigrid<Dim>> m_multigrid;
};

/// L2 norm over cells of R/V, per equation.
template <int Dim>
Conserved<Dim> residual_norms(const std::vector<Conserved<Dim>>& r, const FlowLevel<Dim>& level);

/// The cell with the largest |density residual| / volume (the one the L2 norm is most
/// sensitive to), for the log: a convergence stall usually sits in a few cells.
template <int Dim>
std::size_t worst_residual_cell(const std::vector<Conserved<Dim>>& r, const FlowLevel<Dim>& level);

/// First cell whose state or residual is not finite, or -1.
template <int Dim> std::int64_t first_non_finite(const std::vector<Conserved<Dim>>& q,
                                                 const std::vector<Conserved<Dim>>& r);

/// Frees what the solver copied into its flow levels (faces, walls, centroids, multigrid
/// parents): about 200 B per cell of a 3D mesh that would otherwise sit idle through the run.
/// What stays (cell keys, levels, regions, flags, volumes, components, the wetted surface) is
/// what the snapshots need.
template <int Dim> void release_flow_geometry(CartesianMesh<Dim>& mesh);

/// The number of threads the run may use: the smaller of the arena and a global_control limit.
int solver_threads();

} // namespace cartwheel
