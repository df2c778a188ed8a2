#include "remap/remap_inputs.hpp"

#include "common/core/error.hpp"
#include "common/io/container.hpp"

#include <fmt/format.h>

namespace cartwheel {

RemapInputs validate_remap_inputs(const std::filesystem::path& from,
                                  const std::filesystem::path& to) {
    const ContainerReader a(from, ContainerKind::mesh);
    const ContainerReader b(to, ContainerKind::mesh);
    a.verify_all();
    b.verify_all();
    if (a.dimension() != b.dimension())
        throw InputError(fmt::format("{} is {}D but {} is {}D", from.string(), a.dimension(),
                                     to.string(), b.dimension()));
    return {a.dimension(), a.content_id(), b.content_id()};
}

} // namespace cartwheel
