#pragma once
/// \file
/// One multigrid level of the mesh as the solver uses it: control volumes, interior faces,
/// domain-boundary faces and wall pieces, all with area *vectors*, so the fine level (faces
/// normal to an axis) and the agglomerated coarse levels (faces of any orientation) are the
/// same type. Built from the mesher's CartesianMesh (common/mesh/cartesian_mesh.hpp) by
/// make_flow_levels (flow_levels.hpp).
///
/// Conventions:
/// - interior face f joins cells face_cells[f] = {owner, neighbour}; face_area[f] is the area
///   vector, pointing from the owner into the neighbour; its norm is the fluid aperture.
/// - boundary face b belongs to cell boundary_cell[b] on domain-box side boundary_side[b]
///   (2 axis + side, side 0 the lower box face); its area vector points out of the domain.
/// - wall piece w lies in cell wall_cell[w]; wall_area[w] points out of the fluid, into the
///   body; wall_component[w] indexes the mesh's components.
/// - For every cell, the outward area vectors of its interior faces, boundary faces and walls
///   sum to zero (to round-off).
/// - parent[i] is the cell of the next coarser level that contains cell i (empty on the
///   coarsest level).
/// - On the fine level a cell is a control volume: one mesh cell, or several when small cut
///   cells are merged into a neighbour (control_volume maps mesh cells to them).
/// - Every face, boundary face and wall piece also stores its area moment about the origin,
///   M = integral of x cross n dS = c x A for a flat piece (c its centroid), summed over the
///   pieces a merged or coarse face gathers: a rigid rotation with angular velocity omega about
///   a point p moves such a face with the swept volume rate s |A| = omega . (M - p x A),
///   exactly, on every level (solver/motion/face_motion.hpp). In 2D the moment is the scalar
///   z component (x A_y - y A_x), in 3D a vector.
/// Lengths in geometry units; volumes are areas in 2D.

#include "common/core/vec.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace cartwheel {

/// The area moment of a face (see the file comment): a 1-vector (z) in 2D, a 3-vector in 3D.
template <int Dim> using AreaMoment = Eigen::Matrix<double, Dim == 3 ? 3 : 1, 1>;

/// c x A: the area moment about the origin of a flat piece of centroid c and area vector A.
template <int Dim> AreaMoment<Dim> area_moment(const Vec<Dim>& centroid, const Vec<Dim>& area) {
    if constexpr (Dim == 3) {
        return centroid.cross(area);
    } else {
        AreaMoment<2> m;
        m[0] = centroid.x() * area.y() - centroid.y() * area.x();
        return m;
    }
}

template <int Dim> struct FlowLevel {
    // Cells.
    std::vector<double> volume;
    std::vector<Vec<Dim>> centroid;
    std::vector<std::uint8_t> refinement_level; ///< octree level (fine level; coarse: finest child)

    // Interior faces.
    std::vector<std::array<std::int32_t, 2>> face_cells;
    std::vector<Vec<Dim>> face_area;
    std::vector<Vec<Dim>> face_centroid;
    std::vector<AreaMoment<Dim>> face_moment;

    // Domain-box faces.
    std::vector<std::int32_t> boundary_cell;
    std::vector<std::uint8_t> boundary_side;
    std::vector<Vec<Dim>> boundary_area;
    std::vector<Vec<Dim>> boundary_centroid;
    std::vector<AreaMoment<Dim>> boundary_moment;

    // Wall pieces.
    std::vector<std::int32_t> wall_cell;
    std::vector<std::int32_t> wall_component;
    std::vector<Vec<Dim>> wall_area;
    std::vector<Vec<Dim>> wall_centroid;
    std::vector<AreaMoment<Dim>> wall_moment;

    /// Cell of the next coarser level containing each cell (empty on the coarsest).
    std::vector<std::int32_t> parent;

    /// Fine level only: per cell of the mesh, the control volume (cell of this level) it is
    /// solved in; empty when they are one and the same (no small-cell merging,
    /// small_cell_merging.hpp).
    std::vector<std::int32_t> control_volume;
    /// The control volume of mesh cell `i`.
    std::size_t control_volume_of(std::size_t i) const {
        return control_volume.empty() ? i : static_cast<std::size_t>(control_volume[i]);
    }

    std::size_t cell_count() const { return volume.size(); }
    std::size_t face_count() const { return face_cells.size(); }
    std::size_t boundary_count() const { return boundary_cell.size(); }
    std::size_t wall_count() const { return wall_cell.size(); }
};

} // namespace cartwheel
