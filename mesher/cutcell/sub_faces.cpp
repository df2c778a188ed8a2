// face_fluid_pieces: the fluid pieces of a sub-face shared with a finer neighbour, with their
// coarse owner. The sub-face is the face `face` of the box B' = sub-face x the coarse extent
// along the face's axis, which lies inside the coarse cell; B' is cut exactly like any cell, so
// its pieces on that face are bit-identical to the finer neighbour's own. A piece bounded by a
// surface trace belongs to the coarse region of that trace's facet; a piece bounded only by
// the sub-face's edges is located by walking along grid lines, inside the coarse face, from a
// coarse corner to the sub-face's corner (exact crossing tests).
#include "mesher/cutcell/detail/cell_work.hpp"

#include <stdexcept>

namespace cartwheel {
namespace cutcell_detail {
namespace {

/// Owner code of facet f's wall in the coarse cell.
template <int Dim> std::int32_t owner_of_facet(const CellOwners<Dim>& cell, std::int32_t f) {
    for (std::size_t w = 0; w < cell.wall_facets.size(); ++w)
        if (cell.wall_facets[w] == f) return cell.wall_regions[w];
    throw std::runtime_error("face_fluid_pieces: trace of a facet unknown to the coarse cell");
}

struct Located {
    bool inside = false;
    std::int32_t region = 0; ///< owner code when fluid
};

/// Status and coarse owner of the perturbed grid point g lying in the plane of coarse face
/// `face`: walk from the face's lowest corner along each other axis in turn to g.
template <int Dim> Located locate(const Bounds<Dim>& box, int face, const Vec<Dim>& g,
                                  const Surface<Dim>& surface, std::span<const std::int32_t> facets,
                                  const CellOwners<Dim>& cell) {
    const int a = plane_axis(face);
    const std::uint32_t corner = static_cast<std::uint32_t>(plane_side(face)) << a;
    Vec<Dim> cur = box_corner<Dim>(box, corner);
    bool inside = (cell.corner_inside >> corner) & 1u;
    std::int32_t last_facet = -1;
    for (int j = 0; j < Dim; ++j) {
        if (j == a) continue;
        Vec<Dim> next = cur;
        next[j] = g[j];
        std::int32_t nearest = -1;
        FacetPoints<Dim> nearest_pts{};
        for (const std::int32_t f : facets) {
            FacetPoints<Dim> pts;
            for (int i = 0; i < Dim; ++i) pts[i] = surface.vertices[surface.facets[f][i]];
            if (normal_sign<Dim>(pts, j) == 0 || !crosses_line<Dim>(pts, cur, j)) continue;
            if (crossing_side<Dim>(pts, cur, j) <= 0 || crossing_side<Dim>(pts, next, j) >= 0)
                continue;
            inside = !inside;
            if (nearest < 0 || compare_crossings<Dim>(pts, nearest_pts, cur, j) > 0) {
                nearest = f;
                nearest_pts = pts;
            }
        }
        if (nearest >= 0) last_facet = nearest;
        cur = next;
    }
    Located r;
    r.inside = inside;
    if (inside) return r;
    if (last_facet >= 0) {
        r.region = owner_of_facet(cell, last_facet);
        return r;
    }
    for (std::size_t i = 0; i < cell.region_corners.size(); ++i)
        if ((cell.region_corners[i] >> corner) & 1u) {
            r.region = static_cast<std::int32_t>(i);
            return r;
        }
    for (std::size_t i = 0; i < cell.sliver_corners.size(); ++i)
        if ((cell.sliver_corners[i] >> corner) & 1u) {
            r.region = -1 - static_cast<std::int32_t>(i);
            return r;
        }
    throw std::runtime_error("face_fluid_pieces: fluid coarse corner without a region");
}

} // namespace
} // namespace cutcell_detail

template <int Dim>
void face_fluid_pieces(const Bounds<Dim>& box, int face, const Bounds<Dim>& sub_face,
                       const Surface<Dim>& surface, std::span<const std::int32_t> facets,
                       const CutCell<Dim>& cell, std::vector<FacePiece<Dim>>& out) {
    std::vector<std::uint32_t> region_corners, sliver_corners;
    std::vector<std::int32_t> wall_facets, wall_regions;
    for (const WallPiece<Dim>& w : cell.walls) {
        wall_facets.push_back(w.facet);
        wall_regions.push_back(w.region);
    }
    for (const FluidRegion<Dim>& r : cell.regions) region_corners.push_back(r.corners);
    for (const FluidRegion<Dim>& r : cell.slivers) sliver_corners.push_back(r.corners);
    face_fluid_pieces(box, face, sub_face, surface, facets,
                      CellOwners<Dim>{cell.corner_inside, region_corners, sliver_corners,
                                      wall_facets, wall_regions},
                      out);
}

template <int Dim>
void face_fluid_pieces(const Bounds<Dim>& box, int face, const Bounds<Dim>& sub_face,
                       const Surface<Dim>& surface, std::span<const std::int32_t> facets,
                       const CellOwners<Dim>& cell, std::vector<FacePiece<Dim>>& out) {
    using namespace cutcell_detail;
    const int a = plane_axis(face);
    Bounds<Dim> fine = sub_face;
    fine.lo[a] = box.lo[a];
    fine.hi[a] = box.hi[a];
    for (int j = 0; j < Dim; ++j)
        if (j != a &&
            (fine.lo[j] < box.lo[j] || fine.hi[j] > box.hi[j] || fine.lo[j] >= fine.hi[j]))
            throw std::invalid_argument("face_fluid_pieces: sub-face outside the face");
    // Seed: B's lower corner lies on the coarse face 2a + 0.
    const bool seed = locate<Dim>(box, 2 * a, fine.lo, surface, facets, cell).inside;
    Workspace<Dim>& ws = thread_workspace<Dim>();
    prepare_cell<Dim>(fine, surface, facets, seed, ws);
    assemble_topology<Dim>(fine, surface, ws);
    Vec<Dim> g = fine.lo;
    g[a] = plane_value(box, face);
    for (const PieceWork<Dim>& p : ws.pieces) {
        if (p.face != face) continue;
        FacePiece<Dim> piece{face, 0, p.area, p.centroid, p.key};
        if (p.key >= 0) {
            piece.region = owner_of_facet(cell, p.key);
        } else {
            const Located l = locate<Dim>(box, face, g, surface, facets, cell);
            if (l.inside) throw std::runtime_error("face_fluid_pieces: inconsistent sub-face");
            piece.region = l.region;
        }
        out.push_back(piece);
    }
}

template void face_fluid_pieces<2>(const Bounds<2>&, int, const Bounds<2>&, const Surface<2>&,
                                   std::span<const std::int32_t>, const CutCell<2>&,
                                   std::vector<FacePiece<2>>&);
template void face_fluid_pieces<3>(const Bounds<3>&, int, const Bounds<3>&, const Surface<3>&,
                                   std::span<const std::int32_t>, const CutCell<3>&,
                                   std::vector<FacePiece<3>>&);
template void face_fluid_pieces<2>(const Bounds<2>&, int, const Bounds<2>&, const Surface<2>&,
                                   std::span<const std::int32_t>, const CellOwners<2>&,
                                   std::vector<FacePiece<2>>&);
template void face_fluid_pieces<3>(const Bounds<3>&, int, const Bounds<3>&, const Surface<3>&,
                                   std::span<const std::int32_t>, const CellOwners<3>&,
                                   std::vector<FacePiece<3>>&);

} // namespace cartwheel
