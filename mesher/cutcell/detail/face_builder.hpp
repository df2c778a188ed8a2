#pragma once
/// \file
/// The fluid part of a rectangle bounded by oriented surface segments: the faces of a 3D cell
/// (segments: the facets' traces in the face plane) and the 2D cell itself (segments: the
/// clipped facets). One code for both.
///
/// Input, in the rectangle's own (u, v) coordinates: segments with the fluid on their left,
/// each end either an interior junction (a key shared with the next segment of the chain) or a
/// boundary event on one of the rectangle's sides, whose order along each side was decided
/// exactly by the caller. Sides in counter-clockwise order: 0 bottom (v = lo), 1 right
/// (u = hi), 2 top (v = hi), 3 left (u = lo); corner i is where side i starts.
///
/// Output: cycles (counter-clockwise around fluid, clockwise around holes) made of chains and
/// side arcs, the side intervals each cycle runs along, and pieces (an outer cycle and its
/// holes: the connected fluid parts). The topology (chains, arcs, outer cycles) follows from
/// the exact input order alone; only the nesting of a hole in one of several outer cycles is a
/// floating-point point-in-polygon test (limitation noted in face_builder.cpp).

#include "common/core/vec.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace cartwheel::cutcell_detail {

/// One oriented segment, fluid on its left.
struct BuilderSegment {
    Vec2 p = Vec2::Zero();
    Vec2 q = Vec2::Zero();
    std::int64_t start_key = -1;   ///< junction key of p (when not on a side)
    std::int64_t end_key = -1;     ///< junction key of q
    std::int32_t start_event = -1; ///< boundary event index of p
    std::int32_t end_event = -1;   ///< boundary event index of q
    std::int32_t owner = -1;       ///< the caller's id (wall piece)
};

/// A segment end on a side of the rectangle.
struct BuilderEvent {
    std::int32_t segment = -1;
    bool is_start = false;
    std::int8_t side = 0;
    std::int32_t rank = 0; ///< position along the side, ascending coordinate
};

/// A run of a cycle along one side: interval `interval` of that side (intervals numbered in
/// ascending coordinate, 0 to the number of events on the side), from coordinate a to b.
struct BuilderArc {
    std::int32_t cycle = -1;
    std::int8_t side = 0;
    std::int32_t interval = 0;
    double a = 0.0;
    double b = 0.0;
};

struct BuilderCycle {
    std::int32_t first = 0; ///< into FaceBuilder::points
    std::int32_t count = 0;
    double area = 0.0;          ///< signed, relative to the rectangle centre
    Vec2 moment = Vec2::Zero(); ///< integral of (u, v) - centre over the enclosed area
    bool on_boundary = false;   ///< made of chains and arcs
    std::int32_t piece = -1;
    std::uint8_t corners = 0; ///< bit i: rectangle corner i lies on this cycle
};

struct BuilderPiece {
    double area = 0.0;
    Vec2 centroid = Vec2::Zero(); ///< absolute (u, v)
    std::uint8_t corners = 0;
};

/// Reusable builder (its vectors keep their capacity between calls).
class FaceBuilder {
  public:
    /// Starts a new rectangle [lo, hi].
    void reset(const Vec2& lo, const Vec2& hi);
    /// Adds a segment; returns its index.
    std::int32_t add_segment(const BuilderSegment& s);
    /// Declares that segment `segment`'s start (or end) lies on `side` at `rank`; ranks of one
    /// side must be 0 .. n-1 (any call order).
    void add_event(std::int32_t segment, bool is_start, int side, std::int32_t rank);
    /// Builds cycles, arcs and pieces. `fluid_if_no_events`: the status of the rectangle's
    /// boundary when no segment reaches it. Throws std::runtime_error on inconsistent input
    /// (a chain that does not close).
    void build(bool fluid_if_no_events);

    const std::vector<BuilderSegment>& segments() const { return m_segments; }
    const std::vector<BuilderCycle>& cycles() const { return m_cycles; }
    const std::vector<BuilderArc>& arcs() const { return m_arcs; }
    const std::vector<BuilderPiece>& pieces() const { return m_pieces; }
    const std::vector<Vec2>& points() const { return m_points; }
    /// Cycle of each segment.
    const std::vector<std::int32_t>& segment_cycle() const { return m_segment_cycle; }

  private:
    double side_coordinate(int side, const Vec2& x) const { return side % 2 == 0 ? x[0] : x[1]; }
    double side_lo(int side) const { return side % 2 == 0 ? m_lo[0] : m_lo[1]; }
    double side_hi(int side) const { return side % 2 == 0 ? m_hi[0] : m_hi[1]; }
    Vec2 corner(int i) const;
    Vec2 event_point(std::int32_t e) const;
    double interval_end(int side, std::int32_t interval, bool upper) const;
    void add_arc(std::int32_t cycle, int side, std::int32_t interval);
    void close_cycle(std::int32_t cycle);
    void walk_boundary_cycles();
    void walk_loops();
    void make_pieces();

    Vec2 m_lo = Vec2::Zero(), m_hi = Vec2::Zero(), m_centre = Vec2::Zero();
    std::vector<BuilderSegment> m_segments;
    std::vector<BuilderEvent> m_events;
    std::array<std::vector<std::int32_t>, 4> m_side_events;         // by rank
    std::vector<std::pair<std::int64_t, std::int32_t>> m_junctions; // start key -> segment
    std::vector<std::int32_t> m_ccw;       // events in counter-clockwise order
    std::vector<std::int32_t> m_ccw_pos;   // event -> index in m_ccw
    std::vector<std::int32_t> m_chain_end; // start event -> end event of its chain
    std::vector<std::int32_t> m_segment_cycle;
    std::vector<Vec2> m_points;
    std::vector<BuilderCycle> m_cycles;
    std::vector<BuilderArc> m_arcs;
    std::vector<BuilderPiece> m_pieces;
    std::vector<Vec2> m_piece_moments;
};

} // namespace cartwheel::cutcell_detail
