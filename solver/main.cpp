// solver CASE.toml --mesh MESH: steady and dual-time unsteady Euler solutions on cut-cell
// meshes. Thin shell over the solver library.
#include "common/cli/program.hpp"
#include "common/cli/stop_signals.hpp"
#include "common/core/error.hpp"
#include "solver/solver_inputs.hpp"
#include "solver/steady/sequential_static.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/unsteady/premeshed_plan.hpp"
#include "solver/unsteady/unsteady_solver.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

namespace {

using namespace cartwheel;

/// True if a component moves relative to the mesh: such a case is solved over its premeshed
/// step meshes and operators, not on one mesh.
bool premeshed(const Case& c) {
    const MotionSettings& m = c.motion;
    return (m.canards && m.canards->mode != CanardSettings::Mode::fixed) ||
           (m.pitching && m.pitching->treatment == PitchingSettings::Treatment::relative);
}

/// Ends an unsteady run: the files written, and the exit status (128 + signal if stopped).
int finish_unsteady(const UnsteadyReport& report, const std::filesystem::path& folder) {
    spdlog::info("wrote forces.csv, steps.csv, history.csv and restart.cwr in {}", folder.string());
    if (report.interrupted) {
        spdlog::warn("interrupted by {} after step {}; to go on: --restart {}",
                     StopSignals::signal_name(), report.steps, (folder / "restart.cwr").string());
        return 128 + StopSignals::signal_number();
    }
    return exit_ok;
}

int run_premeshed(const std::string& case_file, const std::string& plan_file,
                  const std::string& output_dir, const std::string& restart_file,
                  int multigrid_levels, std::int64_t steps) {
    const Case c = load_case(case_file);
    if (c.time.mode != TimeSettings::Mode::unsteady)
        throw InputError(case_file + ": --plan is for unsteady cases (a steady run takes --mesh)");
    const PremeshedPlan plan = read_premeshed_plan(plan_file);
    auto run = [&]<int Dim>() {
        UnsteadyOptions<Dim> options;
        options.output_folder =
            output_dir.empty() ? c.output.folder : std::filesystem::path(output_dir);
        if (!restart_file.empty()) options.restart_from = restart_file;
        options.multigrid_levels = multigrid_levels;
        options.max_steps = steps;
        options.stop_requested = [] { return StopSignals::requested(); };
        return finish_unsteady(solve_premeshed<Dim>(c, plan, options), options.output_folder);
    };
    return c.info.dimension == 3 ? run.template operator()<3>() : run.template operator()<2>();
}

template <int Dim>
int run_unsteady_on(SolverInputs& inputs, CartesianMesh<Dim>&& mesh, const std::string& output_dir,
                    const std::string& restart_file, int multigrid_levels, std::int64_t steps) {
    UnsteadyOptions<Dim> options;
    options.max_steps = steps;
    options.output_folder =
        output_dir.empty() ? inputs.c.output.folder : std::filesystem::path(output_dir);
    if (!restart_file.empty()) options.restart_from = restart_file;
    options.multigrid_levels = multigrid_levels;
    options.mesh_id = inputs.mesh_id;
    options.stop_requested = [] { return StopSignals::requested(); };
    return finish_unsteady(solve_unsteady<Dim>(inputs.c, mesh, options), options.output_folder);
}

int run_unsteady(SolverInputs& inputs, const std::string& output_dir,
                 const std::string& restart_file, int multigrid_levels, std::int64_t steps,
                 const CLI::App& app) {
    if (app.count("--cycles") > 0 || app.count("--refine-marks") > 0)
        throw InputError("--cycles and --refine-marks are for steady runs; an unsteady run "
                         "takes time.inner_cycles per step");
    if (premeshed(inputs.c))
        throw InputError(inputs.c.info.file.string() +
                         ": its components move relative to the mesh, so it runs over its step "
                         "meshes and operators: give --plan out/steps.mk (make -C the case folder "
                         "builds them) instead of --mesh");
    return inputs.mesh3 ? run_unsteady_on<3>(inputs, std::move(*inputs.mesh3), output_dir,
                                             restart_file, multigrid_levels, steps)
                        : run_unsteady_on<2>(inputs, std::move(*inputs.mesh2), output_dir,
                                             restart_file, multigrid_levels, steps);
}

/// Runs the steady solve of `c` on the mesh of `inputs` and logs its end: the loads, the files,
/// and a warning if the residual did not fall as far as asked. The exit status (128 + signal if
/// stopped).
int run_steady(const Case& c, SolverInputs& inputs, const SteadyOptions& options) {
    const SteadyReport report = inputs.mesh3
                                    ? solve_steady<3>(c, std::move(*inputs.mesh3), options)
                                    : solve_steady<2>(c, std::move(*inputs.mesh2), options);
    std::vector<std::string> loads;
    for (std::size_t i = 0; i < report.coefficients.size(); ++i)
        loads.push_back(
            fmt::format("{} {:.5f}", report.coefficient_names[i], report.coefficients[i]));
    spdlog::info("loads: {}", fmt::join(loads, ", "));
    spdlog::info("wrote forces.csv, history.csv and restart.cwr in {}",
                 options.output_folder.string());
    if (report.interrupted) {
        spdlog::warn("interrupted by {} after cycle {}; to go on: --restart {}",
                     StopSignals::signal_name(), report.cycles,
                     (options.output_folder / "restart.cwr").string());
        return 128 + StopSignals::signal_number();
    }
    if (report.density_residual.empty())
        // Evaluated at the restart's state, after the last cycle's coarse-grid correction,
        // where a run's history monitors the residual before it: the two differ (RM-1 pass
        // 4 of the adaptation: 5.80 orders here, 6.02 in the run's last row).
        spdlog::info("no cycle run: the loads and files are those of the restart's state, "
                     "after its {} cycles, its residual (evaluated at that state) {:.2f} "
                     "orders down",
                     report.cycles, report.orders);
    else if (!report.converged && !report.loads_settled)
        spdlog::warn("the residual fell {:.2f} orders, not the {} asked for, in {} cycles",
                     report.orders, c.time.residual_drop, report.cycles);
    return exit_ok;
}

/// The inputs of a sequential-static solve at step `step`: with a plan, the step's own mesh;
/// else `mesh_file`, refused for a case whose components move relative to the mesh (one mesh
/// cannot hold them where every step has them).
SolverInputs static_step_inputs(const std::string& case_file, const std::string& mesh_file,
                                const std::string& plan_file, std::int64_t step) {
    if (plan_file.empty()) {
        SolverInputs inputs = validate_solver_inputs(case_file, mesh_file);
        if (premeshed(inputs.c))
            throw InputError(inputs.c.info.file.string() +
                             ": its components move relative to the mesh, so the static solve "
                             "at a step needs that step's mesh: give --plan out/steps.mk instead "
                             "of --mesh");
        return inputs;
    }
    const PremeshedPlan plan = read_premeshed_plan(plan_file);
    const std::filesystem::path mesh = plan.mesh_path(plan.mesh_of(step));
    spdlog::info("static step {}: mesh {} of the plan", step, mesh.string());
    return validate_solver_inputs(case_file, mesh);
}

} // namespace

