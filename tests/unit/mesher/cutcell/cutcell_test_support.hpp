#pragma once
// Helpers of the cut-cell tests: small closed surfaces, closure residuals, block sums.
#include "mesher/cutcell/cut_cell.hpp"
#include "tests/support/validation_table.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace cartwheel::test {

/// The test binary's validation table (build/validation/test_cutcell.csv), written at exit.
inline ValidationTable& cutcell_table() {
    static ValidationTable table("test_cutcell");
    return table;
}

template <int Dim> std::vector<std::int32_t> all_facets(const Surface<Dim>& s) {
    std::vector<std::int32_t> f(s.facet_count());
    std::iota(f.begin(), f.end(), 0);
    return f;
}

template <int Dim> void set_single_component(Surface<Dim>& s) {
    s.components = {Component{1, "body"}};
    s.facet_component.assign(s.facets.size(), 0);
}

/// A closed outward box [lo, hi] of 12 triangles.
inline Triangulation box_mesh(const Vec3& lo, const Vec3& hi) {
    Triangulation t;
    for (int i = 0; i < 8; ++i)
        t.vertices.emplace_back(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1],
                                i & 4 ? hi[2] : lo[2]);
    const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads) {
        t.facets.push_back({q[0], q[1], q[2]});
        t.facets.push_back({q[0], q[2], q[3]});
    }
    set_single_component(t);
    return t;
}

/// A closed counter-clockwise polygon.
inline Polyline polygon(const std::vector<Vec2>& pts) {
    Polyline p;
    p.vertices = pts;
    for (std::size_t i = 0; i < pts.size(); ++i)
        p.facets.push_back(
            {static_cast<std::int32_t>(i), static_cast<std::int32_t>((i + 1) % pts.size())});
    set_single_component(p);
    return p;
}

/// Largest |sum of outward face and wall area vectors| of any region or sliver of `cell`,
/// divided by the area of one cell face (the largest).
template <int Dim> double closure_error(const CutCell<Dim>& cell, const Bounds<Dim>& box) {
    const std::size_t n = cell.regions.size() + cell.slivers.size();
    std::vector<Vec<Dim>> sum(n, Vec<Dim>::Zero());
    const auto index = [&](std::int32_t code) {
        return code >= 0 ? static_cast<std::size_t>(code)
                         : cell.regions.size() + static_cast<std::size_t>(-1 - code);
    };
    for (const auto& p : cell.face_pieces)
        sum[index(p.region)][p.face / 2] += (p.face % 2 ? 1.0 : -1.0) * p.area;
    for (const auto& w : cell.walls) sum[index(w.region)] += w.area_vector;
    const Vec<Dim> size = box.hi - box.lo;
    double face_area = 0.0;
    for (int a = 0; a < Dim; ++a) face_area = std::max(face_area, size.prod() / size[a]);
    double worst = 0.0;
    for (const auto& s : sum) worst = std::max(worst, s.norm() / face_area);
    return worst;
}

/// Region apertures must equal the sum of their face pieces.
template <int Dim> double aperture_consistency(const CutCell<Dim>& cell) {
    double worst = 0.0;
    for (std::size_t r = 0; r < cell.regions.size(); ++r)
        for (int f = 0; f < 2 * Dim; ++f) {
            double sum = 0.0;
            for (const auto& p : cell.face_pieces)
                if (p.region == static_cast<std::int32_t>(r) && p.face == f) sum += p.area;
            worst = std::max(worst, std::abs(sum - cell.regions[r].faces[f].aperture));
        }
    return worst;
}

/// Result of cutting every cell of a block.
struct BlockSums {
    double fluid_volume = 0.0;
    double worst_closure = 0.0;
    double smallest_region = 1e300; ///< smallest region volume / cell volume
    int regions = 0;
    int cut_cells = 0;
};

/// Cuts every cell of the uniform block lo + h * [0, n) with all facets of `s`, seeding each
/// cell by the exact parity test of its lo corner.
template <int Dim> BlockSums cut_block(const Surface<Dim>& s, const Vec<Dim>& lo, double h, int n) {
    BlockSums sums;
    const auto facets = all_facets(s);
    CutCell<Dim> cell;
    int total = 1;
    for (int a = 0; a < Dim; ++a) total *= n;
    for (int id = 0; id < total; ++id) {
        Bounds<Dim> box;
        int rest = id;
        for (int a = 0; a < Dim; ++a) {
            box.lo[a] = lo[a] + h * (rest % n);
            box.hi[a] = lo[a] + h * (rest % n + 1);
            rest /= n;
        }
        const bool seed = is_inside_perturbed<Dim>(box.lo, s, facets);
        compute_cut_cell<Dim>(box, s, facets, seed, cell);
        if (!cell.walls.empty()) ++sums.cut_cells;
        for (const auto& r : cell.regions) {
            sums.fluid_volume += r.volume;
            sums.smallest_region = std::min(sums.smallest_region, r.volume / std::pow(h, Dim));
            ++sums.regions;
        }
        sums.worst_closure = std::max(sums.worst_closure, closure_error(cell, box));
    }
    return sums;
}

} // namespace cartwheel::test
