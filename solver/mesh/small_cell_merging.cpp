#include "solver/mesh/small_cell_merging.hpp"

#include "common/core/disjoint_sets.hpp"
#include "common/mesh/grid.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace cartwheel {

namespace {
/// Face apertures within this fraction of a small cell's widest tie with it.
constexpr double tie_tolerance = 1e-9;
} // namespace

template <int Dim> CellMerging small_cell_merging(const CartesianMesh<Dim>& mesh,
                                                  const FlowLevel<Dim>& fine, double fraction) {
    if (!(fraction >= 0.0) || fraction >= 1.0)
        throw std::invalid_argument("small_cell_merging: the volume fraction must be in [0, 1)");
    const std::size_t n = mesh.cell_count();
    if (fine.cell_count() != n)
        throw std::invalid_argument("small_cell_merging: the level is not the mesh's unmerged one");
    CellMerging m;
    if (fraction == 0.0) return m;

    const Grid<Dim> grid = grid_of(mesh);
    std::vector<double> box_volume(64, 0.0);
    for (std::size_t l = 0; l < box_volume.size(); ++l)
        box_volume[l] = grid.cell_size(int(l)).prod();
    std::vector<char> small(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        small[i] =
            (mesh.flags[i] & cell_cut) && mesh.volume[i] < fraction * box_volume[mesh.level[i]];

    // Each small cell's hosts: the neighbours across its interior faces of largest aperture,
    // all of them where several tie (to tie_tolerance, relative): a symmetric cut (a cell on
    // the diagonal of a symmetric body) has equal faces on two axes, and choosing one of them
    // would break the mesh's symmetry (1.5% in C_N on a body of revolution between rolls of 0
    // and 90 deg: docs/unsteady.md, "Sequential statics").
    std::vector<double> widest(n, 0.0);
    for (std::size_t f = 0; f < fine.face_count(); ++f) {
        const double a = fine.face_area[f].norm();
        for (const std::int32_t cell : fine.face_cells[f]) {
            const auto c = static_cast<std::size_t>(cell);
            if (small[c]) widest[c] = std::max(widest[c], a);
        }
    }
    DisjointSets sets(n);
    for (std::size_t f = 0; f < fine.face_count(); ++f) {
        const double a = fine.face_area[f].norm();
        const auto [p, q] = fine.face_cells[f];
        for (const auto& [cell, other] : {std::pair{p, q}, std::pair{q, p}}) {
            const auto c = static_cast<std::size_t>(cell);
            if (small[c] && widest[c] > 0.0 && a >= (1.0 - tie_tolerance) * widest[c])
                sets.unite(cell, other);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        m.small_cells += small[i] ? 1 : 0;
        m.isolated += small[i] && !(widest[i] > 0.0) ? 1 : 0;
    }

    const auto root_of = [&](std::size_t i) {
        return static_cast<std::size_t>(sets.find(static_cast<std::int32_t>(i)));
    };
    // Representative of each set: its largest cell (the lowest index among equals).
    std::vector<std::size_t> largest(n);
    std::iota(largest.begin(), largest.end(), 0u);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t& best = largest[root_of(i)];
        if (mesh.volume[i] > mesh.volume[best] || (mesh.volume[i] == mesh.volume[best] && i < best))
            best = i;
    }
    std::vector<std::int32_t> index(n, -1);
    for (std::size_t i = 0; i < n; ++i)
        if (largest[root_of(i)] == i) {
            index[i] = static_cast<std::int32_t>(m.representative.size());
            m.representative.push_back(static_cast<std::int32_t>(i));
        }
    if (m.representative.size() == n) {
        m.representative.clear();
        return m; // nothing merged
    }
    m.control_volume.resize(n);
    std::vector<double> volume(m.representative.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        m.control_volume[i] = index[largest[root_of(i)]];
        volume[static_cast<std::size_t>(m.control_volume[i])] += mesh.volume[i];
    }
    for (std::size_t c = 0; c < volume.size(); ++c) {
        const auto r = static_cast<std::size_t>(m.representative[c]);
        m.small_volumes += small[r] && volume[c] < fraction * box_volume[mesh.level[r]] ? 1 : 0;
    }
    m.merged_cells = n - m.representative.size();
    return m;
}

template <int Dim> FlowLevel<Dim> merge_cells(FlowLevel<Dim> fine, const CellMerging& merging) {
    if (merging.control_volume.empty()) return fine;
    const auto& cv = merging.control_volume;
    if (cv.size() != fine.cell_count())
        throw std::invalid_argument("merge_cells: the merging is not of this level");
    const std::size_t count = merging.representative.size();
    FlowLevel<Dim> out;
    out.volume.assign(count, 0.0);
    out.centroid.assign(count, Vec<Dim>::Zero());
    out.refinement_level.resize(count);
    for (std::size_t i = 0; i < fine.cell_count(); ++i) {
        const auto c = static_cast<std::size_t>(cv[i]);
        out.volume[c] += fine.volume[i];
        out.centroid[c] += fine.volume[i] * fine.centroid[i];
    }
    for (std::size_t c = 0; c < count; ++c) {
        const auto r = static_cast<std::size_t>(merging.representative[c]);
        out.centroid[c] =
            out.volume[c] > 0.0 ? Vec<Dim>(out.centroid[c] / out.volume[c]) : fine.centroid[r];
        out.refinement_level[c] = fine.refinement_level[r];
    }
    const auto renumber = [&](std::int32_t i) { return cv[static_cast<std::size_t>(i)]; };
    for (std::size_t f = 0; f < fine.face_count(); ++f) {
        const std::int32_t a = renumber(fine.face_cells[f][0]);
        const std::int32_t b = renumber(fine.face_cells[f][1]);
        if (a == b) continue; // inside one control volume
        out.face_cells.push_back({a, b});
        out.face_area.push_back(fine.face_area[f]);
        out.face_centroid.push_back(fine.face_centroid[f]);
        out.face_moment.push_back(fine.face_moment[f]);
    }
    out.boundary_cell.resize(fine.boundary_count());
    std::transform(fine.boundary_cell.begin(), fine.boundary_cell.end(), out.boundary_cell.begin(),
                   renumber);
    out.boundary_side = std::move(fine.boundary_side);
    out.boundary_area = std::move(fine.boundary_area);
    out.boundary_centroid = std::move(fine.boundary_centroid);
    out.boundary_moment = std::move(fine.boundary_moment);
    out.wall_cell.resize(fine.wall_count());
    std::transform(fine.wall_cell.begin(), fine.wall_cell.end(), out.wall_cell.begin(), renumber);
    out.wall_component = std::move(fine.wall_component);
    out.wall_area = std::move(fine.wall_area);
    out.wall_centroid = std::move(fine.wall_centroid);
    out.wall_moment = std::move(fine.wall_moment);
    out.control_volume = cv;
    return out;
}

template CellMerging small_cell_merging(const CartesianMesh<2>&, const FlowLevel<2>&, double);
template CellMerging small_cell_merging(const CartesianMesh<3>&, const FlowLevel<3>&, double);
template FlowLevel<2> merge_cells(FlowLevel<2>, const CellMerging&);
template FlowLevel<3> merge_cells(FlowLevel<3>, const CellMerging&);

} // namespace cartwheel
