#include "solver/solver_inputs.hpp"

#include "common/core/error.hpp"
#include "common/mesh/mesh_difference.hpp"

#include <fmt/format.h>

#include <utility>

namespace cartwheel {

SolverInputs validate_solver_inputs(const std::filesystem::path& case_file,
                                    const std::filesystem::path& mesh_file) {
    SolverInputs inputs;
    inputs.c = load_case(case_file);
    inputs.mesh_file = mesh_file;
    std::string mesh_case;
    // A full mesh, or a step stored as its difference from a base (assembled here); the id is
    // the full mesh's either way.
    if (inputs.c.info.dimension == 3) {
        StepMesh<3> step = read_step_mesh<3>(mesh_file);
        inputs.mesh3 = std::move(step.mesh);
        inputs.mesh_id = step.content_id;
        mesh_case = inputs.mesh3->case_name;
    } else {
        StepMesh<2> step = read_step_mesh<2>(mesh_file);
        inputs.mesh2 = std::move(step.mesh);
        inputs.mesh_id = step.content_id;
        mesh_case = inputs.mesh2->case_name;
    }
    if (!mesh_case.empty() && mesh_case != inputs.c.info.name)
        throw InputError(fmt::format("{}: is a mesh of case '{}', not of '{}' ({})",
                                     mesh_file.string(), mesh_case, inputs.c.info.name,
                                     case_file.string()));
    return inputs;
}

} // namespace cartwheel
