#include "remap/remap_command.hpp"

#include "remap/operator/remap_operator.hpp"
#include "remap/remap_inputs.hpp"

#include <spdlog/spdlog.h>

namespace cartwheel {

namespace {

template <int Dim>
RemapSummary remap_pair(const std::filesystem::path& from, const std::filesystem::path& to,
                        const std::filesystem::path& output, const RemapOptions& options) {
    const MeshPair<Dim> meshes = read_mesh_pair<Dim>(from, to);
    RemapBuild build = build_remap_operator(meshes.from, meshes.to, options);
    build.op.from_id = meshes.ids.from_id;
    build.op.to_id = meshes.ids.to_id;
    log_remap_summary(build.summary);
    write_remap_operator(output, build.op);
    spdlog::info("wrote {}", output.string());
    return build.summary;
}

} // namespace

RemapSummary run_remap(const std::filesystem::path& from, const std::filesystem::path& to,
                       const std::filesystem::path& output, const RemapOptions& options) {
    const RemapInputs inputs = read_remap_inputs(from, to);
    return inputs.dimension == 3 ? remap_pair<3>(from, to, output, options)
                                 : remap_pair<2>(from, to, output, options);
}

} // namespace cartwheel
