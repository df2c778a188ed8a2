#include "solver/solver_inputs.hpp"

#include "common/core/error.hpp"
#include "common/io/container.hpp"

#include <fmt/format.h>

namespace cartwheel {

SolverInputs validate_solver_inputs(const std::filesystem::path& case_file,
                                    const std::filesystem::path& mesh_file) {
    SolverInputs inputs;
    inputs.c = load_case(case_file);
    inputs.mesh_file = mesh_file;
    std::string mesh_case;
    if (inputs.c.info.dimension == 3) {
        inputs.mesh3 = read_mesh<3>(mesh_file);
        mesh_case = inputs.mesh3->case_name;
    } else {
        inputs.mesh2 = read_mesh<2>(mesh_file);
        mesh_case = inputs.mesh2->case_name;
    }
    if (!mesh_case.empty() && mesh_case != inputs.c.info.name)
        throw InputError(fmt::format("{}: is a mesh of case '{}', not of '{}' ({})",
                                     mesh_file.string(), mesh_case, inputs.c.info.name,
                                     case_file.string()));
    inputs.mesh_id = ContainerReader(mesh_file, ContainerKind::mesh).content_id();
    return inputs;
}

} // namespace cartwheel
