#include "remap/remap_inputs.hpp"

#include "common/core/error.hpp"
#include "common/mesh/mesh_difference.hpp"
#include "remap/weights/matching.hpp"

#include <fmt/format.h>

#include <utility>

namespace cartwheel {

RemapInputs read_remap_inputs(const std::filesystem::path& from, const std::filesystem::path& to) {
    // Either file may be a full mesh or a step stored as its difference from a base.
    const int a = step_mesh_dimension(from);
    const int b = step_mesh_dimension(to);
    if (a != b)
        throw InputError(fmt::format("{} is {}D but {} is {}D", from.string(), a, to.string(), b));
    return {a, read_step_mesh_content_id(from), read_step_mesh_content_id(to)};
}

template <int Dim>
MeshPair<Dim> read_mesh_pair(const std::filesystem::path& from, const std::filesystem::path& to) {
    const RemapInputs ids = read_remap_inputs(from, to);
    MeshPair<Dim> pair;
    {
        StepMeshReader<Dim> reader; // two steps of one base read it once
        pair.from = reader.read(from).mesh;
        pair.to = reader.read(to).mesh;
    }
    pair.ids = ids;
    if (!same_grid(pair.from, pair.to))
        throw InputError(fmt::format("{} and {} are meshes of different domains (root box or "
                                     "root cells differ)",
                                     from.string(), to.string()));
    return pair;
}

template MeshPair<2> read_mesh_pair(const std::filesystem::path&, const std::filesystem::path&);
template MeshPair<3> read_mesh_pair(const std::filesystem::path&, const std::filesystem::path&);

} // namespace cartwheel
