#include "solver/solver_inputs.hpp"

#include "common/core/error.hpp"
#include "common/mesh/cartesian_mesh.hpp"

#include <fmt/format.h>

namespace cartwheel {

SolverInputs validate_solver_inputs(const std::filesystem::path& case_file,
                                    const std::filesystem::path& mesh_file) {
    SolverInputs inputs{load_case(case_file), mesh_file};
    const std::string mesh_case = inputs.c.info.dimension == 3 ? read_mesh<3>(mesh_file).case_name
                                                               : read_mesh<2>(mesh_file).case_name;
    if (!mesh_case.empty() && mesh_case != inputs.c.info.name)
        throw InputError(fmt::format("{}: is a mesh of case '{}', not of '{}' ({})",
                                     mesh_file.string(), mesh_case, inputs.c.info.name,
                                     case_file.string()));
    return inputs;
}

} // namespace cartwheel
