#pragma once
/// \file
/// The remap command: two step meshes in, the operator file out (what `remap` runs).

#include "remap/weights/build_operator.hpp"

#include <filesystem>

namespace cartwheel {

/// Reads mesh n and mesh n+1, builds I_n^{n+1} with `options`, writes it atomically to
/// `output` (with the content ids of both meshes) and logs the summary. Throws InputError
/// (one line) for bad inputs; nothing is written then.
RemapSummary run_remap(const std::filesystem::path& from, const std::filesystem::path& to,
                       const std::filesystem::path& output, const RemapOptions& options);

} // namespace cartwheel
