// compute_cut_cell: the steps shared by 2D and 3D (detail/cell_work.hpp).
//
// Algorithm: (1) clip every facet by the perturbed box with exact, labelled predicates
// (clip_2d.cpp / clip_3d.cpp); (2) order the crossings on every box line exactly and derive the
// corner status from their orientation; (3) build the fluid part of every face from the traces
// (face_builder.cpp) and join faces and walls that share an edge into connected components
// (assemble_topology, cut_cell_3d.cpp / cut_cell_2d.cpp); (4) each component is a region, its
// volume and centroid the divergence-theorem sums over its closed boundary (here).
#include "mesher/cutcell/detail/cell_work.hpp"

#include <algorithm>
#include <stdexcept>

namespace cartwheel {
namespace cutcell_detail {

template <> int crossing_line<3>(const Label& l) {
    const int a0 = plane_axis(l.plane0), a1 = plane_axis(l.plane1);
    const std::uint32_t corner = (static_cast<std::uint32_t>(plane_side(l.plane0)) << a0) |
                                 (static_cast<std::uint32_t>(plane_side(l.plane1)) << a1);
    return box_line_id<3>(3 - a0 - a1, corner);
}

template <> int crossing_line<2>(const Label& l) {
    const int a = plane_axis(l.plane0);
    return box_line_id<2>(1 - a, static_cast<std::uint32_t>(plane_side(l.plane0)) << a);
}

template <int Dim> Workspace<Dim>& thread_workspace() {
    thread_local Workspace<Dim> ws;
    return ws;
}

template <int Dim> void prepare_cell(const Bounds<Dim>& box, const Surface<Dim>& surface,
                                     std::span<const std::int32_t> facets, bool lo_corner_inside,
                                     Workspace<Dim>& ws) {
    constexpr LabelKind crossing_kind = Dim == 3 ? LabelKind::facet : LabelKind::edge;
    ws.walls.resize(facets.size());
    std::size_t count = 0;
    for (const std::int32_t f : facets)
        if (clip_facet<Dim>(box, surface, f, ws.walls[count])) ++count;
    ws.walls.resize(count);
    ws.ranks.resize(count);
    for (auto& line : ws.lines) line.clear();
    for (std::size_t w = 0; w < count; ++w)
        for (int i = 0; i < ws.walls[w].count; ++i)
            if (ws.walls[w].labels[i].kind == crossing_kind)
                ws.lines[crossing_line<Dim>(ws.walls[w].labels[i])].push_back(
                    LineCrossing{static_cast<std::int32_t>(w), i});

    std::uint32_t known = 0, inside = 0;
    const auto set_corner = [&](std::uint32_t c, bool in) {
        const std::uint32_t bit = 1u << c;
        if (known & bit) {
            if (((inside & bit) != 0u) != in)
                throw std::runtime_error("cut cell: inconsistent corner status (open surface?)");
            return;
        }
        known |= bit;
        if (in) inside |= bit;
    };
    for (int line = 0; line < box_line_count<Dim>; ++line) {
        auto& list = ws.lines[line];
        if (list.empty()) continue;
        const int k = box_line_axis<Dim>(line);
        const std::uint32_t c0 = box_line_corner<Dim>(line);
        const Vec<Dim> through = box_corner<Dim>(box, c0);
        std::sort(list.begin(), list.end(), [&](const LineCrossing& x, const LineCrossing& y) {
            return compare_crossings<Dim>(ws.walls[x.wall].corners, ws.walls[y.wall].corners,
                                          through, k) < 0;
        });
        for (std::size_t r = 0; r < list.size(); ++r)
            ws.ranks[list[r].wall][list[r].vertex] = static_cast<std::int32_t>(r);
        // Moving along +k through a facet whose normal has N_k > 0 leaves the body.
        set_corner(c0, normal_sign<Dim>(ws.walls[list.front().wall].corners, k) > 0);
        set_corner(c0 | (1u << k), normal_sign<Dim>(ws.walls[list.back().wall].corners, k) < 0);
    }
    constexpr std::uint32_t all = (1u << (1 << Dim)) - 1u;
    ws.used_seed = known == 0;
    if (ws.used_seed) {
        known = all;
        inside = lo_corner_inside ? all : 0u;
    }
    while (known != all) { // propagate along the box lines no facet crosses
        for (int line = 0; line < box_line_count<Dim>; ++line) {
            if (!ws.lines[line].empty()) continue;
            const std::uint32_t c0 = box_line_corner<Dim>(line);
            const std::uint32_t c1 = c0 | (1u << box_line_axis<Dim>(line));
            if (((known >> c0) & 1u) && !((known >> c1) & 1u)) set_corner(c1, (inside >> c0) & 1u);
            if (((known >> c1) & 1u) && !((known >> c0) & 1u)) set_corner(c0, (inside >> c1) & 1u);
        }
    }
    ws.corner_inside = inside;
}

namespace {

template <int Dim> struct ComponentSums {
    double dot = 0.0;
    Vec<Dim> sq = Vec<Dim>::Zero();
    std::array<double, 2 * Dim> face_area{};
    std::array<Vec<Dim>, 2 * Dim> face_moment{};
    std::int32_t code = 0; // region index, or -1 - sliver index
};

template <int Dim> void finalize(const Bounds<Dim>& box, const Surface<Dim>& surface,
                                 Workspace<Dim>& ws, CutCell<Dim>& out,
                                 const CutCellOptions& options) {
    thread_local std::vector<ComponentSums<Dim>> sums_storage;
    thread_local std::vector<WallIntegrals<Dim>> wall_storage;
    auto& sums = sums_storage;
    auto& integrals = wall_storage;
    const Vec<Dim> origin = 0.5 * (box.lo + box.hi);
    const double box_volume = (box.hi - box.lo).prod();
    sums.assign(ws.component_count, ComponentSums<Dim>{});
    for (auto& s : sums)
        for (auto& m : s.face_moment) m.setZero();
    integrals.resize(ws.walls.size());
    for (std::size_t w = 0; w < ws.walls.size(); ++w) {
        integrals[w] = wall_integrals(ws.walls[w], origin);
        ComponentSums<Dim>& s = sums[ws.wall_component[w]];
        s.dot += integrals[w].dot;
        s.sq += integrals[w].sq;
    }
    for (const PieceWork<Dim>& p : ws.pieces) {
        ComponentSums<Dim>& s = sums[p.component];
        const int a = plane_axis(p.face);
        const double y = plane_value(box, p.face) - origin[a];
        const double signed_area = plane_side(p.face) ? p.area : -p.area;
        s.dot += y * signed_area;
        s.sq[a] += y * y * signed_area;
        s.face_area[p.face] += p.area;
        s.face_moment[p.face] += p.area * p.centroid;
    }
    out.regions.clear();
    out.slivers.clear();
    for (std::int32_t c = 0; c < ws.component_count; ++c) {
        ComponentSums<Dim>& s = sums[c];
        FluidRegion<Dim> region;
        region.volume = s.dot / Dim;
        region.centroid =
            region.volume > 0.0 ? Vec<Dim>(origin + 0.5 * s.sq / region.volume) : origin;
        region.corners = ws.component_corners[c];
        for (int f = 0; f < 2 * Dim; ++f) {
            region.faces[f].aperture = s.face_area[f];
            Vec<Dim> centre = origin;
            centre[plane_axis(f)] = plane_value(box, f);
            region.faces[f].centroid =
                s.face_area[f] > 0.0 ? Vec<Dim>(s.face_moment[f] / s.face_area[f]) : centre;
        }
        if (region.volume > options.sliver_fraction * box_volume) {
            s.code = static_cast<std::int32_t>(out.regions.size());
            out.regions.push_back(region);
        } else {
            s.code = -1 - static_cast<std::int32_t>(out.slivers.size());
            region.merge_face = static_cast<std::int32_t>(
                std::max_element(s.face_area.begin(), s.face_area.end()) - s.face_area.begin());
            out.slivers.push_back(region);
        }
    }
    out.walls.clear();
    for (std::size_t w = 0; w < ws.walls.size(); ++w) {
        const std::int32_t facet = ws.walls[w].facet;
        out.walls.push_back(
            WallPiece<Dim>{integrals[w].area_vector, integrals[w].centroid, facet,
                           surface.facet_component.empty() ? 0 : surface.facet_component[facet],
                           sums[ws.wall_component[w]].code});
    }
    out.face_pieces.clear();
    for (const PieceWork<Dim>& p : ws.pieces)
        out.face_pieces.push_back(
            FacePiece<Dim>{p.face, sums[p.component].code, p.area, p.centroid, p.key});
    out.corner_inside = ws.corner_inside;
    out.used_seed = ws.used_seed;
    out.ambiguous_nesting = ws.ambiguous_nesting;
}

} // namespace
} // namespace cutcell_detail

template <int Dim> void compute_cut_cell(const Bounds<Dim>& box, const Surface<Dim>& surface,
                                         std::span<const std::int32_t> facets,
                                         bool lo_corner_inside, CutCell<Dim>& out,
                                         const CutCellOptions& options) {
    auto& ws = cutcell_detail::thread_workspace<Dim>();
    cutcell_detail::prepare_cell<Dim>(box, surface, facets, lo_corner_inside, ws);
    cutcell_detail::assemble_topology<Dim>(box, surface, ws);
    cutcell_detail::finalize<Dim>(box, surface, ws, out, options);
}

template <int Dim>
CutCell<Dim> compute_cut_cell(const Bounds<Dim>& box, const Surface<Dim>& surface,
                              std::span<const std::int32_t> facets, bool lo_corner_inside,
                              const CutCellOptions& options) {
    CutCell<Dim> out;
    compute_cut_cell<Dim>(box, surface, facets, lo_corner_inside, out, options);
    return out;
}

template <int Dim> bool is_inside_perturbed(const Vec<Dim>& point, const Surface<Dim>& surface,
                                            std::span<const std::int32_t> facets) {
    bool inside = false;
    for (const std::int32_t f : facets) {
        cutcell_detail::FacetPoints<Dim> pts;
        for (int i = 0; i < Dim; ++i) pts[i] = surface.vertices[surface.facets[f][i]];
        if (cutcell_detail::normal_sign<Dim>(pts, 0) == 0) continue; // parallel to the ray
        if (!cutcell_detail::crosses_line<Dim>(pts, point, 0)) continue;
        if (cutcell_detail::crossing_side<Dim>(pts, point, 0) > 0) inside = !inside;
    }
    return inside;
}

template void compute_cut_cell<2>(const Bounds<2>&, const Surface<2>&,
                                  std::span<const std::int32_t>, bool, CutCell<2>&,
                                  const CutCellOptions&);
template void compute_cut_cell<3>(const Bounds<3>&, const Surface<3>&,
                                  std::span<const std::int32_t>, bool, CutCell<3>&,
                                  const CutCellOptions&);
template CutCell<2> compute_cut_cell<2>(const Bounds<2>&, const Surface<2>&,
                                        std::span<const std::int32_t>, bool, const CutCellOptions&);
template CutCell<3> compute_cut_cell<3>(const Bounds<3>&, const Surface<3>&,
                                        std::span<const std::int32_t>, bool, const CutCellOptions&);
template bool is_inside_perturbed<2>(const Vec2&, const Surface<2>&, std::span<const std::int32_t>);
template bool is_inside_perturbed<3>(const Vec3&, const Surface<3>&, std::span<const std::int32_t>);
namespace cutcell_detail {
template Workspace<2>& thread_workspace<2>();
template Workspace<3>& thread_workspace<3>();
template void prepare_cell<2>(const Bounds<2>&, const Surface<2>&, std::span<const std::int32_t>,
                              bool, Workspace<2>&);
template void prepare_cell<3>(const Bounds<3>&, const Surface<3>&, std::span<const std::int32_t>,
                              bool, Workspace<3>&);
} // namespace cutcell_detail

} // namespace cartwheel
