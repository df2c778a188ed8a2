#pragma once
/// \file
/// Validation of the solver's inputs: the case and the mesh it is to run on.
/// (The flow solver itself comes with the steady-solver work.)

#include "common/casefile/case.hpp"

#include <filesystem>
#include <optional>

namespace cartwheel {

struct SolverInputs {
    Case c;
    std::filesystem::path mesh;
};

/// Loads the case (every key checked) and reads the mesh (a cartwheel mesh of the case's
/// dimension, checksums verified, structure checked); a mesh of another case is refused. Throws
/// InputError with a one-line reason.
SolverInputs validate_solver_inputs(const std::filesystem::path& case_file,
                                    const std::filesystem::path& mesh_file);

} // namespace cartwheel
