// weld_shells: which input vertices of overlapping shells lie within round-off of each other,
// to be made one point before the Booleans (rounding_repair.hpp).
#include "mesher/surface/rounding_repair.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace cartwheel::surface_detail {

namespace {

/// Cell of the hash grid (side `h`) holding `p`.
template <int Dim> std::array<std::int64_t, Dim> cell_of(const Vec<Dim>& p, double h) {
    std::array<std::int64_t, Dim> c{};
    for (int d = 0; d < Dim; ++d) c[d] = static_cast<std::int64_t>(std::floor(p[d] / h));
    return c;
}

template <int Dim> struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, Dim>& c) const {
        std::size_t h = 0;
        for (std::int64_t k : c) h = h * 1000003u ^ std::hash<std::int64_t>()(k);
        return h;
    }
};

} // namespace

template <int Dim>
WeldReport weld_shells(const Surface<Dim>& surface, const ShellSet<Dim>& shells,
                       const std::vector<std::int32_t>& group,
                       const std::vector<std::vector<std::int32_t>>& neighbours) {
    WeldReport report;
    // The shell of each vertex of the group (a vertex belongs to one shell: shells are
    // connected through shared vertices), and the group's largest coordinate.
    std::vector<std::int32_t> shell_of(surface.vertices.size(), -1);
    double scale = 0.0;
    for (std::int32_t sh : group)
        for (std::int32_t f : shells.shell_facets[sh])
            for (std::int32_t v : surface.facets[f]) {
                shell_of[v] = sh;
                scale = std::max(scale, surface.vertices[v].cwiseAbs().maxCoeff());
            }
    const double tol = snap_ulps * std::numeric_limits<double>::epsilon() * scale;
    if (!(tol > 0.0)) return report;
    // Only a vertex within `tol` of the box of an overlapping shell can weld (RM-1: the fins'
    // vertices and the few body vertices near the fins, not the whole body); the others are
    // left out of the grid.
    const auto n_vertices = static_cast<std::int32_t>(surface.vertices.size());
    const auto near_box = [&](const Vec<Dim>& p, const Bounds<Dim>& box) {
        for (int d = 0; d < Dim; ++d)
            if (p[d] < box.lo[d] - tol || p[d] > box.hi[d] + tol) return false;
        return true;
    };
    std::unordered_map<std::array<std::int64_t, Dim>, std::vector<std::int32_t>, CellHash<Dim>>
        grid;
    for (std::int32_t v = 0; v < n_vertices; ++v) {
        if (shell_of[v] < 0) continue;
        bool candidate = false;
        for (std::int32_t other : neighbours[shell_of[v]])
            if (near_box(surface.vertices[v], shells.shell_bounds[other])) candidate = true;
        if (candidate)
            grid[cell_of<Dim>(surface.vertices[v], tol)].push_back(v);
        else
            shell_of[v] = -1;
    }

    const auto overlapping = [&](std::int32_t a, std::int32_t b) {
        const auto& n = neighbours[a];
        return std::find(n.begin(), n.end(), b) != n.end();
    };
    // Vertices in increasing index; each takes the coordinates of the lowest-indexed vertex of
    // an overlapping shell within `tol` of it that has not moved itself (targets have lower
    // indices than the vertices moved onto them, so no point is both, and every move is
    // within `tol`).
    std::vector<char> moved(surface.vertices.size(), 0);
    for (std::int32_t v = 0; v < n_vertices; ++v) {
        const std::int32_t sh = shell_of[v];
        if (sh < 0) continue;
        const Vec<Dim> p = surface.vertices[v];
        const auto c = cell_of<Dim>(p, tol);
        std::int32_t best = -1;
        std::array<std::int64_t, Dim> n{};
        const int cells = Dim == 3 ? 27 : 9;
        for (int k = 0; k < cells; ++k) {
            int rest = k;
            for (int d = 0; d < Dim; ++d) {
                n[d] = c[d] + rest % 3 - 1;
                rest /= 3;
            }
            const auto it = grid.find(n);
            if (it == grid.end()) continue;
            for (std::int32_t u : it->second) {
                if (u >= v || moved[u] || (best >= 0 && u >= best)) continue;
                const std::int32_t su = shell_of[u];
                if (su == sh || !overlapping(su, sh)) continue;
                const double d = (surface.vertices[u] - p).cwiseAbs().maxCoeff();
                if (d <= tol) best = u;
            }
        }
        if (best < 0) continue;
        const double d = (surface.vertices[best] - p).cwiseAbs().maxCoeff();
        if (d == 0.0) continue;
        report.moves.emplace_back(v, best);
        moved[v] = 1;
        report.largest = std::max(report.largest, d);
    }
    return report;
}

template WeldReport weld_shells(const Surface<2>&, const ShellSet<2>&,
                                const std::vector<std::int32_t>&,
                                const std::vector<std::vector<std::int32_t>>&);
template WeldReport weld_shells(const Surface<3>&, const ShellSet<3>&,
                                const std::vector<std::int32_t>&,
                                const std::vector<std::vector<std::int32_t>>&);

} // namespace cartwheel::surface_detail
