#pragma once
/// \file
/// Pseudo-time smoothing and FAS multigrid on the agglomerated levels.
///
/// Smoother: m-stage Runge-Kutta with local time steps (Jameson), stage k:
///   Q^(k) = Q^(0) - alpha_k (cfl / lambda) (R(Q^(k-1)) + P)
/// (wall_cfl instead of cfl in the cells with a wall piece),
/// lambda the convective spectral radius of the cell (level_residual.hpp), P the FAS forcing
/// (zero on the fine level). Gradients and limiters are computed in the first stage and frozen
/// in the others. A stage that would leave a cell with rho <= 0 or p <= 0 leaves that cell at
/// Q^(0) instead (counted: positivity_guards()).
///
/// Dual time (set_physical_time, solver/unsteady/): the physical-time derivative of the BDF
/// schemes, V (c Q + b), joins the residual: R*(Q) = R(Q) + c V Q + S with c = a0 / dt and the
/// fixed source S = V b (b from the earlier time levels) given per fine cell. S enters as the
/// fine level's forcing, so FAS carries it to the coarse levels; c V Q is part of every
/// level's operator (coarse volumes on coarse levels). In each stage c V Q is taken at the new
/// stage value (Melson, Sanetrik and Atkins 1993), so its diagonal joins the denominator:
///   Q^(k) = (Q^(0) - alpha_k (cfl / lambda) (R(Q^(k-1)) + P)) / (1 + alpha_k cfl c V / lambda),
/// which keeps a pseudo-time step of any size stable against a physical step of any size.
///
/// FAS (Brandt; Jameson's multigrid for the Euler equations): on level k after pre-smoothing,
/// the coarse level k+1 starts from the volume average of the fine state and solves
///   R_{k+1}(Q) + P_{k+1} = 0,  P_{k+1} = sum over children of (R_k + P_k) - R_{k+1}(Q_{k+1}^0),
/// then each fine cell adds its coarse cell's change (injection). V-cycles visit each coarse
/// level once per cycle, W-cycles twice. Coarse levels use the first-order scheme.

#include "solver/discretization/level_residual.hpp"
#include "solver/mesh/flow_level.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace cartwheel {

struct MultigridSettings {
    std::vector<double> rk_coefficients{0.0695, 0.1602, 0.2898, 0.5060, 1.0};
    double cfl = 2.0;
    /// The CFL number in the cells with a wall piece (cut cells, and the coarse cells holding
    /// them); 0: cfl. A cut cell that is a thin slab under a full face (RM-1's canard trailing
    /// edges at 15 deg: 0.15 of its leaf box, one face and the wall carrying nearly all its
    /// flux) takes cfl V / lambda as if its flux were spread over all directions, so along that
    /// one direction its Courant number is about three times an uncut cell's; there the default
    /// 6 kept the cells in a two-step oscillation and the residual at 1.9 orders, 2 converges
    /// them (docs/solver.md, "Cut cells and the CFL number").
    double wall_cfl = 0.0;
    bool w_cycle = true;
    int pre_smoothing = 2;
    int post_smoothing = 0;
    int coarsest_smoothing = 2;
    /// Factor on the coarse-grid correction. Before small cut cells were merged, the undamped
    /// cycle froze on 3D RM-1 with 5 or 6 levels (at 1.4 orders) and 0.8 was the 3D default;
    /// merged (the 3D default), undamped converges faster with 4 or 6 levels: 0.31M cells,
    /// 3-stage smoother, 6 orders in 130 W-cycles (6 levels: 129) against 150 with 0.8; the
    /// quickstart's 0.93M control volumes, 5.27 against 4.95 orders in 150. Damping also slows
    /// the 2D NACA 0012 at M 0.8 (5.7 instead of 6 orders in 150 cycles).
    double correction_damping = 1.0;
    /// Epsilon of the implicit smoothing of the correction a coarse level k >= 1 receives
    /// from level k+1 (0: plain injection): (1 - eps Laplacian) c = injected c, the Laplacian
    /// the sum over face neighbours, solved by correction_smoothing_sweeps Jacobi sweeps; a
    /// correction uniform over a region stays unchanged. The fine level keeps plain injection.
    /// On the RM-1 quickstart it removes the W-cycle stall of 5 levels, not that of 6
    /// (docs/solver.md, Known limitations).
    double correction_smoothing = 0.0;
    int correction_smoothing_sweeps = 4;
};

/// The default pseudo-time CFL number in `dim` dimensions. 3D takes 6 (small cut cells merged,
/// undamped correction, positivity floor 0.5): W-cycles to 6 orders with 4 and 6 on RM-1's 0.31M
/// cells at M 1.6 alpha 3: 109 and 90; M 1.2: 125, 105; M 3 alpha 8: 91, 68; canards at 10 deg:
/// 97, 80; a sphere at M 0.5 (0.28M cells): 72, 60. The quickstart's 0.93M control volumes
/// reach 6 orders in 138 W-cycles with 6 (5.60 orders in 150 with 4, 5.26 with 3). 2D keeps 2: on
/// the NACA 0012 at M 0.8 (5.5k cells) 6 orders take 137 W-cycles with 2, 112 with 3, 93 with 4 and
/// 67 with 5 (6 diverges), but 4 stalls the M 2 wedge (2.95 orders in 400 cycles) and a finer NACA
/// mesh (3.88 in 500), and 3 leaves the subsonic cylinder at 5.93 orders where 2 gives 6 (the
/// tests' caps).
inline double default_cfl(int dim) { return dim == 3 ? 6.0 : 2.0; }

