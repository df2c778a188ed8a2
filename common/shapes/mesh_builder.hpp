#pragma once
/// \file
/// Internal to common/shapes: accumulation of the vertices and triangles of one closed
/// component, and the stitching of vertex rings about the x axis that every surface of
/// revolution (body, sphere-free noses, flat bases) is made of.
///
/// Ring convention: vertex j of a ring of n vertices at axial station x and radius r sits at
/// the roll angle theta_j = 2 pi j / n, at (x, r cos theta_j, -r sin theta_j): theta grows
/// counter-clockwise seen from the nose (see fins.hpp), and theta = 0 is the +y direction, so
/// every ring has a vertex at roll 0 and, when n is a multiple of 8, at every 45 deg.

#include "common/geometry/surface.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace cartwheel::shapes_detail {

/// Vertices and triangles of one component under construction.
class MeshBuilder {
  public:
    /// Appends a vertex; returns its index.
    std::int32_t add_vertex(const Vec3& p);
    /// Appends the triangle (a, b, c); its normal (b - a) x (c - a) must point outward.
    void add_triangle(std::int32_t a, std::int32_t b, std::int32_t c);
    /// Appends the planar quad (a, b, c, d), counter-clockwise seen from outside, as the two
    /// triangles (a, b, c) and (a, c, d).
    void add_quad(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d);

    std::vector<Vec3>& vertices() { return m_vertices; }
    const std::vector<Vec3>& vertices() const { return m_vertices; }
    std::size_t triangle_count() const { return m_triangles.size(); }

    /// The surface as one component named `name` (tag 1).
    Triangulation finish(const std::string& name) const;

  private:
    std::vector<Vec3> m_vertices;
    std::vector<Triangulation::Facet> m_triangles;
};

/// (cos theta, sin theta) of theta = 2 pi j / n, exact at quarter turns (so roll 90 deg gives
/// exactly -z and symmetric components stay symmetric to the last bit).
Vec2 turn_cos_sin(long j, long n);

/// Right-handed rotation by `angle_deg` about the unit vector `axis` (Eigen::AngleAxisd).
Eigen::Matrix3d rotation_matrix(const Vec3& axis, double angle_deg);
/// pivot + rotation (p - pivot): the one formula every rigid motion of shapes/ uses, so that
/// rebuilding a rotated component and rotating a built one agree to the last bit.
inline Vec3 rotate_about(const Eigen::Matrix3d& rotation, const Vec3& pivot, const Vec3& p) {
    return pivot + rotation * (p - pivot);
}

/// A ring of `count` consecutive vertices starting at `first`; count 1 is a point on the axis.
struct Ring {
    std::int32_t first = 0;
    int count = 1;
};

/// Adds a ring at station x, radius r (count 1 adds the axis point (x, 0, 0) whatever r).
Ring add_ring(MeshBuilder& mesh, double x, double r, int count);

/// Triangulates the band between rings `a` and `b` (any counts; count 1 gives a fan), the
/// vertices of both advancing by roll angle. The meridian profile runs from `a` to `b` with
/// the body on its right in the (x, r) half-plane (tip to base: nose, cylinder, base disk), so
/// the triangles face outward.
void stitch_rings(MeshBuilder& mesh, const Ring& a, const Ring& b);

/// The vertex count of a ring of radius r on a body whose full rings (radius `full_radius`)
/// have `full_count` vertices: the smallest full_count / 2^m (m >= 0, exact division, at least
/// 3) that is not less than full_count r / full_radius, so that edges stay between half and
/// one full-ring edge and rings nest two-to-one toward a pole.
int ring_count_for_radius(double r, double full_radius, int full_count);

} // namespace cartwheel::shapes_detail
