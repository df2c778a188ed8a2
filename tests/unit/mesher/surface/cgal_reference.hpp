#pragma once
// Independent references for the mesher/surface tests, computed with CGAL directly (not
// through the code under test): volumes and areas of intersections, exact sides of points.
#include "common/geometry/surface.hpp"

#include <memory>

namespace cartwheel::test {

/// Volume of the intersection of the volumes bounded by `a` and `b` (each closed shells that
/// do not overlap among themselves), by CGAL's corefine_and_compute_intersection.
double intersection_volume(const Triangulation& a, const Triangulation& b);

/// Area of the intersection of the regions bounded by `a` and `b` (one loop each), exact
/// (Polygon_set_2, exact kernel), rounded at the end.
double intersection_area(const Polyline& a, const Polyline& b);

/// Exact side of points with respect to a closed triangulation (CGAL Side_of_triangle_mesh,
/// exact predicates): +1 inside, 0 on the boundary, -1 outside. Inside any shell counts.
class ExactSide3 {
  public:
    explicit ExactSide3(const Triangulation& surface);
    ~ExactSide3();
    int side(const Vec3& p) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Exact side of a point with respect to a polyline of closed loops (CGAL bounded_side_2):
/// +1 inside some loop, 0 on a loop, -1 outside all.
int exact_side_2(const Polyline& surface, const Vec2& p);

} // namespace cartwheel::test