int main(int argc, char** argv) {
    using namespace cartwheel;
    // Ctrl-C or SIGTERM ends a steady run after its current cycle, with its files written.
    const StopSignals stop_signals;
    CLI::App app{"solver: inviscid Euler solution of a case on its cut-cell mesh(es): steady "
                 "(multigrid Runge-Kutta) or unsteady (dual time, BDF1/BDF2, ALE rigid motion, "
                 "premeshed relative motion); writes forces.csv, a convergence history, VTK "
                 "snapshots and restart files into the case's output folder.",
                 "solver"};
    CommonOptions common;
    std::string case_file, mesh_file, restart_file, output_dir;
    app.add_option("case", case_file, "Case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    std::string plan_file;
    // Exactly one of --mesh and --plan (a usage error otherwise).
    auto* source = app.add_option_group("mesh", "The mesh, or the step plan of a premeshed case");
    source->require_option(1);
    source
        ->add_option("--mesh", mesh_file,
                     "Mesh file written by mesher (steady runs, and unsteady runs whose "
                     "components do not move relative to the mesh)")
        ->check(CLI::ExistingFile);
    source
        ->add_option("--plan", plan_file,
                     "Step plan of a premeshed case (out/steps.mk of `mesher plan`): the run "
                     "streams the step meshes and operators beside it")
        ->check(CLI::ExistingFile);
    std::int64_t static_step = -1;
    app.add_option("--static-step", static_step,
                   "Sequential-static solve of an unsteady case at this step: the airframe held "
                   "where the run has it at t = step dt (roll, canards, pitch), solved steady by "
                   "the case's [time.static] rules; loads reported as the dynamic run's "
                   "(with --plan: the step's own mesh)")
        ->check(CLI::NonNegativeNumber);
    std::string vtk = "case";
    app.add_option("--vtk", vtk,
                   "VTK snapshots to write: case (as output.vtk_volume and vtk_surface say), "
                   "all, surface or none")
        ->check(CLI::IsMember({"case", "all", "surface", "none"}));
    app.add_option("--restart", restart_file, "Resume from this restart file")
        ->check(CLI::ExistingFile);
    app.add_option("-o,--output", output_dir, "Output folder (default: the case's output.folder)");
    int cycles = -1;
    app.add_option("--cycles", cycles,
                   "Cycle cap of a steady run (default: the case's time.cycles)")
        ->check(CLI::NonNegativeNumber);
    std::int64_t steps = -1;
    app.add_option("--steps", steps,
                   "Physical steps of an unsteady run, counted from t = 0 (default: the case's "
                   "time.steps)")
        ->check(CLI::NonNegativeNumber);
    int multigrid_levels = -1;
    app.add_option("--multigrid-levels", multigrid_levels,
                   "Multigrid levels to use, the fine one included (1: single grid; default: the "
                   "case's solver.multigrid_levels)")
        ->check(CLI::PositiveNumber);
    RefineMarkSettings marks;
    std::string marks_file;
    std::vector<double> marks_box;
    app.add_option("--refine-marks", marks_file,
                   "Also write refinement marks of the final state for `mesher --refine-marks`: "
                   "the leaves whose undivided vorticity |curl u| h / |u_inf| exceeds "
                   "--mark-threshold, away from walls");
    app.add_option("--mark-threshold", marks.threshold,
                   "Undivided vorticity above which a leaf is marked (default 0.1)")
        ->check(CLI::PositiveNumber);
    app.add_option("--mark-max-level", marks.max_level,
                   "Mark only leaves of a lower level (default: any)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--mark-wall-layers", marks.wall_layers,
                   "Leave unmarked the cells with walls and this many layers of face neighbours "
                   "about them (default 2)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--mark-box", marks_box,
                   "Mark only leaves whose centre lies in this box: x y z of the lower corner, "
                   "then of the upper (2D: x y, x y)")
        ->expected(4, 6);
    app.add_flag("--mark-vortex-cores", marks.rotation_dominated_only,
                 "Mark only leaves where rotation dominates strain (Q criterion > 0): vortex "
                 "cores, not captured shocks");
    add_common_options(app, common);
    return run_program("solver", app, argc, argv, common, [&]() -> int {
        if (vtk != "case" && static_step < 0 &&
            (!plan_file.empty() || load_case(case_file).time.mode == TimeSettings::Mode::unsteady))
            throw InputError("--vtk is for steady and static-step runs (an unsteady run writes "
                             "the case's output.vtk_every snapshots)");
        if (!plan_file.empty() && static_step < 0)
            return run_premeshed(case_file, plan_file, output_dir, restart_file, multigrid_levels,
                                 steps);
        SolverInputs inputs = static_step >= 0
                                  ? static_step_inputs(case_file, mesh_file, plan_file, static_step)
                                  : validate_solver_inputs(case_file, mesh_file);
        spdlog::info("inputs valid: case '{}' ({}D), mesh {}", inputs.c.info.name,
                     inputs.c.info.dimension, inputs.mesh_file.string());
        std::optional<StaticPoint> point;
        if (static_step >= 0) {
            if (app.count("--steps") > 0)
                throw InputError("--steps is for unsteady runs; a static-step run takes --cycles");
            const std::vector<Component>& components =
                inputs.mesh3 ? inputs.mesh3->components : inputs.mesh2->components;
            point = inputs.mesh3 ? static_point_of<3>(inputs.c, components, static_step)
                                 : static_point_of<2>(inputs.c, components, static_step);
            const Freestream& f = point->steady.freestream;
            spdlog::info("static step {}: phi {:.6g} deg, delta {:.6g} deg, incidence {:.6g} deg; "
                         "the freestream in the mesh axes at alpha {:.6g}, beta {:.6g} deg",
                         static_step, point->held.phi_deg, point->held.delta_deg,
                         point->held.incidence_deg, f.alpha_deg, f.beta_deg);
        } else if (inputs.c.time.mode == TimeSettings::Mode::unsteady) {
            return run_unsteady(inputs, output_dir, restart_file, multigrid_levels, steps, app);
        }
        if (app.count("--steps") > 0)
            throw InputError("--steps is for unsteady runs; a steady run takes --cycles");
        Case& c = point ? point->steady : inputs.c;
        if (vtk != "case") {
            c.output.vtk_volume = vtk == "all";
            c.output.vtk_surface = vtk != "none";
        }
        SteadyOptions options;
        if (point) options.held = point->held;
        // A static step's files default to their own folder, beside (not over) the dynamic
        // run's.
        options.output_folder =
            !output_dir.empty() ? std::filesystem::path(output_dir)
            : point ? c.output.folder / "static" / fmt::format("step_{:04d}", static_step)
                    : c.output.folder;
        if (!restart_file.empty()) options.restart_from = restart_file;
        options.max_cycles = cycles;
        options.multigrid_levels = multigrid_levels;
        options.mesh_id = inputs.mesh_id;
        options.stop_requested = [] { return StopSignals::requested(); };
        if (!marks_file.empty()) {
            marks.output = marks_file;
            const int dim = c.info.dimension;
            if (!marks_box.empty()) {
                if (marks_box.size() != static_cast<std::size_t>(2 * dim))
                    throw InputError(fmt::format("--mark-box takes {} numbers in {}D, not {}",
                                                 2 * dim, dim, marks_box.size()));
                std::array<Vec3, 2> box{Vec3::Zero(), Vec3::Zero()};
                for (int a = 0; a < dim; ++a) {
                    box[0][a] = marks_box[static_cast<std::size_t>(a)];
                    box[1][a] = marks_box[static_cast<std::size_t>(dim + a)];
                    if (!(box[0][a] <= box[1][a]))
                        throw InputError(fmt::format(
                            "--mark-box: the lower corner's coordinate {} exceeds the upper's", a));
                }
                marks.box = box;
            }
            // Where the marks go must exist before the solve, not after it.
            if (marks.output.has_parent_path())
                std::filesystem::create_directories(marks.output.parent_path());
            options.refine_marks = marks;
        } else if (!marks_box.empty() || app.count("--mark-wall-layers") > 0 ||
                   app.count("--mark-threshold") > 0 || marks.max_level >= 0 ||
                   marks.rotation_dominated_only) {
            throw InputError("the --mark-* options need --refine-marks FILE");
        }
        return run_steady(c, inputs, options);
    });
}
