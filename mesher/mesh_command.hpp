#pragma once
/// \file
/// `mesher CASE.toml [--step N] -o MESH [--vtk CELLS.vtu]`: the case's cut-cell mesh at a
/// step, written atomically, with a summary; optionally the cells for ParaView (.vtu: cut
/// flag, volume fraction, level, component, region) and the wetted surface beside it (.vtp).

#include <cstdint>
#include <filesystem>
#include <optional>

namespace cartwheel {

struct MeshRequest {
    std::filesystem::path case_file;
    std::int64_t step = 0;
    std::filesystem::path output;
    std::optional<std::filesystem::path> vtk; ///< cells; the surface goes to <stem>_surface.vtp
    int multigrid_levels = 6;
};

void run_mesh(const MeshRequest& request);

} // namespace cartwheel
