#pragma once
/// \file
/// Least-squares gradients of the primitive variables on one FlowLevel.
///
/// Conventions (stated once here, used by limiters.hpp too):
/// - Primitive vector v = (rho, u_1 .. u_Dim, p) (PrimitiveVector<Dim>), non-dimensional as in
///   physics/gas.hpp.
/// - Gradient layout: one PrimitiveGradient<Dim> per cell, a (Dim + 2) x Dim column-major Eigen
///   matrix G: row k is variable k of v, column j is d/dx_j. A cell's gradient is Dim (Dim + 2)
///   contiguous doubles (64 B in 2D, 120 B in 3D), written once by the cell loop; the value
///   reconstructed at a point x is v_c + G (x - x_c), Dim column axpys on a short vector.
///   Units: 1 / geometry length times the variable's unit.
/// - Stencil of cell c: the distinct cells sharing at least one interior face with c (several
///   faces joining the same pair count once). Domain-box faces and wall pieces contribute no
///   equation: no ghost value exists when the stencil is built, and the cut cells the walls
///   bound keep enough fluid neighbours in practice; a cell that does not is first order (below).
///   (A later option may add the boundary face centroid with the ghost value as one more row.)
/// - Weights w = 1 / |d|^2, d = x_n - x_c (neighbour centroid minus cell centroid). Each
///   equation then reads G d/|d| = (v_n - v_c)/|d|, a directional difference quotient, so near
///   and far neighbours count alike: at a 2:1 refinement jump and around cut cells an
///   unweighted fit would let the farther (coarser) cells dominate. The normal matrix
///   M = sum w d d^T = sum of the unit dyads of the neighbour directions is dimensionless,
///   its trace is the neighbour count and its eigenvalues say how well each direction is
///   sampled, whatever the cell size: the conditioning test below is purely geometric.
/// - Gradient G_c = [sum_n w_n (v_n - v_c) d_n^T] M^{-1}. Only M^{-1} (packed, symmetric) is
///   stored per cell; d_n and w_n come from the centroids each time, which costs a few flops
///   per neighbour and saves the 24 B weight vector per stencil entry (memory, not flops, is
///   what limits a million-cell run). Exact for any linear field, any centroids.
/// - First-order cells: no neighbour, or lambda_max / lambda_min of M above
///   LeastSquaresOptions::max_condition (a single neighbour, collinear or nearly collinear
///   neighbours: a tiny cut cell). Their gradient is zero; counted.
/// - Reconstruction points of cell c, where the solver evaluates the reconstructed state and
///   the limiters check it: the centroids of its interior faces (every face, in increasing face
///   index), then of its domain-box faces, then of its wall pieces of nonzero area (a piece of
///   zero area carries no flux). Stored as point ids numbering interior faces, then box faces,
///   then walls (face f; faces + b for box face b; faces + boxes + w for wall piece w), 4 B
///   each; point_offsets(c) yields the offsets x_point - x_c from the level.

#include "solver/mesh/flow_level.hpp"
#include "solver/physics/gas.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

