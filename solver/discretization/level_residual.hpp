#pragma once
/// \file
/// The spatial discretisation on one mesh level: R(Q), the net flux out of every control
/// volume (not divided by its volume), so the semi-discrete equations are V dQ/dt = -R(Q).
///
/// - Interior faces: the numerical flux (van Leer ALE splitting or HLLC) between the states
///   reconstructed on either side at the face centroid, gathered a batch of faces at a time
///   so that the van Leer flux runs vectorised (solver/flux/van_leer_batch.hpp).
/// - Domain-box faces: characteristic far field against the freestream, or a symmetry plane
///   (a wall at rest) on the sides the case names.
/// - Wall pieces: the numerical flux between the state reconstructed at the wall centroid and
///   its mirror image about the wall (moving with the wall's velocity): no mass crosses it,
///   and its momentum flux is the pressure force on the body.
/// - Moving faces (set_face_motion): every flux is the ALE flux through a face sweeping its
///   volume rate, the far field is characteristic relative to the moving box face, and a wall
///   piece's ghost mirrors the velocity relative to the wall's normal speed. A fixed level (the
///   steady solver's) passes face speed 0 everywhere, as before motion existed.
/// - Second order: primitive variables (rho, u, p) reconstructed linearly from limited
///   least-squares gradients; a reconstructed state with rho <= 0 or p <= 0 falls back to the
///   cell value on that face (counted: positivity_fallbacks()).
/// Fluxes are added into their cells block by block (cell_blocks.hpp), in parallel, each cell
/// in an order independent of the thread count.

#include "solver/discretization/cell_blocks.hpp"
#include "solver/flux/numerical_flux.hpp"
#include "solver/flux/van_leer_batch.hpp"
#include "solver/mesh/flow_level.hpp"
#include "solver/motion/face_motion.hpp"
#include "solver/physics/gas.hpp"
#include "solver/reconstruction/least_squares.hpp"
#include "solver/reconstruction/limiters.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace cartwheel {

/// Spatial scheme of a level.
struct SpatialScheme {
    FluxScheme flux = FluxScheme::van_leer;
    int order = 2; ///< 1: piecewise constant; 2: limited linear reconstruction
    Limiter limiter = Limiter::venkatakrishnan;
    double venkatakrishnan_k = 5.0;
    double positivity_floor = 0.5; ///< see LimiterParameters
};

/// What the boundaries of the domain see.
template <int Dim> struct BoundaryData {
    Primitive<Dim> freestream;
    std::array<bool, 2 * Dim> symmetry{}; ///< per box side (2 axis + side): symmetry plane
};

