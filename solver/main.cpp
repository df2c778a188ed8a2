// solver CASE.toml --mesh MESH: steady and dual-time unsteady Euler solutions on cut-cell
// meshes. Thin shell over the solver library.
#include "common/cli/program.hpp"
#include "solver/solver_inputs.hpp"

#include <spdlog/spdlog.h>

int main(int argc, char** argv) {
    using namespace cartwheel;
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
    app.add_option("--mesh", mesh_file, "Mesh file written by mesher (step 0 for unsteady runs)")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--restart", restart_file, "Resume from this restart file")
        ->check(CLI::ExistingFile);
    app.add_option("-o,--output", output_dir, "Output folder (default: the case's output.folder)");
    add_common_options(app, common);
    return run_program("solver", app, argc, argv, common, [&]() -> int {
        const SolverInputs inputs = validate_solver_inputs(case_file, mesh_file);
        spdlog::info("inputs valid: case '{}' ({}D), mesh {}", inputs.c.info.name,
                     inputs.c.info.dimension, mesh_file);
        throw NotBuiltYet("the flow solver is not implemented yet; nothing was written");
    });
}
