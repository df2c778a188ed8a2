#pragma once
/// \file
/// The dual-time solve of a case: on one mesh (solve_unsteady) for motion that does not change
/// the mesh (the whole domain rolling or pitching rigidly, ALE faces; or nothing moving: a
/// vortex convected through a fixed mesh), or over the step meshes and operators of a premeshed
/// case (solve_premeshed: canards dithering, an airfoil pitching through a fixed mesh). Per
/// physical step n -> n+1 (dt = time.dt_nd):
/// 0. premeshed, when step n+1 has another mesh than step n: its mesh and the operator
///    I_n^{n+1} (read in the background while step n solved), Q^n and Q^{n-1} carried onto it
///    (solver/unsteady/remapped_states.hpp: totals kept to round-off), its flow levels built;
/// 1. the motion at t_{n+1}: the freestream turned into the body axes, every level's swept
///    face volumes (solver/motion/face_motion.hpp), the walls' normal speeds;
/// 2. the states of the earlier time levels turned into the body axes of t_{n+1} (the unknowns
///    are inertial-frame momenta held in body-frame components, so a uniform flow stays
///    uniform to round-off however the domain turns) and the BDF source built from them
///    (solver/unsteady/bdf.hpp; BDF2 from the second step on, variable-step);
/// 3. FAS multigrid cycles in pseudo time from Q^n (time.predictor = "linear": from
///    2 Q^n - Q^{n-1} where that is a physical state; not after a remap) until the
///    density residual of R*(Q) fell time.inner_residual_drop orders below the step's first
///    cycle, reached 1e-12 (round-off), the loads settled (time.inner_loads_window: every
///    total coefficient within time.inner_loads_tolerance over the step's last cycles), or
///    time.inner_cycles cycles ran;
/// 4. the loads of Q^{n+1} in the reporting frame (non-rolling body axes; a pitching body's
///    own axes), one row of forces.csv; the step's inner cycles, orders and wall time in
///    steps.csv; every inner cycle's residual in history.csv; snapshots and restarts every
///    output.vtk_every / output.restart_every steps.
/// 5. periodicity (motion periodic over a whole number P of steps): once every total
///    coefficient of the last P steps repeats the P before within time.periodic_tolerance,
///    averages.csv gets the period's mean coefficients (rewritten each step from then on), and
///    time.stop_when_periodic ends the run there.
/// With a free roll (`[motion.roll] free = true`) the roll angle and rate are state: step 1 takes
/// the motion predicted from the roll's levels n and n-1, step 4 corrects them with the loads
/// reached (solver/unsteady/free_roll_coupling.hpp).
/// A restart holds Q^n, Q^{n-1}, a free roll's levels and the tables, so a resumed run
/// reproduces the uninterrupted one bit for bit at the same thread count. A NaN or Inf stops the
/// run with NumericalFailure naming the step and the cell, after the last finished step was written
/// as the restart.

#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "solver/physics/gas.hpp"
#include "solver/unsteady/premeshed_plan.hpp"

#include <array>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cartwheel {

template <int Dim> struct UnsteadyOptions {
    /// Where forces.csv, steps.csv, history.csv, restart.cwr and the VTK files go; empty:
    /// write nothing (tests).
    std::filesystem::path output_folder;
    /// A dual-time restart resumes its run; a steady restart of the step-0 mesh starts the run
    /// at t = 0 from its state (the usual start: the converged steady flow).
    std::optional<std::filesystem::path> restart_from;
    std::uint64_t mesh_id = 0;   ///< content id of the mesh (binds restarts to it)
    std::int64_t max_steps = -1; ///< overrides time.steps when >= 0
    int multigrid_levels = -1;   ///< overrides solver.multigrid_levels when >= 0
    /// The state at t = 0 of the control volume of centroid x, inertial frame; empty: the
    /// freestream (tests start vortices with it).
    std::function<Conserved<Dim>(const Vec<Dim>&)> initial_state;
    /// Asked before each step; true ends the run there with the restart and tables written.
    std::function<bool()> stop_requested;
};

/// What one remap did (premeshed runs).
struct RemapReport {
    std::int64_t step = 0;        ///< the step whose mesh the state was carried onto
    double relative_defect = 0.0; ///< largest |change of a total| / sum V |Q| over variables
    double largest_density_ratio = 1.0;
    double smallest_density_ratio = 1.0;
    std::size_t non_physical = 0;  ///< control volumes non-physical after the operator
    std::size_t redistributed = 0; ///< neighbourhoods mixed (remapped_states.hpp)
    double seconds = 0.0;          ///< waiting for the read, remap and set-up of the new levels
};

/// One physical step.
struct StepReport {
    std::int64_t step = 0;      ///< the step reached (1 = the first)
    double time_nd = 0.0;       ///< its time, t V_inf / L_ref
    int inner_cycles = 0;       ///< multigrid cycles in pseudo time
    double orders = 0.0;        ///< log10 of the step's first over its last density residual
    bool converged = false;     ///< reached the drop or the round-off floor, or settled loads
    bool loads_settled = false; ///< ended by time.inner_loads_window
    double seconds = 0.0;       ///< wall time of the step
    /// A free roll (motion.roll.free): the angle and the rate reached (corrected, carried on),
    /// the rate the step's flow was solved with (predicted), both Hz, and the step's C_l about
    /// the roll axis (positive in the roll sense); 0 otherwise.
    double roll_deg = 0.0;
    double roll_rate_hz = 0.0;
    double predicted_roll_rate_hz = 0.0;
    double axis_rolling_moment = 0.0;
};

/// The periodicity of a run's loads.
struct PeriodicReport {
    std::int64_t period_steps = 0; ///< 0: the motion has no period of whole steps
    bool periodic = false;         ///< the last period repeated the one before
    std::int64_t periodic_at = 0;  ///< the first step where it did
    double largest_change = 0.0;   ///< between the last two periods (last step checked)
    std::vector<double> averages;  ///< over the last period, total coefficients
};

struct UnsteadyReport {
    std::int64_t steps = 0;               ///< steps done in all (a resumed run counts earlier ones)
    std::vector<StepReport> step_reports; ///< this run's
    std::vector<std::string> coefficient_names;
    std::vector<std::vector<double>>
        coefficients;                ///< per step of this run: totals, reporting frame
    std::vector<RemapReport> remaps; ///< premeshed: per mesh change
    PeriodicReport periodicity;
    bool interrupted = false;
    double seconds = 0.0;
};

/// Runs the dual-time solve of `c` on `mesh` (see the file comment). `final_state`, if given,
/// receives the state after the last step per fine control volume, momentum in the inertial
/// frame.
template <int Dim>
UnsteadyReport solve_unsteady(const Case& c, const CartesianMesh<Dim>& mesh,
                              const UnsteadyOptions<Dim>& options,
                              std::vector<Conserved<Dim>>* final_state = nullptr);

/// The dual-time solve of a premeshed case over the plan's meshes and operators. Throws
/// InputError if the plan is not of this case, its step times disagree with the case's time
/// step, a mesh is not the plan's (case, dimension) or an operator is missing, truncated or
/// maps other meshes (the restart of the last finished step is kept).
template <int Dim>
UnsteadyReport solve_premeshed(const Case& c, const PremeshedPlan& plan,
                               const UnsteadyOptions<Dim>& options,
                               std::vector<Conserved<Dim>>* final_state = nullptr);

} // namespace cartwheel
