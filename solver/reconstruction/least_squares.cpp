#include "solver/reconstruction/least_squares.hpp"

#include <Eigen/Eigenvalues>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace cartwheel {

namespace {

/// Cells per TBB task: enough work to hide the scheduling cost, small enough to balance.
constexpr std::size_t cell_grain = 1024;

template <int Dim> using Matrix = Eigen::Matrix<double, Dim, Dim>;

template <int Dim> std::array<double, Dim*(Dim + 1) / 2> pack(const Matrix<Dim>& m) {
    std::array<double, Dim*(Dim + 1) / 2> packed{};
    std::size_t k = 0;
    for (int i = 0; i < Dim; ++i)
        for (int j = i; j < Dim; ++j) packed[k++] = m(i, j);
    return packed;
}

// Lets one loop body read either storage of the states.
template <int Dim> const PrimitiveVector<Dim>& as_vector(const PrimitiveVector<Dim>& v) {
    return v;
}
template <int Dim> PrimitiveVector<Dim> as_vector(const Primitive<Dim>& w) {
    return as_primitive_vector<Dim>(w);
}

void check_cell(std::int32_t cell, std::size_t cells, const char* what) {
    if (cell < 0 || static_cast<std::size_t>(cell) >= cells)
        throw std::invalid_argument(std::string("least-squares stencil: ") + what +
                                    " refers to cell " + std::to_string(cell) + " of " +
                                    std::to_string(cells));
}

} // namespace

template <int Dim> LeastSquaresStencil<Dim>::LeastSquaresStencil(const FlowLevel<Dim>& level,
                                                                 const LeastSquaresOptions& options)
    : m_level(&level) {
    if (!(options.max_condition > 1.0))
        throw std::invalid_argument("least-squares stencil: max_condition must be > 1");
    const std::size_t cells = level.cell_count();
    const std::size_t faces = level.face_count();
    for (std::size_t f = 0; f < faces; ++f) {
        const auto [owner, neighbour] = level.face_cells[f];
        check_cell(owner, cells, "an interior face");
        check_cell(neighbour, cells, "an interior face");
        if (owner == neighbour)
            throw std::invalid_argument("least-squares stencil: interior face " +
                                        std::to_string(f) + " joins cell " + std::to_string(owner) +
                                        " to itself");
    }
    for (const std::int32_t c : level.boundary_cell) check_cell(c, cells, "a boundary face");
    for (const std::int32_t c : level.wall_cell) check_cell(c, cells, "a wall piece");

    // 32-bit CSR offsets: 2 interior-face entries per face plus the box faces and walls.
    if (2 * faces + level.boundary_count() + level.wall_count() >
        std::numeric_limits<std::int32_t>::max())
        throw std::invalid_argument("least-squares stencil: more than 2^31 reconstruction points");
    m_faces = faces;
    m_boxes = level.boundary_count();

    // Reconstruction points: interior faces, boundary faces, walls (each group in index order).
    std::vector<std::uint32_t> start(cells + 1, 0);
    const auto count = [&](std::int32_t cell) { ++start[static_cast<std::size_t>(cell) + 1]; };
    for (const auto& fc : level.face_cells) {
        count(fc[0]);
        count(fc[1]);
    }
    for (const std::int32_t c : level.boundary_cell) count(c);
    // A wall piece of zero area carries no flux, so the solver does not reconstruct there.
    const auto reconstructs_at_wall = [&](std::size_t w) {
        return !level.wall_area[w].isZero(0.0);
    };
    for (std::size_t w = 0; w < level.wall_count(); ++w)
        if (reconstructs_at_wall(w)) count(level.wall_cell[w]);
    for (std::size_t c = 1; c <= cells; ++c) start[c] += start[c - 1];
    m_point_start = start;
    m_point.resize(m_point_start.back());
    std::vector<std::uint32_t> fill(m_point_start.begin(), m_point_start.end() - 1);
    // Face neighbours, with repeats, in the same order as the interior-face points.
    std::vector<std::int32_t> face_neighbour(m_point_start.back(), -1);
    const auto add_point = [&](std::int32_t cell, std::size_t id, std::int32_t other) {
        const auto c = static_cast<std::size_t>(cell);
        face_neighbour[fill[c]] = other;
        m_point[fill[c]++] = static_cast<std::int32_t>(id);
    };
    for (std::size_t f = 0; f < faces; ++f) {
        const auto [owner, neighbour] = level.face_cells[f];
        add_point(owner, f, neighbour);
        add_point(neighbour, f, owner);
    }
    for (std::size_t b = 0; b < level.boundary_count(); ++b)
        add_point(level.boundary_cell[b], faces + b, -1);
    for (std::size_t w = 0; w < level.wall_count(); ++w)
        if (reconstructs_at_wall(w)) add_point(level.wall_cell[w], faces + m_boxes + w, -1);

    // Distinct neighbours per cell, sorted (serial: linear in the face count, built once).
    m_neighbour_start.assign(cells + 1, 0);
    m_neighbour.reserve(2 * faces);
    std::vector<std::int32_t> scratch;
    for (std::size_t c = 0; c < cells; ++c) {
        scratch.clear();
        for (std::size_t e = m_point_start[c]; e < m_point_start[c + 1]; ++e)
            if (face_neighbour[e] >= 0) scratch.push_back(face_neighbour[e]);
        std::sort(scratch.begin(), scratch.end());
        scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
        m_neighbour.insert(m_neighbour.end(), scratch.begin(), scratch.end());
        m_neighbour_start[c + 1] = static_cast<std::uint32_t>(m_neighbour.size());
    }
    m_neighbour.shrink_to_fit();

    // Normal matrices, their conditioning and inverses (parallel per cell).
    m_inverse_normal.assign(cells, {});
    m_condition.assign(cells, std::numeric_limits<double>::infinity());
    m_first_order.assign(cells, 1);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, cells, cell_grain),
        [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t c = range.begin(); c != range.end(); ++c) {
                Matrix<Dim> normal = Matrix<Dim>::Zero();
                for (std::size_t e = m_neighbour_start[c]; e < m_neighbour_start[c + 1]; ++e) {
                    const Vec<Dim> d = level.centroid[static_cast<std::size_t>(m_neighbour[e])] -
                                       level.centroid[c];
                    const double distance2 = d.squaredNorm();
                    // Coincident centroids carry no direction: such an entry gets no weight.
                    if (distance2 > 0.0) normal.noalias() += d * d.transpose() / distance2;
                }
                const Eigen::SelfAdjointEigenSolver<Matrix<Dim>> eigen(normal,
                                                                       Eigen::EigenvaluesOnly);
                const double lambda_min = eigen.eigenvalues()[0];
                const double lambda_max = eigen.eigenvalues()[Dim - 1];
                if (!(lambda_min > 0.0)) continue; // singular: first order, infinite condition
                m_condition[c] = lambda_max / lambda_min;
                if (!(m_condition[c] <= options.max_condition)) continue;
                m_first_order[c] = 0;
                m_inverse_normal[c] = pack<Dim>(normal.inverse());
            }
        });
    m_first_order_count = static_cast<std::size_t>(
        std::count(m_first_order.begin(), m_first_order.end(), std::uint8_t{1}));
}

