// InsideTest2: exact crossing parity along the ray from the point toward +x.
//
// A segment counts as crossed when its end heights straddle the point's height by the
// half-open rule (one end above, the other at or below: a vertex at the point's height is
// counted once for the two segments meeting there, and a horizontal segment never) and the
// point lies to the left of it, upward; CGAL's orientation predicate on the double
// coordinates is exact. Segments are bucketed by height so a query looks only at those whose
// height range contains the point's: exact too, since the bucket of a height is a monotone
// function of it.
#include "mesher/surface/inside.hpp"

#include "common/core/error.hpp"
#include "mesher/surface/fp_environment.hpp"
#include "mesher/surface/shells.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

struct Segment {
    Point a, b;
    std::int32_t shell = 0;
};

} // namespace

struct InsideTest2::Impl {
    std::vector<Segment> segments;
    std::size_t shells = 0;
    double y_lo = 0.0, y_hi = 0.0, bin_height = 1.0;
    std::vector<std::vector<std::int32_t>> bins; ///< segment indices, sorted by shell

    std::size_t bin_of(double y) const {
        const double k = std::floor((y - y_lo) / bin_height);
        return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(bins.size() - 1)));
    }

    InsideVote vote(const Vec2& point) const {
        InsideVote v;
        if (point.y() < y_lo || point.y() > y_hi) {
            v.rays_outside = 1;
            v.certain = true;
            return v;
        }
        const Point p(point.x(), point.y());
        const auto& bin = bins[bin_of(point.y())];
        bool inside = false;
        std::size_t i = 0;
        while (i < bin.size()) {
            const std::int32_t shell = segments[static_cast<std::size_t>(bin[i])].shell;
            bool odd = false;
            for (; i < bin.size() && segments[static_cast<std::size_t>(bin[i])].shell == shell;
                 ++i) {
                const Segment& s = segments[static_cast<std::size_t>(bin[i])];
                const double ya = s.a.y(), yb = s.b.y();
                if (std::min(ya, yb) <= p.y() && p.y() <= std::max(ya, yb) &&
                    CGAL::collinear(s.a, s.b, p) &&
                    CGAL::collinear_are_ordered_along_line(s.a, p, s.b)) {
                    v.rays_rejected = 1; // on the boundary
                    return v;
                }
                if ((ya > p.y()) == (yb > p.y())) continue;
                const Point& lower = ya < yb ? s.a : s.b;
                const Point& upper = ya < yb ? s.b : s.a;
                if (CGAL::orientation(lower, upper, p) == CGAL::LEFT_TURN) odd = !odd;
            }
            inside = inside || odd;
        }
        v.inside = inside;
        v.certain = true;
        (inside ? v.rays_inside : v.rays_outside) = 1;
        return v;
    }
};

InsideTest2::InsideTest2(const Polyline& surface) : m_impl(std::make_unique<Impl>()) {
    if (surface.facets.empty()) throw InputError("inside test: the polyline has no segments");
    Impl& m = *m_impl;
    const ShellSet<2> shells = find_shells(surface);
    m.shells = shells.size();
    for (std::size_t sh = 0; sh < shells.size(); ++sh)
        for (std::int32_t f : shells.shell_facets[sh]) {
            const Vec2& a = surface.vertices[surface.facets[f][0]];
            const Vec2& b = surface.vertices[surface.facets[f][1]];
            m.segments.push_back(
                {Point(a.x(), a.y()), Point(b.x(), b.y()), static_cast<std::int32_t>(sh)});
        }
    const Bounds<2> box = bounds(surface);
    m.y_lo = box.lo.y();
    m.y_hi = box.hi.y();
    const std::size_t count = std::max<std::size_t>(1, m.segments.size() / 4);
    m.bin_height = std::max((m.y_hi - m.y_lo) / static_cast<double>(count), 1e-300);
    m.bins.resize(count);
    // Segments in shell order, so each bin is sorted by shell.
    for (std::size_t i = 0; i < m.segments.size(); ++i) {
        const double ya = m.segments[i].a.y(), yb = m.segments[i].b.y();
        for (std::size_t k = m.bin_of(std::min(ya, yb)); k <= m.bin_of(std::max(ya, yb)); ++k)
            m.bins[k].push_back(static_cast<std::int32_t>(i));
    }
}

InsideTest2::~InsideTest2() = default;
InsideTest2::InsideTest2(InsideTest2&&) noexcept = default;
InsideTest2& InsideTest2::operator=(InsideTest2&&) noexcept = default;

InsideVote InsideTest2::classify(const Vec2& point) const {
    surface_detail::ScopedLibraryFpEnv fp(surface_detail::Denormals::keep);
    return m_impl->vote(point);
}

bool InsideTest2::inside(const Vec2& point) const { return classify(point).inside; }

std::vector<InsideVote> InsideTest2::classify(std::span<const Vec2> points) const {
    std::vector<InsideVote> votes(points.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          // CGAL's filters, per thread (the FP environment is per thread).
                          surface_detail::ScopedLibraryFpEnv fp(surface_detail::Denormals::keep);
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                              votes[i] = m_impl->vote(points[i]);
                      });
    return votes;
}

std::size_t InsideTest2::shell_count() const { return m_impl->shells; }

} // namespace cartwheel
