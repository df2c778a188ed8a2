#include "tests/unit/geometry/test_shapes.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace cartwheel::test {

Triangulation make_cube(const Vec3& lo, double size, const std::string& name, int tag) {
    Triangulation s;
    const int corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    for (const auto& c : corners) s.vertices.push_back(lo + size * Vec3(c[0], c[1], c[2]));
    s.facets = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
    s.facet_component.assign(s.facets.size(), 0);
    s.components.push_back(Component{tag, name});
    return s;
}

Triangulation make_icosphere(int levels, double radius, const Vec3& centre,
                             const std::string& name) {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> v = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                           {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                           {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
    for (auto& p : v) p.normalize();
    std::vector<Triangulation::Facet> f = {
        {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<int, int>, int> midpoint;
        auto middle = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            v.push_back((v[a] + v[b]).normalized());
            const int index = static_cast<int>(v.size()) - 1;
            midpoint.emplace(key, index);
            return index;
        };
        std::vector<Triangulation::Facet> finer;
        for (const auto& t : f) {
            const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
            finer.push_back({t[0], ab, ca});
            finer.push_back({t[1], bc, ab});
            finer.push_back({t[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        f = std::move(finer);
    }
    Triangulation s;
    for (const auto& p : v) s.vertices.push_back(centre + radius * p);
    s.facets = std::move(f);
    s.facet_component.assign(s.facets.size(), 0);
    s.components.push_back(Component{1, name});
    return s;
}

Polyline make_polygon(int n, double radius, const Vec2& centre, const std::string& name, int tag) {
    Polyline s;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        s.vertices.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
        s.facets.push_back({i, (i + 1) % n});
    }
    s.facet_component.assign(s.facets.size(), 0);
    s.components.push_back(Component{tag, name});
    return s;
}

} // namespace cartwheel::test