template <int Dim> Eigen::Matrix<double, Dim, Dim>
LeastSquaresStencil<Dim>::inverse_normal_matrix(std::size_t cell) const {
    Matrix<Dim> m;
    std::size_t k = 0;
    for (int i = 0; i < Dim; ++i)
        for (int j = i; j < Dim; ++j) m(i, j) = m(j, i) = m_inverse_normal[cell][k++];
    return m;
}

namespace {

/// G_c = [sum_n w_n (v_n - v_c) d_n^T] M^{-1} (file comment of least_squares.hpp).
template <int Dim, class Value>
PrimitiveGradient<Dim> cell_gradient(std::size_t c, const LeastSquaresStencil<Dim>& stencil,
                                     std::span<const Value> values) {
    if (stencil.first_order(c)) return PrimitiveGradient<Dim>::Zero();
    const PrimitiveVector<Dim> centre = as_vector<Dim>(values[c]);
    const Vec<Dim>& x = stencil.centroid(c);
    PrimitiveGradient<Dim> moments = PrimitiveGradient<Dim>::Zero();
    for (const std::int32_t neighbour : stencil.neighbours(c)) {
        const auto n = static_cast<std::size_t>(neighbour);
        const Vec<Dim> d = stencil.centroid(n) - x;
        const double distance2 = d.squaredNorm();
        if (!(distance2 > 0.0)) continue;
        moments.noalias() += (as_vector<Dim>(values[n]) - centre) * (d / distance2).transpose();
    }
    return moments * stencil.inverse_normal_matrix(c);
}

template <int Dim, class Value> void gradients_of(const LeastSquaresStencil<Dim>& stencil,
                                                  std::span<const Value> values,
                                                  std::span<PrimitiveGradient<Dim>> gradients) {
    const std::size_t cells = stencil.cell_count();
    if (values.size() != cells || gradients.size() != cells)
        throw std::invalid_argument("compute_gradients: " + std::to_string(values.size()) +
                                    " values and " + std::to_string(gradients.size()) +
                                    " gradients for " + std::to_string(cells) + " cells");
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, cell_grain),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t c = range.begin(); c != range.end(); ++c)
                              gradients[c] = cell_gradient<Dim>(c, stencil, values);
                      });
}

} // namespace

template <int Dim>
void compute_gradients(const LeastSquaresStencil<Dim>& stencil,
                       std::type_identity_t<std::span<const PrimitiveVector<Dim>>> values,
                       std::type_identity_t<std::span<PrimitiveGradient<Dim>>> gradients) {
    gradients_of<Dim>(stencil, values, gradients);
}

template <int Dim>
void compute_gradients(const LeastSquaresStencil<Dim>& stencil,
                       std::type_identity_t<std::span<const Primitive<Dim>>> values,
                       std::type_identity_t<std::span<PrimitiveGradient<Dim>>> gradients) {
    gradients_of<Dim>(stencil, values, gradients);
}

template class LeastSquaresStencil<2>;
template class LeastSquaresStencil<3>;
template void compute_gradients<2>(const LeastSquaresStencil<2>&,
                                   std::span<const PrimitiveVector<2>>,
                                   std::span<PrimitiveGradient<2>>);
template void compute_gradients<3>(const LeastSquaresStencil<3>&,
                                   std::span<const PrimitiveVector<3>>,
                                   std::span<PrimitiveGradient<3>>);
template void compute_gradients<2>(const LeastSquaresStencil<2>&, std::span<const Primitive<2>>,
                                   std::span<PrimitiveGradient<2>>);
template void compute_gradients<3>(const LeastSquaresStencil<3>&, std::span<const Primitive<3>>,
                                   std::span<PrimitiveGradient<3>>);

} // namespace cartwheel
