#pragma once
/// \file
/// VTK XML output helpers for ParaView (compressed binary .vtp), written atomically.
/// No VTK type appears here: callers hand plain arrays.

#include "common/geometry/surface.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

/// A per-facet (cell) data array: `components` values per facet, facet-major.
struct FacetField {
    std::string name;
    int components = 1;
    std::vector<double> values;
};

/// Writes `surface` as a .vtp: triangles (3D) or line segments (2D, z = 0), with cell arrays
/// "component" (index), "component_tag" (the file's tag) and any `fields`. Component names go
/// into the field data array "component_names". Throws InputError if the file cannot be
/// written; never leaves a partial file.
template <int Dim> void write_surface_vtp(const std::filesystem::path& path,
                                          const Surface<Dim>& surface,
                                          const std::vector<FacetField>& fields = {});

} // namespace cartwheel
