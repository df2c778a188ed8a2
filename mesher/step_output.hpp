#pragma once
/// \file
/// How the mesher stores a step's mesh: whole (container kind mesh), or, given a base mesh
/// (`mesher CASE.toml --step N --base BASE.cwm -o MESH`), as its difference from the base
/// (container kind mesh_difference, common/mesh/mesh_difference.hpp), which holds only the rows
/// near the moving components. Readers take either through read_step_mesh. The case pipeline
/// (cases/pipeline.mk, DIFFERENCES=yes) passes the plan's base: the mesh serving the most steps.

#include "common/mesh/cartesian_mesh.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>

namespace cartwheel {

/// What write_step_output wrote.
struct StepOutputSummary {
    std::uintmax_t bytes = 0;     ///< size of the file
    std::uint64_t content_id = 0; ///< of the full step mesh, however it is stored
    bool difference = false;      ///< stored as a difference from a base
    std::size_t literal_rows = 0; ///< rows the difference stores itself (difference only)
};

/// Writes the mesh of one step to `path`, atomically: whole, or as its difference from the
/// full mesh in file `base` (same dimension). Throws InputError naming the base if it cannot be
/// read, is of another dimension, or is itself a difference.
template <int Dim>
StepOutputSummary write_step_output(const std::filesystem::path& path,
                                    const CartesianMesh<Dim>& mesh,
                                    const std::optional<std::filesystem::path>& base);

} // namespace cartwheel
