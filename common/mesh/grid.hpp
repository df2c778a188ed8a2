#pragma once
/// \file
/// The Cartesian grid of the octree: the root box, its root cells, and the geometry of every
/// key (cell boxes, cell sizes, the cell containing a point).
///
/// Conventions (owned here):
/// - Geometry units and the body frame of the case (common/core/vec.hpp). The mesher builds a
///   2D grid from the x and y of the case's [domain] corners and root cells (z is dropped);
///   every later stage from the mesh it reads (grid_of).
/// - Grid lines: the line of integer coordinate i at level L along axis a lies at
///   lo[a] + (i * h0[a]) / 2^L, h0 = (hi - lo) / root_cells, except that the last line is
///   exactly hi[a]. Scaling by a power of two is exact, so a line has the same coordinate at
///   every level and neighbouring boxes share their faces bit for bit: cell_box() is *the*
///   geometry of a key for every stage (cut cells, faces, output).
/// - Cells are closed boxes for geometry; point location is half-open ([lo, hi) per axis,
///   the last cell along an axis also owning hi) so every point of the root box lies in
///   exactly one cell of each level.

#include "common/core/vec.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "common/mesh/cell_key.hpp"

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace cartwheel {

/// An axis-aligned box (closed), geometry units.
template <int Dim> struct Box {
    Vec<Dim> lo;
    Vec<Dim> hi;
};

/// Volume (2D: area) and centre of `box`: an uncut cell's volume and centroid as the mesher
/// stores them (and the mesh differences predict).
template <int Dim> double box_measure(const Box<Dim>& box) { return (box.hi - box.lo).prod(); }
template <int Dim> Vec<Dim> box_centre(const Box<Dim>& box) { return 0.5 * (box.lo + box.hi); }

/// The Cartesian face `face` (2 axis + side) of `box`, as a box flat along the axis: the
/// face geometry the mesher gives a whole face (and the mesh differences predict).
template <int Dim> Box<Dim> box_face(Box<Dim> box, int face) {
    const int axis = face / 2;
    if (face % 2 == 0)
        box.hi[axis] = box.lo[axis];
    else
        box.lo[axis] = box.hi[axis];
    return box;
}

/// The root box and the key space of one domain. Cheap to copy; owns no cells.
template <int Dim> class Grid {
  public:
    /// From the box corners and root cell counts. Throws InputError (naming the domain) if the
    /// box is empty along an axis or the root cells do not fit a Morton key.
    Grid(const Vec<Dim>& lo, const Vec<Dim>& hi, const std::array<int, Dim>& root_cells);

    /// The integer key space (root cells, deepest level, Morton codes).
    const KeySpace<Dim>& keys() const { return m_keys; }
    /// Lower corner of the root box, geometry units.
    const Vec<Dim>& lo() const { return m_lo; }
    /// Upper corner of the root box, geometry units.
    const Vec<Dim>& hi() const { return m_hi; }
    /// Level-0 cells along each axis.
    const std::array<int, Dim>& root_cells() const { return m_keys.root_cells(); }
    /// The deepest level of this grid's keys (KeySpace::max_level).
    int max_level() const { return m_keys.max_level(); }

    /// Edge lengths of a level-`level` cell, per axis (root cells need not be cubes).
    Vec<Dim> cell_size(int level) const;
    /// Coordinate of grid line `index` (0 ... cells_along(axis, level)) along `axis`.
    double grid_line(int axis, std::uint64_t index, int level) const;
    /// The closed box of a key. Requires keys().valid(key).
    Box<Dim> cell_box(const CellKey<Dim>& key) const;
    /// The level-`level` cell containing `point` (half-open rule above), or none if the point
    /// lies outside the root box.
    std::optional<CellKey<Dim>> key_at(const Vec<Dim>& point, int level) const;

  private:
    Vec<Dim> m_lo;
    Vec<Dim> m_hi;
    Vec<Dim> m_root_size;
    KeySpace<Dim> m_keys;
};

/// The grid a mesh was built on (its root box and root cells): the key geometry of its cells,
/// `grid_of(mesh).cell_box(grid_of(mesh).keys().decode(mesh.morton[i], mesh.level[i]))`.
template <int Dim> Grid<Dim> grid_of(const CartesianMesh<Dim>& mesh);

/// The control volumes [first, last) of the leaf of `mesh` containing `point` (the half-open
/// rule above; the regions of a split leaf are consecutive): an empty range if the point lies
/// outside the root box or in a leaf the mesh removed (inside the body). A binary search
/// over the Morton codes (the mesh's cell order); `grid` must be grid_of(mesh).
template <int Dim> std::pair<std::size_t, std::size_t>
cells_at(const Grid<Dim>& grid, const CartesianMesh<Dim>& mesh, const Vec<Dim>& point);

/// The leaf boxes of every control volume of `mesh` (cell order; the regions of a split leaf
/// share their leaf's box): lower corners into `lo`, upper into `hi`.
template <int Dim> void cell_boxes(const CartesianMesh<Dim>& mesh, std::vector<Coords<Dim>>& lo,
                                   std::vector<Coords<Dim>>& hi);

} // namespace cartwheel
