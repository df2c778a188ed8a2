#pragma once
/// \file
/// The steady solve: FAS multigrid cycles (multigrid/multigrid.hpp) from the freestream (or a
/// full-multigrid start, or a restart) until the density residual has fallen by the case's
/// time.residual_drop orders of magnitude, the loads have settled (time.loads_window, if set)
/// or time.cycles cycles are done. Per cycle it
/// records the L2 residual of each equation and the loads (history.csv, forces.csv); at the
/// end it writes the restart file (and, on request, restarts every output.restart_every
/// cycles) and the VTK snapshot (solution.vtu, surface.vtp; numbered ones every
/// output.vtk_every cycles, gathered in solution.pvd and surface.pvd: output/vtk_series.hpp). A NaN
/// or Inf stops the run with NumericalFailure naming the cell and the cycle, after the last good
/// state was written as the restart file.

#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "solver/adaptation/refine_sensor.hpp"
#include "solver/physics/gas.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cartwheel {

/// What a steady solve of an airframe held where an unsteady case has it at one of its steps
/// reports (solver/steady/sequential_static.hpp): the loads turned into the frame the dual-time
/// run reports them in, and forces.csv's attitude columns.
struct HeldAttitude {
    Eigen::Matrix3d loads_frame = Eigen::Matrix3d::Identity(); ///< mesh frame -> reporting frame
    double incidence_deg = 0.0; ///< the flow's incidence on the body: the 2D wind axes of CL, CD
    double time = 0.0;          ///< forces.csv "time": the step's (s; non-dimensional without a
                                ///< time scale)
    double phi_deg = 0.0;       ///< 3D: the roll angle
    double delta_deg = 0.0;     ///< 3D: the canard deflection
};

struct SteadyOptions {
    /// Where forces.csv, history.csv, restart.cwr and the VTK files go; empty: write nothing
    /// (tests).
    std::filesystem::path output_folder;
    std::optional<std::filesystem::path> restart_from;
    std::uint64_t mesh_id = 0; ///< content id of the mesh file (binds restarts to it)
    int max_cycles = -1;       ///< overrides time.cycles when >= 0
    int multigrid_levels = -1; ///< overrides solver.multigrid_levels when >= 0
    /// Write refinement marks of the final state (solver/adaptation/refine_sensor.hpp).
    std::optional<RefineMarkSettings> refine_marks;
    /// Asked before each cycle; true ends the run there as the cycle cap would (restart,
    /// tables, snapshot and marks written) and sets SteadyReport::interrupted. The solver
    /// binds it to SIGINT and SIGTERM (common/cli/stop_signals.hpp). Empty: never.
    std::function<bool()> stop_requested;
    /// A sequential-static solve: the loads' frame and forces.csv columns (empty: the mesh
    /// frame, no roll, the case's fixed canard deflection).
    std::optional<HeldAttitude> held;
};

struct SteadyReport {
    int cycles = 0;         ///< cycles done in all (a resumed run counts the earlier ones)
    double orders = 0.0;    ///< log10(first / last density residual)
    bool converged = false; ///< reached time.residual_drop
    /// Stopped by time.loads_window: every total coefficient settled within
    /// time.loads_tolerance over that many of this run's last cycles (before the residual drop).
    bool loads_settled = false;
    bool interrupted = false; ///< ended by SteadyOptions::stop_requested
    std::vector<std::string> coefficient_names;
    std::vector<double> coefficients;                        ///< total, final state
    std::vector<std::vector<double>> component_coefficients; ///< per mesh component
    std::vector<double> density_residual;                    ///< per cycle (this run)
    double seconds = 0.0;                                    ///< the whole solve, set-up included
    double cycle_seconds = 0.0;                              ///< in the multigrid cycles only
    std::size_t positivity_guards = 0;        ///< smoother updates refused (rho or p <= 0)
    std::size_t reconstruction_fallbacks = 0; ///< faces reconstructed at first order for positivity
    std::size_t rejected_corrections = 0;     ///< coarse-grid corrections refused
    std::size_t levels = 0;                   ///< multigrid levels used
};

/// Runs the steady solve of `c` on `mesh`. `final_state`, if given, receives the fine
/// conserved state per control volume of the fine flow level: per mesh cell, in the mesh's
/// order, unless small cut cells were merged (then per control volume, as make_flow_levels
/// with the same fraction numbers them).
template <int Dim> SteadyReport solve_steady(const Case& c, const CartesianMesh<Dim>& mesh,
                                             const SteadyOptions& options,
                                             std::vector<Conserved<Dim>>* final_state = nullptr);
/// The same, consuming `mesh`: once the flow levels are built, the mesh's faces, walls and
/// multigrid tables are freed (about 200 B per cell in 3D), so a large run holds one copy of
/// its geometry. What the VTK snapshots need stays.
template <int Dim> SteadyReport solve_steady(const Case& c, CartesianMesh<Dim>&& mesh,
                                             const SteadyOptions& options,
                                             std::vector<Conserved<Dim>>* final_state = nullptr);

} // namespace cartwheel