namespace cartwheel {

/// Primitive variables as one vector: (rho, u_1 .. u_Dim, p).
template <int Dim> using PrimitiveVector = Eigen::Matrix<double, Dim + 2, 1>;

/// The primitive vector of `w`.
template <int Dim> PrimitiveVector<Dim> as_primitive_vector(const Primitive<Dim>& w) {
    PrimitiveVector<Dim> v;
    v[0] = w.rho;
    v.template segment<Dim>(1) = w.u;
    v[Dim + 1] = w.p;
    return v;
}

/// Gradient of the primitive vector: row k = variable k, column j = d/dx_j (see above).
template <int Dim> using PrimitiveGradient = Eigen::Matrix<double, Dim + 2, Dim>;

/// Settings of the least-squares stencil.
struct LeastSquaresOptions {
    /// Largest accepted lambda_max / lambda_min of the weighted normal matrix (> 1). 1 for a
    /// full Cartesian interior cell and for two neighbours at right angles, 2 for three in a T
    /// (left, right, up); two neighbours theta apart give (1 + cos theta) / (1 - cos theta),
    /// so 1e3 accepts angles down to about 3.6 degrees (the gradient across them then carries
    /// about 16 times the noise of the values; the limiter deals with the rest).
    double max_condition = 1.0e3;
};

/// The per-cell least-squares data of one FlowLevel, precomputed once (geometry only).
/// Keeps a reference to the level, which must outlive the stencil. Cell -> data tables
/// are CSR, so the gradient and limiter loops run over cells in parallel and each thread writes
/// only its own cells (deterministic: no scatter, no atomics).
template <int Dim> class LeastSquaresStencil {
  public:
    /// Doubles of the packed symmetric inverse normal matrix: 3 in 2D (xx, xy, yy), 6 in 3D
    /// (xx, xy, xz, yy, yz, zz).
    static constexpr int packed_size = Dim * (Dim + 1) / 2;

    /// Builds the stencil of `level`. Throws std::invalid_argument on a face whose cells are out
    /// of range or equal, or on max_condition <= 1.
    explicit LeastSquaresStencil(const FlowLevel<Dim>& level,
                                 const LeastSquaresOptions& options = {});

    std::size_t cell_count() const { return m_first_order.size(); }

    /// Distinct face neighbours of `cell`, in increasing cell index.
    std::span<const std::int32_t> neighbours(std::size_t cell) const {
        return {m_neighbour.data() + m_neighbour_start[cell],
                m_neighbour_start[cell + 1] - m_neighbour_start[cell]};
    }
    /// The reconstruction points of one cell as offsets x_point - x_c (a range of Vec<Dim>
    /// values computed from the level): interior faces, then domain-box faces, then wall
    /// pieces (see the file comment).
    class PointOffsets {
      public:
        class Iterator {
          public:
            using value_type = Vec<Dim>;
            using difference_type = std::ptrdiff_t;
            Iterator(const LeastSquaresStencil* s, std::size_t cell, const std::int32_t* at)
                : m_s(s), m_cell(cell), m_at(at) {}
            Vec<Dim> operator*() const { return m_s->point(*m_at) - m_s->centroid(m_cell); }
            Iterator& operator++() {
                ++m_at;
                return *this;
            }
            bool operator!=(const Iterator& o) const { return m_at != o.m_at; }
            bool operator==(const Iterator& o) const { return m_at == o.m_at; }

          private:
            const LeastSquaresStencil* m_s;
            std::size_t m_cell;
            const std::int32_t* m_at;
        };
        PointOffsets(const LeastSquaresStencil* s, std::size_t cell) : m_s(s), m_cell(cell) {}
        Iterator begin() const {
            return {m_s, m_cell, m_s->m_point.data() + m_s->m_point_start[m_cell]};
        }
        Iterator end() const {
            return {m_s, m_cell, m_s->m_point.data() + m_s->m_point_start[m_cell + 1]};
        }
        std::size_t size() const {
            return m_s->m_point_start[m_cell + 1] - m_s->m_point_start[m_cell];
        }

      private:
        const LeastSquaresStencil* m_s;
        std::size_t m_cell;
    };
    PointOffsets point_offsets(std::size_t cell) const { return {this, cell}; }
    /// Position of reconstruction point `id` (flux-slot numbering, file comment).
    const Vec<Dim>& point(std::int32_t id) const {
        const auto i = static_cast<std::size_t>(id);
        if (i < m_faces) return m_level->face_centroid[i];
        if (i < m_faces + m_boxes) return m_level->boundary_centroid[i - m_faces];
        return m_level->wall_centroid[i - m_faces - m_boxes];
    }
    const Vec<Dim>& centroid(std::size_t cell) const { return m_level->centroid[cell]; }
    /// M^{-1} of `cell` (dimensionless; zero for a first-order cell).
    Eigen::Matrix<double, Dim, Dim> inverse_normal_matrix(std::size_t cell) const;
    /// lambda_max / lambda_min of M (+infinity when singular or without neighbours).
    double condition_number(std::size_t cell) const { return m_condition[cell]; }
    /// True where the stencil is degenerate: zero gradient, first order.
    bool first_order(std::size_t cell) const { return m_first_order[cell] != 0; }
    /// Number of first-order cells.
    std::size_t first_order_count() const { return m_first_order_count; }

  private:
    const FlowLevel<Dim>* m_level;
    std::size_t m_faces = 0; ///< interior faces of the level (point-id numbering)
    std::size_t m_boxes = 0; ///< domain-box faces of the level
    std::vector<std::uint32_t> m_neighbour_start; ///< cell_count + 1 CSR offsets
    std::vector<std::int32_t> m_neighbour;
    std::vector<std::uint32_t> m_point_start; ///< cell_count + 1 CSR offsets
    std::vector<std::int32_t> m_point;        ///< point ids (file comment)
    std::vector<std::array<double, packed_size>> m_inverse_normal;
    std::vector<double> m_condition;
    std::vector<std::uint8_t> m_first_order;
    std::size_t m_first_order_count = 0;
};

/// Least-squares gradients of every cell (parallel over cells with TBB; the result does not
/// depend on the thread count). `values` and `gradients` have stencil.cell_count() entries
/// (std::invalid_argument otherwise); gradients are overwritten, zero in first-order cells.
/// Dim is deduced from the stencil alone, so std::vectors convert to the spans implicitly.
template <int Dim>
void compute_gradients(const LeastSquaresStencil<Dim>& stencil,
                       std::type_identity_t<std::span<const PrimitiveVector<Dim>>> values,
                       std::type_identity_t<std::span<PrimitiveGradient<Dim>>> gradients);

/// The same from Primitive states.
template <int Dim>
void compute_gradients(const LeastSquaresStencil<Dim>& stencil,
                       std::type_identity_t<std::span<const Primitive<Dim>>> values,
                       std::type_identity_t<std::span<PrimitiveGradient<Dim>>> gradients);

} // namespace cartwheel
