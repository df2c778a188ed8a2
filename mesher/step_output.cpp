#include "mesher/step_output.hpp"

#include "common/core/error.hpp"
#include "common/mesh/mesh_difference.hpp"

#include <fmt/format.h>

namespace cartwheel {

template <int Dim>
StepOutputSummary write_step_output(const std::filesystem::path& path,
                                    const CartesianMesh<Dim>& mesh,
                                    const std::optional<std::filesystem::path>& base) {
    StepOutputSummary out;
    if (!base) {
        out.content_id = write_mesh(path, mesh);
    } else {
        if (step_mesh_dimension(*base) != Dim)
            throw InputError(fmt::format("{}: --base: not a {}D mesh", base->string(), Dim));
        if (is_mesh_difference(*base))
            throw InputError(fmt::format("{}: --base: a mesh difference cannot be a base (give "
                                         "a full mesh)",
                                         base->string()));
        const StepMesh<Dim> base_mesh = read_step_mesh<Dim>(*base);
        const MeshDifference<Dim> difference = make_difference(base_mesh.mesh, mesh);
        out.content_id = write_mesh_difference(path, difference, *base, base_mesh.content_id);
        out.difference = true;
        out.literal_rows = difference.literal_rows();
    }
    out.bytes = std::filesystem::file_size(path);
    return out;
}

template StepOutputSummary write_step_output(const std::filesystem::path&, const CartesianMesh<2>&,
                                             const std::optional<std::filesystem::path>&);
template StepOutputSummary write_step_output(const std::filesystem::path&, const CartesianMesh<3>&,
                                             const std::optional<std::filesystem::path>&);

} // namespace cartwheel
