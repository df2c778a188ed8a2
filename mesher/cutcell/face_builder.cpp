// Cycles and pieces of the fluid part of a rectangle (detail/face_builder.hpp).
//
// Limitation: when a face (or 2D cell) holds a closed surface loop that touches none of its
// sides and is a hole (body island) while the face has several outer cycles, the outer cycle
// holding it is found by a floating-point point-in-polygon test; with one outer cycle (the
// common case) no test is needed. A loop of zero area (a body touching the plane at one point
// or along an edge) counts as a hole.
#include "mesher/cutcell/detail/face_builder.hpp"

#include <algorithm>
#include <stdexcept>

namespace cartwheel::cutcell_detail {
namespace {

/// Crossing-number test of point x against the closed polygon pts[0 .. n).
bool point_in_polygon(const Vec2* pts, std::int32_t n, const Vec2& x) {
    bool in = false;
    for (std::int32_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2& a = pts[i];
        const Vec2& b = pts[j];
        if ((a[1] > x[1]) != (b[1] > x[1])) {
            const double u = a[0] + (x[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if (u > x[0]) in = !in;
        }
    }
    return in;
}

} // namespace

void FaceBuilder::reset(const Vec2& lo, const Vec2& hi) {
    m_lo = lo;
    m_hi = hi;
    m_centre = 0.5 * (lo + hi);
    m_segments.clear();
    m_events.clear();
    for (auto& s : m_side_events) s.clear();
    m_points.clear();
    m_cycles.clear();
    m_arcs.clear();
    m_pieces.clear();
}

std::int32_t FaceBuilder::add_segment(const BuilderSegment& s) {
    m_segments.push_back(s);
    return static_cast<std::int32_t>(m_segments.size()) - 1;
}

void FaceBuilder::add_event(std::int32_t segment, bool is_start, int side, std::int32_t rank) {
    const auto e = static_cast<std::int32_t>(m_events.size());
    m_events.push_back(BuilderEvent{segment, is_start, static_cast<std::int8_t>(side), rank});
    (is_start ? m_segments[segment].start_event : m_segments[segment].end_event) = e;
    auto& list = m_side_events[side];
    if (static_cast<std::int32_t>(list.size()) <= rank) list.resize(rank + 1, -1);
    list[rank] = e;
}

Vec2 FaceBuilder::corner(int i) const {
    return Vec2(i == 1 || i == 2 ? m_hi[0] : m_lo[0], i >= 2 ? m_hi[1] : m_lo[1]);
}

Vec2 FaceBuilder::event_point(std::int32_t e) const {
    const BuilderSegment& s = m_segments[m_events[e].segment];
    return m_events[e].is_start ? s.p : s.q;
}

double FaceBuilder::interval_end(int side, std::int32_t interval, bool upper) const {
    const auto& list = m_side_events[side];
    const std::int32_t r = upper ? interval : interval - 1;
    if (r < 0) return side_lo(side);
    if (r >= static_cast<std::int32_t>(list.size())) return side_hi(side);
    return side_coordinate(side, event_point(list[r]));
}

void FaceBuilder::add_arc(std::int32_t cycle, int side, std::int32_t interval) {
    m_arcs.push_back(BuilderArc{cycle, static_cast<std::int8_t>(side), interval,
                                interval_end(side, interval, false),
                                interval_end(side, interval, true)});
}

void FaceBuilder::close_cycle(std::int32_t c) {
    BuilderCycle& cyc = m_cycles[c];
    cyc.count = static_cast<std::int32_t>(m_points.size()) - cyc.first;
    double area = 0.0;
    Vec2 moment = Vec2::Zero();
    const Vec2* pts = m_points.data() + cyc.first;
    for (std::int32_t i = 0; i < cyc.count; ++i) {
        const Vec2 a = pts[i] - m_centre;
        const Vec2 b = pts[(i + 1) % cyc.count] - m_centre;
        const double cross = a[0] * b[1] - b[0] * a[1];
        area += cross;
        moment += cross * (a + b);
    }
    cyc.area = 0.5 * area;
    cyc.moment = moment / 6.0;
}

void FaceBuilder::walk_boundary_cycles() {
    const auto n = static_cast<std::int32_t>(m_ccw.size());
    std::int32_t guard = static_cast<std::int32_t>(m_segments.size()) + n + 4;
    for (const std::int32_t e0 : m_ccw) {
        if (!m_events[e0].is_start || m_segment_cycle[m_events[e0].segment] >= 0) continue;
        const auto c = static_cast<std::int32_t>(m_cycles.size());
        m_cycles.push_back(BuilderCycle{static_cast<std::int32_t>(m_points.size())});
        m_cycles.back().on_boundary = true;
        std::int32_t e = e0;
        do {
            std::int32_t s = m_events[e].segment;
            while (true) {
                if (--guard < 0) throw std::runtime_error("cut cell: surface chains do not close");
                m_segment_cycle[s] = c;
                m_points.push_back(m_segments[s].p);
                if (m_segments[s].end_event >= 0) break;
                const auto it = std::lower_bound(
                    m_junctions.begin(), m_junctions.end(),
                    std::pair<std::int64_t, std::int32_t>(m_segments[s].end_key, -1));
                if (it == m_junctions.end() || it->first != m_segments[s].end_key)
                    throw std::runtime_error("cut cell: open surface chain in a face");
                s = it->second;
            }
            m_points.push_back(m_segments[s].q);
            const std::int32_t end = m_segments[s].end_event;
            const std::int32_t p_pos = m_ccw_pos[end];
            const std::int32_t n_pos = (p_pos + 1) % n;
            const std::int32_t next = m_ccw[n_pos];
            if (!m_events[next].is_start)
                throw std::runtime_error("cut cell: inconsistent crossings on a cell side");
            const int side_p = m_events[end].side, side_n = m_events[next].side;
            const int turns = n_pos > p_pos ? side_n - side_p : 4 - side_p + side_n;
            const std::int32_t after = side_p < 2 ? m_events[end].rank + 1 : m_events[end].rank;
            add_arc(c, side_p, after);
            for (int j = 1; j <= turns; ++j) {
                const int corner_index = (side_p + j) % 4;
                m_points.push_back(corner(corner_index));
                m_cycles[c].corners |= static_cast<std::uint8_t>(1u << corner_index);
                if (j < turns) add_arc(c, corner_index, 0);
            }
            if (turns > 0) {
                const std::int32_t before =
                    side_n < 2 ? m_events[next].rank : m_events[next].rank + 1;
                add_arc(c, side_n, before);
            }
            e = next;
        } while (e != e0);
        close_cycle(c);
    }
}

void FaceBuilder::walk_loops() {
    for (std::int32_t s0 = 0; s0 < static_cast<std::int32_t>(m_segments.size()); ++s0) {
        if (m_segment_cycle[s0] >= 0) continue;
        const auto c = static_cast<std::int32_t>(m_cycles.size());
        m_cycles.push_back(BuilderCycle{static_cast<std::int32_t>(m_points.size())});
        std::int32_t s = s0;
        std::size_t steps = 0;
        do {
            if (++steps > m_segments.size() || m_segments[s].end_event >= 0)
                throw std::runtime_error("cut cell: surface loop does not close in a face");
            m_segment_cycle[s] = c;
            m_points.push_back(m_segments[s].p);
            const auto it =
                std::lower_bound(m_junctions.begin(), m_junctions.end(),
                                 std::pair<std::int64_t, std::int32_t>(m_segments[s].end_key, -1));
            if (it == m_junctions.end() || it->first != m_segments[s].end_key)
                throw std::runtime_error("cut cell: open surface loop in a face");
            s = it->second;
        } while (s != s0);
        close_cycle(c);
    }
}

void FaceBuilder::make_pieces() {
    std::int32_t outer_count = 0, last_outer = -1;
    for (std::int32_t c = 0; c < static_cast<std::int32_t>(m_cycles.size()); ++c) {
        BuilderCycle& cyc = m_cycles[c];
        if (cyc.on_boundary || cyc.area > 0.0) {
            cyc.piece = static_cast<std::int32_t>(m_pieces.size());
            m_pieces.push_back(BuilderPiece{});
            ++outer_count;
            last_outer = c;
        }
    }
    for (BuilderCycle& hole : m_cycles) {
        if (hole.piece >= 0) continue;
        if (outer_count == 1) {
            hole.piece = m_cycles[last_outer].piece;
            continue;
        }
        std::int32_t best = -1;
        double best_area = 0.0;
        for (const BuilderCycle& outer : m_cycles) {
            if (!(outer.on_boundary || outer.area > 0.0)) continue;
            if (!point_in_polygon(m_points.data() + outer.first, outer.count, m_points[hole.first]))
                continue;
            if (best < 0 || outer.area < best_area) {
                best = outer.piece;
                best_area = outer.area;
            }
        }
        if (best < 0) { // no container found: a degenerate island, its own (empty) piece
            best = static_cast<std::int32_t>(m_pieces.size());
            m_pieces.push_back(BuilderPiece{});
        }
        hole.piece = best;
    }
    std::vector<Vec2>& moments = m_piece_moments;
    moments.assign(m_pieces.size(), Vec2::Zero());
    for (const BuilderCycle& cyc : m_cycles) {
        m_pieces[cyc.piece].area += cyc.area;
        m_pieces[cyc.piece].corners |= cyc.corners;
        moments[cyc.piece] += cyc.moment;
    }
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
        BuilderPiece& p = m_pieces[i];
        p.centroid = p.area > 0.0 ? Vec2(m_centre + moments[i] / p.area) : m_centre;
    }
}

void FaceBuilder::build(bool fluid_if_no_events) {
    const auto ns = static_cast<std::int32_t>(m_segments.size());
    m_segment_cycle.assign(ns, -1);
    m_junctions.clear();
    for (std::int32_t s = 0; s < ns; ++s)
        if (m_segments[s].start_event < 0) m_junctions.emplace_back(m_segments[s].start_key, s);
    std::sort(m_junctions.begin(), m_junctions.end());

    m_ccw.clear();
    for (int side = 0; side < 4; ++side) {
        const auto& list = m_side_events[side];
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::int32_t e = side < 2 ? list[i] : list[list.size() - 1 - i];
            if (e < 0) throw std::runtime_error("cut cell: missing crossing on a cell side");
            m_ccw.push_back(e);
        }
    }
    m_ccw_pos.assign(m_events.size(), -1);
    for (std::size_t i = 0; i < m_ccw.size(); ++i)
        m_ccw_pos[m_ccw[i]] = static_cast<std::int32_t>(i);

    if (m_ccw.empty()) {
        if (fluid_if_no_events) {
            m_cycles.push_back(BuilderCycle{0});
            m_cycles.back().on_boundary = true;
            m_cycles.back().corners = 0xF;
            for (int i = 0; i < 4; ++i) {
                m_points.push_back(corner(i));
                add_arc(0, i, 0);
            }
            close_cycle(0);
        }
    } else {
        walk_boundary_cycles();
    }
    walk_loops();
    make_pieces();
}

} // namespace cartwheel::cutcell_detail
