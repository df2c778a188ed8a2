#pragma once
/// \file
/// Validation of remap's inputs: the two step meshes an operator I_n^{n+1} maps between.
/// (The operator builder itself comes with the premeshed-motion work.)

#include <cstdint>
#include <filesystem>

namespace cartwheel {

struct RemapInputs {
    int dimension = 0;
    std::uint64_t from_id = 0; ///< content id of mesh n
    std::uint64_t to_id = 0;   ///< content id of mesh n+1
};

/// Reads both files as cartwheel meshes (magic, version, kind, checksums of every section,
/// structural invariants) and checks they have the same dimension. Throws InputError with a
/// one-line reason.
RemapInputs validate_remap_inputs(const std::filesystem::path& from,
                                  const std::filesystem::path& to);

} // namespace cartwheel
