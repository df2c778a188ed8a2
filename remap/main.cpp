// remap MESH_N MESH_N+1 -o OPERATOR: the interpolation operator I_n^{n+1} between two step
// meshes (docs/remap.md). Thin shell over the remap library.
#include "common/cli/program.hpp"
#include "remap/remap_command.hpp"

int main(int argc, char** argv) {
    using namespace cartwheel;
    CLI::App app{"remap: builds the sparse operator I_n^{n+1} that carries a solution from the "
                 "mesh of step n to the mesh of step n+1 (exact volume weights away from moving "
                 "boundaries, V^n/V^{n+1} for cells cut at both steps, conservative treatment "
                 "of swept cells).",
                 "remap"};
    CommonOptions common;
    std::string from, to, output;
    bool paper_swept = false;
    app.add_option("mesh_n", from, "Mesh of step n (cartwheel mesh file)")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("mesh_n1", to, "Mesh of step n+1")->required()->check(CLI::ExistingFile);
    app.add_option("-o,--output", output, "Operator file to write")->required();
    app.add_flag("--paper-swept-cells", paper_swept,
                 "Treat swept cells with the method paper's non-conservative approximation and "
                 "report its conservation defect (default: conservative redistribution)");
    add_common_options(app, common);
    return run_program("remap", app, argc, argv, common, [&]() -> int {
        RemapOptions options;
        options.swept = paper_swept ? SweptCellTreatment::paper : SweptCellTreatment::conservative;
        run_remap(from, to, output, options);
        return exit_ok;
    });
}
