#include "remap/remap_inputs.hpp"

#include "common/core/error.hpp"
#include "common/io/container.hpp"
#include "common/mesh/cartesian_mesh.hpp"

#include <fmt/format.h>

namespace cartwheel {

RemapInputs validate_remap_inputs(const std::filesystem::path& from,
                                  const std::filesystem::path& to) {
    const ContainerReader a(from, ContainerKind::mesh);
    const ContainerReader b(to, ContainerKind::mesh);
    if (a.dimension() != b.dimension())
        throw InputError(fmt::format("{} is {}D but {} is {}D", from.string(), a.dimension(),
                                     to.string(), b.dimension()));
    // Full structural reads: checksums of every section and the mesh invariants.
    for (const auto& path : {from, to}) {
        if (a.dimension() == 3)
            (void)read_mesh<3>(path);
        else
            (void)read_mesh<2>(path);
    }
    return {a.dimension(), a.content_id(), b.content_id()};
}

} // namespace cartwheel
