#pragma once
// Invariants every cut-cell mesh must satisfy, for the tests that mesh many geometries (the
// robustness campaign, the command-line tests): closure of every control volume.
// (test_build_mesh.cpp keeps its own copy with detailed diagnostics of the worst cell.)
#include "common/mesh/cartesian_mesh.hpp"

#include <cmath>
#include <vector>

namespace cartwheel::test {

/// Largest closure defect |sum of outward face area vectors + wall area vectors| of any control
/// volume, relative to the area of a Cartesian face of its leaf.
template <int Dim> double worst_closure(const CartesianMesh<Dim>& m) {
    std::vector<Vec<Dim>> sum(m.cell_count(), Vec<Dim>::Zero());
    for (std::size_t f = 0; f < m.face_count(); ++f) {
        const auto [owner, neighbour] = m.face_cells[f];
        Vec<Dim> a = Vec<Dim>::Zero();
        a[m.face_axis[f]] = m.face_area[f];
        if (neighbour >= 0) {
            sum[static_cast<std::size_t>(owner)] += a;
            sum[static_cast<std::size_t>(neighbour)] -= a;
        } else {
            const int box_face = -1 - neighbour; // domain faces point out of the domain
            sum[static_cast<std::size_t>(owner)] += box_face % 2 == 0 ? Vec<Dim>(-a) : a;
        }
    }
    for (std::size_t w = 0; w < m.wall_count(); ++w)
        for (int k = 0; k < Dim; ++k)
            sum[static_cast<std::size_t>(m.wall_cell[w])][k] +=
                m.wall_area[w][static_cast<std::size_t>(k)];
    double root_volume = 1.0;
    for (int a = 0; a < Dim; ++a)
        root_volume *= (m.hi[std::size_t(a)] - m.lo[std::size_t(a)]) / m.root_cells[std::size_t(a)];
    double worst = 0.0;
    for (std::size_t i = 0; i < m.cell_count(); ++i) {
        const double leaf_volume = root_volume / std::pow(2.0, Dim * m.level[i]);
        const double face = std::pow(leaf_volume, (Dim - 1.0) / Dim);
        worst = std::max(worst, sum[i].norm() / face);
    }
    return worst;
}

} // namespace cartwheel::test
