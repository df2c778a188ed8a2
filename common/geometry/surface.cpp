#include "common/geometry/surface.hpp"

#include "common/core/error.hpp"

#include <limits>

#include <fmt/format.h>

namespace cartwheel {

template <int Dim> int Surface<Dim>::find_component(const std::string& name) const {
    for (std::size_t i = 0; i < components.size(); ++i)
        if (components[i].name == name) return static_cast<int>(i);
    return -1;
}

template <int Dim> void Surface<Dim>::append(const Surface& other) {
    for (const Component& c : other.components)
        if (find_component(c.name) >= 0)
            throw InputError(fmt::format("component name '{}' is used twice", c.name));
    const auto vertex_offset = static_cast<std::int32_t>(vertices.size());
    const auto component_offset = static_cast<std::int32_t>(components.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const Facet& f : other.facets) {
        Facet g = f;
        for (auto& v : g) v += vertex_offset;
        facets.push_back(g);
    }
    for (std::int32_t c : other.facet_component) facet_component.push_back(c + component_offset);
    components.insert(components.end(), other.components.begin(), other.components.end());
}

namespace {

/// Neumaier's compensated sum: the enclosed volume is a sum of many terms of both signs,
/// and the mesher checks fluid + body volume against the box to 1e-10.
struct CompensatedSum {
    double sum = 0.0;
    double carry = 0.0;
    void add(double x) {
        const double t = sum + x;
        if (std::abs(sum) >= std::abs(x))
            carry += (sum - t) + x;
        else
            carry += (x - t) + sum;
        sum = t;
    }
    double value() const { return sum + carry; }
};

} // namespace

template <int Dim> double enclosed_volume(const Surface<Dim>& surface, int component) {
    // Relative to a vertex of the surface: the terms stay small when the body sits far from
    // the origin, and the sum of a closed surface does not depend on the origin.
    std::size_t first = 0;
    while (first < surface.facets.size() && component >= 0 &&
           surface.facet_component[first] != component)
        ++first;
    if (first == surface.facets.size()) return 0.0;
    const Vec<Dim> origin = surface.vertices[surface.facets[first][0]];
    CompensatedSum total;
    for (std::size_t i = 0; i < surface.facets.size(); ++i) {
        if (component >= 0 && surface.facet_component[i] != component) continue;
        const auto& f = surface.facets[i];
        if constexpr (Dim == 3) {
            const Vec3 a = surface.vertices[f[0]] - origin;
            const Vec3 b = surface.vertices[f[1]] - origin;
            const Vec3 c = surface.vertices[f[2]] - origin;
            total.add(a.dot(b.cross(c)) / 6.0);
        } else {
            const Vec2 a = surface.vertices[f[0]] - origin;
            const Vec2 b = surface.vertices[f[1]] - origin;
            total.add((a.x() * b.y() - a.y() * b.x()) / 2.0);
        }
    }
    return total.value();
}

template <int Dim> Bounds<Dim> bounds(const Surface<Dim>& surface) {
    Bounds<Dim> b;
    b.lo.setConstant(std::numeric_limits<double>::infinity());
    b.hi.setConstant(-std::numeric_limits<double>::infinity());
    for (const auto& f : surface.facets)
        for (auto v : f) {
            b.lo = b.lo.cwiseMin(surface.vertices[v]);
            b.hi = b.hi.cwiseMax(surface.vertices[v]);
        }
    return b;
}

template struct Surface<2>;
template struct Surface<3>;
template double enclosed_volume(const Surface<2>&, int);
template double enclosed_volume(const Surface<3>&, int);
template Bounds<2> bounds(const Surface<2>&);
template Bounds<3> bounds(const Surface<3>&);

} // namespace cartwheel
