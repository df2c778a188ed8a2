// The topology of a 2D cut cell: the cell is itself the rectangle of face_builder.cpp, the
// clipped facets its segments, so the builder's pieces are the fluid regions and its side
// arcs the fluid intervals of the cell's faces.
#include "mesher/cutcell/detail/cell_work.hpp"

#include <algorithm>

namespace cartwheel::cutcell_detail {
namespace {

/// Plane of builder side e (0 y = lo, 1 x = hi, 2 y = hi, 3 x = lo).
constexpr std::array<int, 4> side_planes = {2, 1, 3, 0};

int line_of_plane(int q) {
    Label l;
    l.plane0 = static_cast<std::uint8_t>(q);
    return crossing_line<2>(l);
}

} // namespace

WallIntegrals<2> wall_integrals(const ClippedFacet<2>& wall, const Vec2& origin) {
    WallIntegrals<2> r;
    const Vec2 y0 = wall.points[0] - origin;
    const Vec2 y1 = wall.points[1] - origin;
    const Vec2 d = y1 - y0;
    r.area_vector = Vec2(-d[1], d[0]); // minus the outward normal (dy, -dx)
    r.dot = 0.5 * (y0 + y1).dot(r.area_vector);
    for (int k = 0; k < 2; ++k)
        r.sq[k] = r.area_vector[k] * (y0[k] * y0[k] + y0[k] * y1[k] + y1[k] * y1[k]) / 3.0;
    r.centroid = origin + 0.5 * (y0 + y1);
    return r;
}

template <>
void assemble_topology<2>(const Bounds<2>& box, const Surface<2>& surface, Workspace<2>& ws) {
    (void)surface;
    FaceBuilder& b = ws.builder;
    b.reset(box.lo, box.hi);
    const auto walls = static_cast<std::int32_t>(ws.walls.size());
    for (std::int32_t w = 0; w < walls; ++w) {
        const ClippedFacet<2>& seg = ws.walls[w];
        // The body lies left of the facet's direction: reversed, the fluid is on the left.
        BuilderSegment s;
        s.p = seg.points[1];
        s.q = seg.points[0];
        if (seg.labels[1].kind == LabelKind::vertex) s.start_key = seg.labels[1].v0;
        if (seg.labels[0].kind == LabelKind::vertex) s.end_key = seg.labels[0].v0;
        s.owner = w;
        b.add_segment(s);
    }
    for (int e = 0; e < 4; ++e) {
        const auto& list = ws.lines[line_of_plane(side_planes[e])];
        for (std::size_t r = 0; r < list.size(); ++r)
            b.add_event(list[r].wall, list[r].vertex == 1, e, static_cast<std::int32_t>(r));
    }
    b.build(!(ws.corner_inside & 1u));

    ws.component_count = static_cast<std::int32_t>(b.pieces().size());
    ws.ambiguous_nesting = false;
    ws.wall_component.resize(walls);
    for (std::int32_t w = 0; w < walls; ++w)
        ws.wall_component[w] = b.cycles()[b.segment_cycle()[w]].piece;
    ws.component_corners.assign(ws.component_count, 0u);
    for (std::int32_t c = 0; c < ws.component_count; ++c)
        for (int i = 0; i < 4; ++i)
            if ((b.pieces()[c].corners >> i) & 1u)
                ws.component_corners[c] |= 1u << ((i == 1 || i == 2) | ((i >= 2) << 1));
    ws.pieces.clear();
    for (const BuilderArc& arc : b.arcs()) {
        const int q = side_planes[arc.side];
        const int a = plane_axis(q), k = 1 - a;
        PieceWork<2> pw;
        pw.face = q;
        pw.area = arc.b - arc.a;
        pw.centroid[a] = plane_value(box, q);
        pw.centroid[k] = 0.5 * (arc.a + arc.b);
        pw.component = b.cycles()[arc.cycle].piece;
        const auto& list = ws.lines[line_of_plane(q)];
        for (const std::int32_t r : {arc.interval - 1, arc.interval}) {
            if (r < 0 || r >= static_cast<std::int32_t>(list.size())) continue;
            const std::int32_t facet = ws.walls[list[r].wall].facet;
            pw.key = pw.key < 0 ? facet : std::min(pw.key, facet);
        }
        ws.pieces.push_back(pw);
    }
}

} // namespace cartwheel::cutcell_detail