template <int Dim> class LevelResidual {
  public:
    using State = Conserved<Dim>;

    /// Keeps a reference to `level` (which must outlive this object). A second-order scheme
    /// needs the level's face, boundary and wall centroids (std::invalid_argument if freed).
    /// `cells_per_block`: see cell_blocks.hpp (0: its default; the tests vary it).
    LevelResidual(const FlowLevel<Dim>& level, const Gas& gas, const SpatialScheme& scheme,
                  const BoundaryData<Dim>& boundary, std::size_t cells_per_block = 0);
    ~LevelResidual();
    LevelResidual(const LevelResidual&) = delete;
    LevelResidual& operator=(const LevelResidual&) = delete;

    /// r = R(q). With `update_reconstruction` false, the gradients and limiters of the last
    /// update are reused (the Runge-Kutta stages after the first freeze them).
    void residual(const std::vector<State>& q, std::vector<State>& r, bool update_reconstruction);

    /// Per cell: the sum over its faces, boundary faces and walls of (|u.n - s| + a) |A| (s the
    /// face's normal speed), the convective spectral radius; the local pseudo-time step is
    /// cfl V / lambda.
    void spectral_radius(const std::vector<State>& q, std::vector<double>& lambda) const;

    /// The flux through every wall piece in the last residual() call (through its area
    /// vector, already multiplied by its area): the loads integrate its momentum part.
    const std::vector<State>& wall_fluxes() const { return m_wall_flux; }
    const FlowLevel<Dim>& level() const { return m_level; }
    /// What the domain boundaries see from now on (the freestream turns in the body frame of a
    /// rolling or pitching domain).
    void set_boundary(const BoundaryData<Dim>& boundary) { m_boundary = boundary; }
    /// The swept volume rates of this level's pieces from now on (empty: at rest). Throws
    /// std::invalid_argument if the sizes do not match the level.
    void set_face_motion(FaceMotion<Dim> motion);
    const Gas& gas() const { return m_gas; }
    const SpatialScheme& scheme() const { return m_scheme; }

    /// Faces (and walls) on which a reconstructed state was not positive, summed over all
    /// residual() calls since the last reset.
    std::size_t positivity_fallbacks() const { return m_fallbacks.load(); }
    void reset_positivity_fallbacks() { m_fallbacks = 0; }
    /// sum[c] = the sum of x over the cells sharing an interior face with c, in parallel block
    /// by block (no two threads write one cell; the order is fixed).
    void sum_over_neighbours(const std::vector<State>& x, std::vector<State>& sum) const;
    /// Cells whose least-squares stencil is degenerate (first order there).
    std::size_t first_order_cells() const;

  private:
    struct Reconstruction;

    /// The state of `cell` reconstructed at `at` (cell-based limiter factors).
    PrimitiveVector<Dim> face_value(std::size_t cell, const Vec<Dim>& at) const;
    /// The same on an interior face whose other cell is `across`, with van Albada's edge
    /// limiter (second order with van Albada only).
    PrimitiveVector<Dim> van_albada_face_value(std::size_t cell, std::size_t across,
                                               const Vec<Dim>& at) const;
    /// The state of `cell` at the boundary face or wall `k` whose centroids are `centroids`
    /// (reconstructed and positive at second order; the cell value at first order).
    Primitive<Dim> cell_face_state(std::size_t cell, const std::vector<Vec<Dim>>& centroids,
                                   std::size_t k) const;
    /// `v` if its density and pressure are positive, else the cell's own value (counted).
    PrimitiveVector<Dim> positive(std::size_t cell, const PrimitiveVector<Dim>& v) const;
    void update_reconstruction_now();

    const FlowLevel<Dim>& m_level;
    Gas m_gas;
    SpatialScheme m_scheme;
    BoundaryData<Dim> m_boundary;
    FaceMotion<Dim> m_motion;
    /// How interior faces get their states: the cell value (first order), the cell's limited
    /// gradient (stored limited), or van Albada's edge form. Fixed per level, so each face loop
    /// is compiled for its case and flux scheme, with no branch on either per face.
    enum class FaceValues { cell_value, limited_gradient, van_albada_edge };
    template <FaceValues V, FluxScheme F> struct FaceKernel {
        static constexpr FaceValues values = V;
        static constexpr FluxScheme flux = F;
    };
    /// Calls body(FaceKernel<V, F>{}) with this level's V and F.
    template <class Body> void with_face_kernel(Body&& body) const;
    /// Stores the two states of interior face f (owner left) as face k of `batch`.
    template <class Kernel>
    void set_interior_states(std::size_t f, FaceStateBatch<Dim>& batch, std::size_t k) const;
    /// Stores wall piece w's reconstructed state (left) and its mirror image (right) as face
    /// k of `batch`.
    void set_wall_states(std::size_t w, FaceStateBatch<Dim>& batch, std::size_t k) const;
    /// The flux of every face of `batch`, area included (van Leer: the vectorised loop; HLLC:
    /// face by face; zero through a face of zero area).
    template <class Kernel> void compute_batch_fluxes(FaceStateBatch<Dim>& batch) const;
    /// use(i, flux) for i < count, a batch of faces at a time: set_states(i, batch, k) stores
    /// face i's states as face k of the batch, and flux is its flux (out of the left state).
    template <class Kernel, class SetStates, class Use>
    void for_batched_fluxes(std::size_t count, SetStates set_states, Use use) const;
    /// r = the sum of every flux out of each cell, R(Q) at the current primitives.
    template <class Kernel> void sum_fluxes(std::vector<State>& r);
    State boundary_flux(std::size_t b) const;
    /// visit(cell, other, face) for each side of an interior face that block b holds: both
    /// sides of its inner faces, its own side of its cut faces (so only b's cells are visited).
    template <class Visit> void for_block_face_sides(std::size_t b, Visit visit) const;
    /// Flux through `area` (zero if it has none), sweeping `volume_rate`, between the state of
    /// `cell` at point k of `centroids` and the ghost state ghost_of(inside, unit normal, face
    /// speed).
    template <class GhostOf>
    State ghost_flux(std::size_t cell, const std::vector<Vec<Dim>>& centroids, std::size_t k,
                     const Vec<Dim>& area, double volume_rate, GhostOf ghost_of) const;

    CellBlocks m_blocks;
    std::vector<PrimitiveVector<Dim>> m_primitive;
    std::vector<State> m_cut_flux;                    ///< per cut face of m_blocks
    std::vector<State> m_wall_flux;                   ///< per wall piece
    std::unique_ptr<Reconstruction> m_reconstruction; ///< null at first order
    mutable std::atomic<std::size_t> m_fallbacks{0};
};

template <int Dim> Primitive<Dim> to_primitive(const PrimitiveVector<Dim>& v) {
    Primitive<Dim> w;
    w.rho = v[0];
    w.u = v.template segment<Dim>(1);
    w.p = v[Dim + 1];
    return w;
}

} // namespace cartwheel
