#pragma once
/// \file
/// Validation of the solver's inputs: the case and the mesh it is to run on.

#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>

namespace cartwheel {

struct SolverInputs {
    Case c;
    std::filesystem::path mesh_file;
    std::uint64_t mesh_id = 0;             ///< content id of the mesh file
    std::optional<CartesianMesh<3>> mesh3; ///< the mesh of a 3D case
    std::optional<CartesianMesh<2>> mesh2; ///< the mesh of a 2D case
};

/// Loads the case (every key checked) and reads the mesh (a cartwheel mesh of the case's
/// dimension, checksums verified, structure checked); a mesh of another case is refused. Throws
/// InputError with a one-line reason.
SolverInputs validate_solver_inputs(const std::filesystem::path& case_file,
                                    const std::filesystem::path& mesh_file);

} // namespace cartwheel
