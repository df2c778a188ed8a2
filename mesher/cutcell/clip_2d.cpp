// Clipping of a segment by the 4 perturbed box lines, on labelled end points
// (detail/clip.hpp). A segment is clipped like the 3D polygon, only simpler: each end is a
// surface vertex or the crossing of the segment with one box line.
#include "mesher/cutcell/detail/clip.hpp"

#include <stdexcept>
#include <string>

namespace cartwheel::cutcell_detail {

template <> bool clip_facet<2>(const Bounds<2>& box, const Surface<2>& surface, std::int32_t facet,
                               ClippedFacet<2>& out) {
    const auto& f = surface.facets[facet];
    std::uint32_t outside_mask[2] = {0, 0};
    for (int i = 0; i < 2; ++i)
        for (int p = 0; p < 4; ++p)
            if (!vertex_inside(box, surface.vertices[f[i]], p)) outside_mask[i] |= 1u << p;
    if (outside_mask[0] & outside_mask[1]) return false;
    out.facet = facet;
    out.count = 2;
    for (int i = 0; i < 2; ++i) {
        out.corners[i] = surface.vertices[f[i]];
        out.points[i] = out.corners[i];
        out.labels[i] = Label{LabelKind::vertex, 0, 0, f[i], -1};
    }
    const std::uint32_t need = outside_mask[0] | outside_mask[1];
    if (need == 0) return true;
    if (out.corners[0] == out.corners[1])
        throw std::invalid_argument("compute_cut_cell: zero-length facet " + std::to_string(facet));
    const std::int32_t s = std::min(f[0], f[1]), t = std::max(f[0], f[1]);
    for (int p = 0; p < 4; ++p) {
        if (!(need & (1u << p))) continue;
        const int a = plane_axis(p);
        const bool lower = plane_side(p) == 0;
        bool in[2];
        for (int i = 0; i < 2; ++i) {
            const Label& l = out.labels[i];
            if (l.kind == LabelKind::vertex) {
                in[i] = vertex_inside(box, out.points[i], p);
            } else if (plane_axis(l.plane0) == a) {
                in[i] = true;
            } else {
                const int side = edge_point_side(
                    surface.vertices[s].data(), surface.vertices[t].data(), plane_axis(l.plane0),
                    plane_value(box, l.plane0), a, plane_value(box, p));
                in[i] = lower ? side > 0 : side < 0;
            }
        }
        if (!in[0] && !in[1]) return false;
        if (in[0] && in[1]) continue;
        const int i = in[0] ? 1 : 0; // the end replaced by the crossing
        out.labels[i] = Label{LabelKind::edge, static_cast<std::uint8_t>(p), 0, s, t};
        out.points[i] =
            edge_point<2>(surface.vertices[s], surface.vertices[t], a, plane_value(box, p), box);
    }
    return true;
}

} // namespace cartwheel::cutcell_detail
