// The topology of a 3D cut cell: the fluid polygons of the 6 faces (from the facets' traces)
// and the connected components of the fluid boundary (walls and face pieces joined along the
// surface edges, the traces and the box edges).
//
// Limitation: a closed shell lying wholly inside the cell (touching no face) is attached to
// the region around it when there is one candidate; with several candidates it goes to the
// first one and CutCell::ambiguous_nesting is set (no exact containment test yet).
#include "mesher/cutcell/detail/cell_work.hpp"

#include <algorithm>
#include <stdexcept>

namespace cartwheel::cutcell_detail {
namespace {

/// Plane of rectangle side e of face p (sides: 0 v = lo, 1 u = hi, 2 v = hi, 3 u = lo).
int side_plane(int u, int v, int e) {
    switch (e) {
    case 0:
        return 2 * v;
    case 1:
        return 2 * u + 1;
    case 2:
        return 2 * v + 1;
    default:
        return 2 * u;
    }
}

/// Box line where face planes p and q meet.
int line_of(int p, int q) {
    Label l;
    l.plane0 = static_cast<std::uint8_t>(std::min(p, q));
    l.plane1 = static_cast<std::uint8_t>(std::max(p, q));
    return crossing_line<3>(l);
}

/// Builds the fluid pieces of face p; unites them with their walls; records the box-line
/// intervals they run along in ws.keys.
void build_face(const Bounds<3>& box, int p, Workspace<3>& ws) {
    const int a = plane_axis(p), side = plane_side(p), u = (a + 1) % 3, v = (a + 2) % 3;
    FaceBuilder& b = ws.builder;
    b.reset(Vec2(box.lo[u], box.lo[v]), Vec2(box.hi[u], box.hi[v]));
    std::vector<std::int32_t>& seg_of_wall = ws.scratch;
    seg_of_wall.assign(ws.walls.size(), -1);
    for (std::size_t w = 0; w < ws.walls.size(); ++w) {
        const ClippedFacet<3>& poly = ws.walls[w];
        for (int j = 0; j < poly.count; ++j) {
            if (!poly.supports[j].on_plane || poly.supports[j].plane != p) continue;
            const int k = (j + 1) % poly.count;
            BuilderSegment s;
            s.p = Vec2(poly.points[j][u], poly.points[j][v]);
            s.q = Vec2(poly.points[k][u], poly.points[k][v]);
            const Label& lp = poly.labels[j];
            const Label& lq = poly.labels[k];
            if (lp.kind == LabelKind::edge) s.start_key = edge_key(lp.v0, lp.v1);
            if (lq.kind == LabelKind::edge) s.end_key = edge_key(lq.v0, lq.v1);
            // The trace runs with the fluid on its left seen from outside the cell through
            // face p: from +e_a that is the (u, v) left; from -e_a it is reversed.
            if (side == 0) {
                std::swap(s.p, s.q);
                std::swap(s.start_key, s.end_key);
            }
            s.owner = static_cast<std::int32_t>(w);
            seg_of_wall[w] = b.add_segment(s);
            break; // a convex polygon has at most one edge on a plane
        }
    }
    for (int e = 0; e < 4; ++e) {
        const int line = line_of(p, side_plane(u, v, e));
        const auto& list = ws.lines[line];
        for (std::size_t r = 0; r < list.size(); ++r) {
            const LineCrossing& x = list[r];
            const std::int32_t s = seg_of_wall[x.wall];
            if (s < 0) throw std::runtime_error("cut cell: box-edge crossing without a trace");
            // The crossing vertex starts the polygon's edge on plane p, or ends it.
            const ClippedFacet<3>& poly = ws.walls[x.wall];
            const bool starts_edge =
                poly.supports[x.vertex].on_plane && poly.supports[x.vertex].plane == p;
            b.add_event(s, starts_edge == (side == 1), e, static_cast<std::int32_t>(r));
        }
    }
    const std::uint32_t corner0 = static_cast<std::uint32_t>(side) << a;
    b.build(!((ws.corner_inside >> corner0) & 1u));

    const auto first_node = static_cast<std::int32_t>(ws.uf.parent.size());
    for (const BuilderPiece& piece : b.pieces()) {
        const std::int32_t node = ws.uf.add();
        PieceWork<3> pw;
        pw.face = p;
        pw.area = piece.area;
        pw.centroid[a] = plane_value(box, p);
        pw.centroid[u] = piece.centroid[0];
        pw.centroid[v] = piece.centroid[1];
        pw.component = node; // resolved to a component later
        ws.pieces.push_back(pw);
        for (int i = 0; i < 4; ++i) {
            if (!((piece.corners >> i) & 1u)) continue;
            const std::uint32_t su = i == 1 || i == 2, sv = i >= 2;
            ws.corner_pairs.push_back(static_cast<std::uint32_t>(node));
            ws.corner_pairs.push_back((static_cast<std::uint32_t>(side) << a) | (su << u) |
                                      (sv << v));
        }
    }
    const std::size_t piece_base = ws.pieces.size() - b.pieces().size();
    for (std::size_t s = 0; s < b.segments().size(); ++s) {
        const std::int32_t piece = b.cycles()[b.segment_cycle()[s]].piece;
        ws.uf.unite(b.segments()[s].owner, first_node + piece);
        PieceWork<3>& pw = ws.pieces[piece_base + piece];
        const std::int32_t facet = ws.walls[b.segments()[s].owner].facet;
        pw.key = pw.key < 0 ? facet : std::min(pw.key, facet);
    }
    for (const BuilderArc& arc : b.arcs()) {
        const int line = line_of(p, side_plane(u, v, arc.side));
        ws.keys.emplace_back((static_cast<std::int64_t>(line) << 32) | arc.interval,
                             first_node + b.cycles()[arc.cycle].piece);
    }
}

void unite_equal_keys(Workspace<3>& ws) {
    std::sort(ws.keys.begin(), ws.keys.end());
    for (std::size_t i = 1; i < ws.keys.size(); ++i)
        if (ws.keys[i].first == ws.keys[i - 1].first)
            ws.uf.unite(ws.keys[i].second, ws.keys[i - 1].second);
}

} // namespace

WallIntegrals<3> wall_integrals(const ClippedFacet<3>& wall, const Vec3& origin) {
    WallIntegrals<3> r;
    const Vec3 y0 = wall.points[0] - origin;
    Vec3 weighted = Vec3::Zero();
    double weight = 0.0;
    const Vec3 normal =
        (wall.corners[1] - wall.corners[0]).cross(wall.corners[2] - wall.corners[0]);
    for (int i = 1; i + 1 < wall.count; ++i) {
        const Vec3 y1 = wall.points[i] - origin;
        const Vec3 y2 = wall.points[i + 1] - origin;
        // Counter-clockwise about the outward normal; the wall's area vector is opposite.
        const Vec3 area = -0.5 * (y1 - y0).cross(y2 - y0);
        const Vec3 centre = (y0 + y1 + y2) / 3.0;
        r.area_vector += area;
        r.dot += centre.dot(area);
        for (int k = 0; k < 3; ++k)
            r.sq[k] += area[k] *
                       (y0[k] * y0[k] + y1[k] * y1[k] + y2[k] * y2[k] + y0[k] * y1[k] +
                        y1[k] * y2[k] + y2[k] * y0[k]) /
                       6.0;
        const double w = -area.dot(normal); // >= 0 up to round-off
        weighted += w * centre;
        weight += w;
    }
    Vec3 mean = Vec3::Zero();
    for (int i = 0; i < wall.count; ++i) mean += wall.points[i] - origin;
    r.centroid = origin + (weight > 0.0 ? Vec3(weighted / weight) : Vec3(mean / wall.count));
    return r;
}

template <>
void assemble_topology<3>(const Bounds<3>& box, const Surface<3>& surface, Workspace<3>& ws) {
    (void)surface;
    const auto walls = static_cast<std::int32_t>(ws.walls.size());
    ws.uf.reset(walls);
    ws.pieces.clear();
    ws.keys.clear();
    ws.corner_pairs.clear();
    ws.ambiguous_nesting = false;
    for (int p = 0; p < 6; ++p) build_face(box, p, ws);
    unite_equal_keys(ws); // faces meeting along box-line intervals
    ws.keys.clear();
    for (std::int32_t w = 0; w < walls; ++w) {
        const ClippedFacet<3>& poly = ws.walls[w];
        for (int j = 0; j < poly.count; ++j)
            if (!poly.supports[j].on_plane)
                ws.keys.emplace_back(edge_key(poly.supports[j].v0, poly.supports[j].v1), w);
    }
    unite_equal_keys(ws); // walls sharing a surface edge

    // Components: roots that own a face piece first (in node order), then floating shells.
    const auto nodes = static_cast<std::int32_t>(ws.uf.parent.size());
    std::vector<std::int32_t>& comp = ws.scratch;
    comp.assign(nodes, -1);
    std::int32_t count = 0;
    for (std::int32_t n = walls; n < nodes; ++n) {
        const std::int32_t r = ws.uf.find(n);
        if (comp[r] < 0) comp[r] = count++;
    }
    const std::int32_t touching = count;
    for (std::int32_t w = 0; w < walls; ++w) {
        const std::int32_t r = ws.uf.find(w);
        if (comp[r] < 0) comp[r] = count++;
    }
    // Floating shells: a body shell (positive enclosed volume) joins the region around it; a
    // cavity (fluid bubble inside the body) is a region of its own.
    if (count > touching) {
        const Vec3 origin = 0.5 * (box.lo + box.hi);
        std::vector<double> enclosed(count, 0.0);
        for (std::int32_t w = 0; w < walls; ++w)
            enclosed[comp[ws.uf.find(w)]] -= wall_integrals(ws.walls[w], origin).dot / 3.0;
        std::vector<std::int32_t> remap(count);
        std::int32_t next = touching;
        for (std::int32_t c = 0; c < touching; ++c) remap[c] = c;
        for (std::int32_t c = touching; c < count; ++c) {
            if (enclosed[c] > 0.0 && touching >= 1) {
                remap[c] = 0;
                if (touching > 1) ws.ambiguous_nesting = true; // see the file comment
            } else {
                remap[c] = next++;
            }
        }
        for (std::int32_t& c : comp)
            if (c >= 0) c = remap[c];
        count = next;
    }
    ws.component_count = count;
    ws.wall_component.resize(walls);
    for (std::int32_t w = 0; w < walls; ++w) ws.wall_component[w] = comp[ws.uf.find(w)];
    for (std::size_t i = 0; i < ws.pieces.size(); ++i)
        ws.pieces[i].component = comp[ws.uf.find(walls + static_cast<std::int32_t>(i))];
    ws.component_corners.assign(count, 0u);
    for (std::size_t i = 0; i + 1 < ws.corner_pairs.size(); i += 2)
        ws.component_corners[comp[ws.uf.find(static_cast<std::int32_t>(ws.corner_pairs[i]))]] |=
            1u << ws.corner_pairs[i + 1];
}

} // namespace cartwheel::cutcell_detail
