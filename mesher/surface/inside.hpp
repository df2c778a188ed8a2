#pragma once
/// \file
/// Step 5 of the mesher (docs/mesher.md): is a point inside the body? Point classifiers for a
/// closed surface, used to decide uncut octree leaves (one query per connected set of uncut
/// leaves, the rest by flood fill).
///
/// "Inside" is inside the union of the closed shells: a point is inside if it is inside any
/// shell, so the surface need not have been through surface_union (overlapping components
/// are fine). Shells are found by shared sides (mesher/surface/shells.hpp); the surface must
/// pass check_surface (closed, outward-oriented shells).
///
/// 3D (InsideTest3): ray parity with Embree 3. Each ray collects every crossing (an Embree
/// intersect filter rejects each hit so traversal goes on); per shell it counts exits minus
/// entries from the facet orientation, which is 1 inside and 0 outside for a closed outward
/// shell. A ray is *rejected* (its vote not counted) when that count is neither 0 nor 1, or
/// when a crossing lies within the float tolerance of a facet edge, or the point lies within
/// it of a facet's plane at the crossing: there Embree's single-precision arithmetic could
/// have missed or doubled a crossing. Rays run in fixed, irrational-ish directions (never
/// along an axis or a lattice diagonal); rejected rays are replaced from the same fixed list.
/// The float tolerance is 64 float ulps of the scene's extent, about 7.6e-5 for RM-1 (length
/// 20): points nearer than that to the surface come back uncertain.
///
/// 2D (InsideTest2): exact crossing parity along +x with CGAL's exact orientation predicate
/// and the half-open rule on vertex heights; always certain except exactly on the boundary.
///
/// Both are thread safe for queries; the batch versions run in parallel with TBB.

#include "common/geometry/surface.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace cartwheel {

/// The answer for one point.
struct InsideVote {
    /// The decision: the majority of the counted rays; false if no ray could be counted (the
    /// point is on the surface, to the classifier's tolerance), false on a tie.
    bool inside = false;
    /// True if `rays` rays were counted and all agree. If false the point is near (or on) the
    /// surface: the caller should decide it from its neighbours (flood fill) or refine.
    bool certain = false;
    std::uint8_t rays_inside = 0;   ///< counted rays that found the point inside
    std::uint8_t rays_outside = 0;  ///< counted rays that found it outside
    std::uint8_t rays_rejected = 0; ///< rays not counted (see the file comment)
};

/// Settings of InsideTest3.
struct InsideOptions {
    /// Counted rays wanted per point, in [1, 15]; odd avoids ties. A point is certain only
    /// if this many rays were counted and agree.
    int rays = 3;
    /// Rays tried at most per point (rejected ones are replaced), in [rays, 15].
    int max_rays = 9;
};

/// Inside/outside of a closed triangulated surface by Embree ray parity (see the file
/// comment). Owns its Embree device and scene (built in the constructor, O(n log n)); the
/// surface is copied (in a frame centred on its bounding box), so `surface` need not outlive
/// the test. Throws std::runtime_error on an Embree error (its code and message), InputError
/// if `surface` has no facets or invalid options. Move-only.
class InsideTest3 {
  public:
    explicit InsideTest3(const Triangulation& surface, InsideOptions options = {});
    ~InsideTest3();
    InsideTest3(InsideTest3&&) noexcept;
    InsideTest3& operator=(InsideTest3&&) noexcept;
    InsideTest3(const InsideTest3&) = delete;
    InsideTest3& operator=(const InsideTest3&) = delete;

    /// The vote for `point` (geometry units, the surface's frame).
    InsideVote classify(const Vec3& point) const;
    /// classify(point).inside.
    bool inside(const Vec3& point) const;
    /// The votes for many points, in parallel (TBB, the current arena's threads); result i is
    /// for points[i].
    std::vector<InsideVote> classify(std::span<const Vec3> points) const;
    /// Number of closed shells (one Embree geometry each).
    std::size_t shell_count() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Inside/outside of a closed polyline by exact crossing parity (see the file comment). The
/// polyline is copied. Throws InputError if it has no facets. Move-only.
class InsideTest2 {
  public:
    explicit InsideTest2(const Polyline& surface);
    ~InsideTest2();
    InsideTest2(InsideTest2&&) noexcept;
    InsideTest2& operator=(InsideTest2&&) noexcept;
    InsideTest2(const InsideTest2&) = delete;
    InsideTest2& operator=(const InsideTest2&) = delete;

    /// The answer for `point`: exact; one "ray" (inside or outside, certain), or, for a point
    /// exactly on a segment, rays_rejected = 1, inside = false, certain = false.
    InsideVote classify(const Vec2& point) const;
    /// classify(point).inside.
    bool inside(const Vec2& point) const;
    /// The answers for many points, in parallel (TBB); result i is for points[i].
    std::vector<InsideVote> classify(std::span<const Vec2> points) const;
    /// Number of closed shells (loops).
    std::size_t shell_count() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace cartwheel