template <int Dim> class Multigrid {
  public:
    using State = Conserved<Dim>;

    /// `levels` (fine first) must outlive this object; every level is used.
    Multigrid(const std::vector<FlowLevel<Dim>>& levels, const Gas& gas,
              const SpatialScheme& fine_scheme, const BoundaryData<Dim>& boundary,
              const MultigridSettings& settings);
    ~Multigrid();
    Multigrid(const Multigrid&) = delete;
    Multigrid& operator=(const Multigrid&) = delete;

    std::size_t level_count() const { return m_levels.size(); }

    /// The fine-level solution (conserved variables per cell).
    std::vector<State>& solution() { return m_levels.front().q; }
    const std::vector<State>& solution() const { return m_levels.front().q; }
    /// The solution of level k (for full multigrid).
    std::vector<State>& solution(std::size_t k) { return m_levels[k].q; }

    /// Dual time: from now on every level's operator includes c V Q and the fine level the
    /// fixed source `fine_source` (per fine cell, extensive; see the file comment). c = 0 and
    /// an empty source: the steady problem again.
    void set_physical_time(double coefficient, std::vector<State> fine_source);
    /// The boundary data every level sees from now on.
    void set_boundary(const BoundaryData<Dim>& boundary);
    /// The face motion of level k from now on (solver/motion/face_motion.hpp).
    void set_face_motion(std::size_t k, FaceMotion<Dim> motion);
    /// The fine level's flow geometry.
    const FlowLevel<Dim>& fine_level() const { return *m_levels.front().mesh; }
    /// The flow geometry of level k.
    const FlowLevel<Dim>& level(std::size_t k) const { return *m_levels[k].mesh; }

    /// One multigrid cycle starting on level `top` (0: the fine mesh). Afterwards
    /// residual(top) holds R(Q) + P of level `top` at the smoothed state, before the
    /// coarse-grid correction (the figure a cycle is monitored by), evaluated with the
    /// gradients and limiters of the last smoothing step's first stage (frozen, as in that
    /// step's later stages; the same R at convergence, one limiter pass fewer per cycle).
    void cycle(std::size_t top = 0);
    /// One smoothing step on level k (its forcing included).
    void smooth(std::size_t k);

    /// Residual (R + P) of level k at the state where cycle() evaluated it.
    const std::vector<State>& residual(std::size_t k = 0) const { return m_levels[k].r; }
    /// Recomputes residual(k) at the current state.
    void evaluate_residual(std::size_t k = 0);
    /// Fills the coarse level k+1 with the volume average of level k (full multigrid).
    void restrict_solution(std::size_t k);
    /// Level k takes, cell by cell, the state of its coarse cell on level k+1 (full multigrid).
    void prolong_solution(std::size_t k);

    LevelResidual<Dim>& discretization(std::size_t k = 0) { return *m_levels[k].residual; }
    /// Cells left unchanged by a stage because it would have made them non-positive.
    std::size_t positivity_guards() const { return m_guards; }
    /// Fine cells whose coarse-grid correction was dropped because it made them non-positive.
    std::size_t rejected_corrections() const { return m_rejected; }

  private:
    struct Level {
        const FlowLevel<Dim>* mesh = nullptr;
        std::unique_ptr<LevelResidual<Dim>> residual;
        /// r_restricted: R of the restricted state (coarse levels; kept, so a cycle allocates
        /// nothing).
        std::vector<State> q, q_start, q_restricted, forcing, r, r_restricted;
        std::vector<double> lambda;
        /// Cells with a wall piece (filled only when wall_cfl differs from cfl).
        std::vector<std::uint8_t> walled;
        /// Correction smoothing (coarse levels): face neighbours per cell, and their sums.
        std::vector<double> neighbours;
        std::vector<State> neighbour_sum;
        bool forced = false;
    };
    void cycle_from(std::size_t k);
    /// Level k adds the correction of level k+1 (q - q_restricted there, injected and
    /// damped), smoothed if the settings ask for it; counts the corrections it drops.
    void correct_from_coarse(std::size_t k);
    /// r += forcing (if the level is forced) + c V q (if dual time): R* of the level from R.
    void add_forcing_and_time_term(Level& L, const std::vector<State>& q, std::vector<State>& r);

    std::vector<Level> m_levels;
    Gas m_gas;
    MultigridSettings m_settings;
    std::size_t m_guards = 0;
    std::size_t m_rejected = 0;
    double m_time_coefficient = 0.0; ///< c of the dual-time term (0: steady)
    bool m_fine_source = false;      ///< the fine level carries the dual-time source
};

} // namespace cartwheel
