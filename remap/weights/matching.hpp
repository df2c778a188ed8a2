#pragma once
/// \file
/// Which control volumes of mesh n and mesh n+1 exchange content (docs/remap.md, "Matching").
///
/// Both meshes are linear octrees over the same root box and root cells, so two leaves, one of
/// each mesh, are either disjoint, the same key, or one contains the other. A *leaf group* is
/// the coarser leaf of an overlapping pair together with every leaf of the other mesh inside it
/// (a leaf overlapping nothing is a group alone). Groups tile the union of the two meshes'
/// fluid leaves, follow the Morton order, and hold consecutive cells of each mesh; they are
/// found by one merge of the two sorted leaf lists (O(N), no lookup table).
///
/// Within a group, content moves in *pools*. The side with more control volumes in the group
/// is the *many* side (a tie: the side of the finer leaves; the same key: mesh n+1); each of its
/// cells joins the cell of the other (*few*) side whose centroid is nearest (a tie: the lower
/// index). A pool is one few-side cell with the many-side cells that joined it, so it is
/// one-to-many: one cell of mesh n and several of n+1, or the reverse. With no split cells the
/// few side is one leaf with one region and the group is a single pool. A cell in no pool is
/// *swept*: a cell of mesh n with no partner *vanishes*, a cell of mesh n+1 *appears*
/// (remap/weights/swept_cells.hpp).
///
/// Pool ids: 2 c for pools whose few-side cell is cell c of mesh n, 2 c + 1 for cell c of mesh
/// n+1; no_pool (-1) for swept cells.

#include "common/mesh/cartesian_mesh.hpp"

#include <cstdint>
#include <vector>

namespace cartwheel {

/// How the leaves of a group relate.
enum class GroupKind : std::uint8_t {
    same_leaf,    ///< one leaf, the same key at both steps
    from_coarser, ///< a leaf of mesh n containing finer leaves of mesh n+1
    to_coarser,   ///< a leaf of mesh n+1 containing finer leaves of mesh n
    from_only,    ///< a leaf of mesh n overlapping no leaf of mesh n+1 (solid at n+1)
    to_only,      ///< a leaf of mesh n+1 overlapping no leaf of mesh n (solid at n)
};

/// One leaf group: cells [from_first, from_end) of mesh n and [to_first, to_end) of mesh n+1.
struct LeafGroup {
    std::int32_t from_first = 0, from_end = 0;
    std::int32_t to_first = 0, to_end = 0;
    GroupKind kind = GroupKind::same_leaf;
    /// Every cell of the group uncut and not split, and the leaves of each side tile the group's
    /// box: the geometry is unchanged, only the refinement may differ.
    bool unchanged = false;
};

inline constexpr std::int64_t no_pool = -1;

/// Pool of every cell of both meshes (see the file comment), and each mesh-n cell's group.
struct CellPools {
    std::vector<std::int64_t> from; ///< per cell of mesh n
    std::vector<std::int64_t> to;   ///< per cell of mesh n+1
    std::vector<std::int32_t> from_group;
};

/// True if the two meshes share root box (bit for bit) and root cells.
template <int Dim> bool same_grid(const CartesianMesh<Dim>& from, const CartesianMesh<Dim>& to);

/// The leaf groups of two meshes on the same grid (same_grid), in Morton order.
template <int Dim>
std::vector<LeafGroup> leaf_groups(const CartesianMesh<Dim>& from, const CartesianMesh<Dim>& to);

/// Pools of every cell (nearest-centroid matching inside each group), groups in parallel.
template <int Dim> CellPools assign_pools(const std::vector<LeafGroup>& groups,
                                          const CartesianMesh<Dim>& from,
                                          const CartesianMesh<Dim>& to);

} // namespace cartwheel
