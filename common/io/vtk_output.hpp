#pragma once
/// \file
/// VTK XML output helpers for ParaView (compressed binary .vtp), written atomically.
/// No VTK type appears here: callers hand plain arrays.

#include "common/geometry/surface.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

/// A rigid placement of points, x -> pivot + R (x - pivot) (R row-major), for drawing a moving
/// body and its mesh where they are in the inertial frame. The default leaves points in place.
struct PointPlacement {
    std::array<double, 9> rotation{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    std::array<double, 3> pivot{0.0, 0.0, 0.0};
    std::array<double, 3> apply(const std::array<double, 3>& x) const {
        const std::array<double, 3> r{x[0] - pivot[0], x[1] - pivot[1], x[2] - pivot[2]};
        std::array<double, 3> y{};
        for (std::size_t i = 0; i < 3; ++i)
            y[i] = pivot[i] + rotation[3 * i] * r[0] + rotation[3 * i + 1] * r[1] +
                   rotation[3 * i + 2] * r[2];
        return y;
    }
};

/// A per-facet (cell) data array: `components` values per facet, facet-major.
struct FacetField {
    std::string name;
    int components = 1;
    std::vector<double> values;
};

/// Writes `surface` as a .vtp: triangles (3D) or line segments (2D, z = 0), with cell arrays
/// "component" (index), "component_tag" (the file's tag) and any `fields`. Component names go
/// into the field data array "component_names". Throws InputError if the file cannot be
/// written; never leaves a partial file. With `placement`, the points are placed by it.
template <int Dim> void write_surface_vtp(const std::filesystem::path& path,
                                          const Surface<Dim>& surface,
                                          const std::vector<FacetField>& fields = {},
                                          const PointPlacement* placement = nullptr);

/// A per-cell data array for write_box_cells_vtu: `components` values per cell, cell-major
/// (a vector field has 3 components, z = 0 in 2D, so ParaView treats it as a vector).
struct CellField {
    std::string name;
    std::vector<double> values; ///< components per cell, cell-major
    int components = 1;
};

/// Writes axis-aligned boxes as a .vtu of voxels (3D) or pixels (2D, z = 0) with cell arrays
/// `fields`. Corners with bit-identical coordinates are shared, so a mesh whose cells share
/// their grid lines exactly comes out as one connected grid. Atomic; throws InputError if
/// the file cannot be written. The field values are lent to VTK for the write, not copied (a
/// million-cell solution carries a hundred megabytes of them), and come back unchanged. With
/// `placement` the corners are placed by it and the cells written as hexahedra (quads in 2D),
/// which, unlike voxels, need not be aligned with the axes.
template <int Dim> void write_box_cells_vtu(const std::filesystem::path& path,
                                            const std::vector<std::array<double, Dim>>& lo,
                                            const std::vector<std::array<double, Dim>>& hi,
                                            std::vector<CellField>& fields,
                                            const PointPlacement* placement = nullptr);

} // namespace cartwheel
