#include "common/shapes/solids.hpp"

#include "common/shapes/mesh_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace cartwheel {

namespace {

using shapes_detail::MeshBuilder;

/// The 12 vertices of the regular icosahedron (0, +-1, +-phi) and cyclic permutations, on the
/// unit sphere.
std::array<Vec3, 12> icosahedron_vertices() {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::array<Vec3, 12> v;
    int k = 0;
    for (double a : {-1.0, 1.0})
        for (double b : {-phi, phi}) {
            v[k++] = Vec3(0.0, a, b).normalized();
            v[k++] = Vec3(a, b, 0.0).normalized();
            v[k++] = Vec3(b, 0.0, a).normalized();
        }
    return v;
}

/// The 20 faces: the vertex triples that are pairwise neighbours (edge length 2 before
/// normalisation, the shortest distance), oriented so that the normal points away from the
/// centre. Deriving them avoids a hand-typed table whose one wrong entry would be a hole.
std::vector<std::array<int, 3>> icosahedron_faces(const std::array<Vec3, 12>& v) {
    double shortest = (v[0] - v[1]).squaredNorm();
    for (int i = 0; i < 12; ++i)
        for (int j = i + 1; j < 12; ++j) shortest = std::min(shortest, (v[i] - v[j]).squaredNorm());
    auto adjacent = [&](int i, int j) {
        return std::abs((v[i] - v[j]).squaredNorm() - shortest) < 1e-9;
    };
    std::vector<std::array<int, 3>> faces;
    for (int i = 0; i < 12; ++i)
        for (int j = i + 1; j < 12; ++j)
            for (int k = j + 1; k < 12; ++k) {
                if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
                const Vec3 n = (v[j] - v[i]).cross(v[k] - v[i]);
                if (n.dot(v[i] + v[j] + v[k]) > 0.0)
                    faces.push_back({i, j, k});
                else
                    faces.push_back({i, k, j});
            }
    if (faces.size() != 20) throw std::logic_error("icosahedron: expected 20 faces");
    return faces;
}

} // namespace

Triangulation make_sphere(const SphereSpec& spec) {
    if (!(spec.radius > 0.0) || spec.subdivisions < 0 || spec.subdivisions > 8)
        throw std::logic_error("make_sphere: radius must be > 0, subdivisions in [0, 8]");
    const std::array<Vec3, 12> ico = icosahedron_vertices();
    std::vector<Vec3> unit(ico.begin(), ico.end());
    std::vector<std::array<int, 3>> faces = icosahedron_faces(ico);

    // Halve every edge: the midpoint of an edge is made once (keyed by its end points) so
    // the two faces sharing the edge share the new vertex and the surface stays closed.
    for (int level = 0; level < spec.subdivisions; ++level) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            const std::pair<int, int> key = a < b ? std::pair{a, b} : std::pair{b, a};
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            unit.push_back((unit[a] + unit[b]).normalized());
            const int index = static_cast<int>(unit.size() - 1);
            midpoint.emplace(key, index);
            return index;
        };
        std::vector<std::array<int, 3>> finer;
        finer.reserve(faces.size() * 4);
        for (const auto& f : faces) {
            const int ab = mid(f[0], f[1]);
            const int bc = mid(f[1], f[2]);
            const int ca = mid(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({ab, f[1], bc});
            finer.push_back({ca, bc, f[2]});
            finer.push_back({ab, bc, ca});
        }
        faces = std::move(finer);
    }

    MeshBuilder mesh;
    for (const Vec3& u : unit) mesh.add_vertex(spec.centre + spec.radius * u);
    for (const auto& f : faces) mesh.add_triangle(f[0], f[1], f[2]);
    return mesh.finish(spec.name);
}

} // namespace cartwheel
