#pragma once
/// \file
/// remap's inputs: the two step meshes an operator I_n^{n+1} maps between, read and checked.

#include "common/mesh/cartesian_mesh.hpp"

#include <cstdint>
#include <filesystem>

namespace cartwheel {

struct RemapInputs {
    int dimension = 0;
    std::uint64_t from_id = 0; ///< content id of mesh n
    std::uint64_t to_id = 0;   ///< content id of mesh n+1
};

/// Opens both files as cartwheel meshes (magic, version, kind, header checksums) and checks
/// they have the same dimension. Throws InputError with a one-line reason.
RemapInputs read_remap_inputs(const std::filesystem::path& from, const std::filesystem::path& to);

/// The two meshes, read in full (checksums of every section, structural invariants), and
/// their content ids.
template <int Dim> struct MeshPair {
    CartesianMesh<Dim> from;
    CartesianMesh<Dim> to;
    RemapInputs ids;
};

/// Reads both meshes (Dim from read_remap_inputs) and checks they share root box and root
/// cells. Throws InputError with a one-line reason naming the files.
template <int Dim>
MeshPair<Dim> read_mesh_pair(const std::filesystem::path& from, const std::filesystem::path& to);

} // namespace cartwheel
