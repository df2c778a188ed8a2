#include "mesher/coplanar_walls.hpp"

#include <cmath>
#include <numeric>

namespace cartwheel {

template <int Dim> void merge_coplanar_walls(std::span<const StoredWall<Dim>> walls,
                                             double cell_size, std::vector<StoredWall<Dim>>& out) {
    struct Group {
        std::size_t index; ///< in out
        Vec<Dim> normal;   ///< of the first piece
        Vec<Dim> point;    ///< the first piece's centroid
        Vec<Dim> moment;   ///< sum of |a| c
        double area;       ///< sum of |a|
    };
    std::vector<Group> groups;
    const double distance = coplanar_tolerance * cell_size;
    for (const StoredWall<Dim>& w : walls) {
        const double area = w.area_vector.norm();
        if (!(area > 0.0)) continue; // a degenerate piece (an edge or corner) carries nothing
        const Vec<Dim> normal = w.area_vector / area;
        Group* match = nullptr;
        for (Group& g : groups) {
            const StoredWall<Dim>& first = out[g.index];
            if (first.region == w.region && first.component == w.component &&
                (normal - g.normal).norm() <= coplanar_tolerance &&
                std::abs(g.normal.dot(w.centroid - g.point)) <= distance) {
                match = &g;
                break;
            }
        }
        if (match == nullptr) {
            groups.push_back({out.size(), normal, w.centroid, area * w.centroid, area});
            out.push_back(w);
            continue;
        }
        StoredWall<Dim>& merged = out[match->index];
        merged.area_vector += w.area_vector;
        match->moment += area * w.centroid;
        match->area += area;
        merged.centroid = match->moment / match->area;
    }
}

template <int Dim> void merge_coplanar_walls(CartesianMesh<Dim>& mesh, const Grid<Dim>& grid) {
    // The walls of every control volume (counting sort by cell, stable).
    const std::size_t cells = mesh.cell_count(), n = mesh.wall_count();
    std::vector<std::size_t> first(cells + 1, 0);
    for (std::int32_t c : mesh.wall_cell) ++first[static_cast<std::size_t>(c) + 1];
    std::partial_sum(first.begin(), first.end(), first.begin());
    std::vector<std::size_t> order(n);
    {
        std::vector<std::size_t> next(first.begin(), first.end() - 1);
        for (std::size_t w = 0; w < n; ++w)
            order[next[static_cast<std::size_t>(mesh.wall_cell[w])]++] = w;
    }
    CartesianMesh<Dim> merged; // only its wall arrays
    merged.wall_cell.reserve(n);
    merged.wall_component.reserve(n);
    merged.wall_area.reserve(n);
    merged.wall_centroid.reserve(n);
    std::vector<StoredWall<Dim>> in, out;
    for (std::size_t c = 0; c < cells; ++c) {
        if (first[c] == first[c + 1]) continue;
        in.clear();
        for (std::size_t k = first[c]; k < first[c + 1]; ++k) {
            const std::size_t w = order[k];
            in.push_back({Vec<Dim>::Map(mesh.wall_area[w].data()),
                          Vec<Dim>::Map(mesh.wall_centroid[w].data()), mesh.wall_component[w], 0});
        }
        out.clear();
        merge_coplanar_walls<Dim>(in, grid.cell_size(mesh.level[c]).maxCoeff(), out);
        for (const StoredWall<Dim>& w : out) {
            merged.wall_cell.push_back(static_cast<std::int32_t>(c));
            merged.wall_component.push_back(w.component);
            Coords<Dim> area, centroid;
            Vec<Dim>::Map(area.data()) = w.area_vector;
            Vec<Dim>::Map(centroid.data()) = w.centroid;
            merged.wall_area.push_back(area);
            merged.wall_centroid.push_back(centroid);
        }
    }
    mesh.wall_cell = std::move(merged.wall_cell);
    mesh.wall_component = std::move(merged.wall_component);
    mesh.wall_area = std::move(merged.wall_area);
    mesh.wall_centroid = std::move(merged.wall_centroid);
}

template void merge_coplanar_walls(std::span<const StoredWall<2>>, double,
                                   std::vector<StoredWall<2>>&);
template void merge_coplanar_walls(std::span<const StoredWall<3>>, double,
                                   std::vector<StoredWall<3>>&);
template void merge_coplanar_walls(CartesianMesh<2>&, const Grid<2>&);
template void merge_coplanar_walls(CartesianMesh<3>&, const Grid<3>&);

} // namespace cartwheel
