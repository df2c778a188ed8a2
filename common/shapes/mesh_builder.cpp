#include "common/shapes/mesh_builder.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cartwheel::shapes_detail {

std::int32_t MeshBuilder::add_vertex(const Vec3& p) {
    m_vertices.push_back(p);
    return static_cast<std::int32_t>(m_vertices.size() - 1);
}

void MeshBuilder::add_triangle(std::int32_t a, std::int32_t b, std::int32_t c) {
    m_triangles.push_back({a, b, c});
}

void MeshBuilder::add_quad(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
    add_triangle(a, b, c);
    add_triangle(a, c, d);
}

Triangulation MeshBuilder::finish(const std::string& name) const {
    Triangulation t;
    t.vertices = m_vertices;
    t.facets = m_triangles;
    t.facet_component.assign(m_triangles.size(), 0);
    t.components.push_back(Component{1, name});
    return t;
}

Eigen::Matrix3d rotation_matrix(const Vec3& axis, double angle_deg) {
    return Eigen::AngleAxisd(angle_deg * std::numbers::pi / 180.0, axis).toRotationMatrix();
}

Vec2 turn_cos_sin(long j, long n) {
    const long k = ((j % n) + n) % n;
    if ((4 * k) % n == 0) {
        switch ((4 * k) / n) {
        case 0:
            return Vec2(1.0, 0.0);
        case 1:
            return Vec2(0.0, 1.0);
        case 2:
            return Vec2(-1.0, 0.0);
        default:
            return Vec2(0.0, -1.0);
        }
    }
    const double theta = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    return Vec2(std::cos(theta), std::sin(theta));
}

Ring add_ring(MeshBuilder& mesh, double x, double r, int count) {
    if (count < 1) throw std::logic_error("add_ring: count must be at least 1");
    Ring ring{static_cast<std::int32_t>(mesh.vertices().size()), count};
    if (count == 1) {
        mesh.add_vertex(Vec3(x, 0.0, 0.0));
        return ring;
    }
    for (int j = 0; j < count; ++j) {
        const Vec2 cs = turn_cos_sin(j, count);
        mesh.add_vertex(Vec3(x, r * cs.x(), -r * cs.y()));
    }
    return ring;
}

void stitch_rings(MeshBuilder& mesh, const Ring& a, const Ring& b) {
    auto va = [&](int i) { return a.first + (i % a.count); };
    auto vb = [&](int j) { return b.first + (j % b.count); };
    if (a.count == 1 && b.count == 1) throw std::logic_error("stitch_rings: two axis points");
    if (a.count == 1) {
        for (int j = 0; j < b.count; ++j) mesh.add_triangle(va(0), vb(j), vb(j + 1));
        return;
    }
    if (b.count == 1) {
        for (int i = 0; i < a.count; ++i) mesh.add_triangle(va(i), vb(0), va(i + 1));
        return;
    }
    // Advance whichever ring's next vertex comes first in roll angle; the comparison
    // (i + 1) / na <= (j + 1) / nb is done in integers so that coincident angles (rings that
    // nest two-to-one) tie exactly and the band has no sliver.
    const auto na = static_cast<long>(a.count);
    const auto nb = static_cast<long>(b.count);
    long i = 0;
    long j = 0;
    while (i < na || j < nb) {
        const bool advance_a = i < na && (j == nb || (i + 1) * nb <= (j + 1) * na);
        if (advance_a) {
            mesh.add_triangle(va(static_cast<int>(i)), vb(static_cast<int>(j)),
                              va(static_cast<int>(i + 1)));
            ++i;
        } else {
            mesh.add_triangle(va(static_cast<int>(i)), vb(static_cast<int>(j)),
                              vb(static_cast<int>(j + 1)));
            ++j;
        }
    }
}

int ring_count_for_radius(double r, double full_radius, int full_count) {
    const double target = full_count * r / full_radius;
    int count = full_count;
    // Halve while the halved ring (an exact integer count) still has at least `target`.
    while (count % 2 == 0 && count / 2 >= 3 && static_cast<double>(count / 2) >= target) count /= 2;
    return count;
}

} // namespace cartwheel::shapes_detail
