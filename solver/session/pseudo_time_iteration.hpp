#pragma once
/// \file
/// Iterating in pseudo time, as both drivers do: FAS multigrid cycles on the fine level
/// (multigrid/multigrid.hpp) until the density residual has dropped some orders below a
/// reference residual (the first cycle's), reached a round-off floor, or the loads settled
/// (loads/loads_window.hpp). The steady driver iterates once, over the whole run (its reference
/// residual survives restarts); the dual-time driver once per physical step, with the BDF
/// source set in the multigrid (its reference is the step's first cycle). The caller owns the
/// loop, its cycle cap and what it records per cycle; this holds what both loops decide the
/// same way, and names the cell where a cycle failed.

#include "solver/loads/loads_window.hpp"
#include "solver/mesh/flow_level.hpp"
#include "solver/multigrid/multigrid.hpp"
#include "solver/physics/gas.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cartwheel {

/// When an iteration in pseudo time has converged, and when it has diverged.
struct PseudoTimeCriteria {
    double residual_drop = 0.0; ///< orders of magnitude below the reference residual
    /// A density residual (solver units) at or below which the iteration has converged
    /// whatever its drop (round-off); 0: the drop alone decides.
    double residual_floor = 0.0;
    /// A density residual this many orders above the reference one has diverged; empty: only
    /// a norm that is not finite fails.
    std::optional<double> divergence_orders;
    /// Inner cycles over which every total load coefficient must span at most
    /// loads_tolerance; 0: the loads are not watched.
    std::size_t loads_window = 0;
    double loads_tolerance = 0.0;
};

/// What went wrong in a cycle: its residual norm is not finite or grew past the criteria's
/// divergence_orders.
struct CycleFailure {
    /// The first control volume whose state or residual is not finite, or -1 (every value
    /// finite: the norm's sum of squares overflowed, or the residual grew).
    std::int64_t non_finite_cell = -1;
    /// The control volume to name: non_finite_cell, else the one of the largest |R_rho| / V.
    std::size_t cell = 0;
    bool grew = false; ///< the density residual grew past divergence_orders
};

/// log10(reference / residual): the orders a residual dropped; infinity for a zero residual
/// (or a zero reference: a first cycle already at zero).
double orders_dropped(double reference, double residual);

/// The names of the residual norms' columns of a history table: res_rho, res_rho_ux, ...,
/// res_rho_E.
std::vector<std::string> residual_column_names(int dim);

/// "cell N at (x, y[, z])": where control volume `cell` of `level` is, for messages.
template <int Dim> std::string cell_location(const FlowLevel<Dim>& level, std::size_t cell);

/// One iteration in pseudo time on the fine level of `multigrid`. Holds references to the
/// multigrid and the fine level, which must outlive it.
template <int Dim> class PseudoTimeIteration {
  public:
    /// `reference_residual` 0: the first cycle's density residual becomes the reference (a
    /// resumed steady run passes the one of its first run's first cycle).
    PseudoTimeIteration(Multigrid<Dim>& multigrid, const FlowLevel<Dim>& fine,
                        const PseudoTimeCriteria& criteria, double reference_residual = 0.0);

    /// Runs one FAS cycle from the current solution (the fine level's positivity fallbacks
    /// counted afresh) and returns the L2 norms of R/V per equation. If the cycle failed,
    /// failure() says where, and the reference residual is left as it was.
    const Conserved<Dim>& cycle();
    /// The last cycle's failure, if it failed.
    const std::optional<CycleFailure>& failure() const { return m_failure; }
    /// The density residual the orders are counted from (0 before the first good cycle).
    double reference_residual() const { return m_reference; }
    /// The orders the last cycle's density residual dropped below the reference.
    double orders() const { return orders_dropped(m_reference, m_norms[0]); }
    /// The last cycle reached the residual drop or the round-off floor.
    bool residual_converged() const;
    /// Whether the criteria watch the loads (a window of at least one cycle).
    bool watches_loads() const { return m_criteria.loads_window > 0; }
    /// Adds the last cycle's total load coefficients to the window; true once every one of
    /// them spans at most the tolerance over the window (never if the loads are not watched).
    bool loads_settled(std::vector<double> coefficients) {
        return m_settling.add_and_check(std::move(coefficients));
    }

  private:
    Multigrid<Dim>& m_multigrid;
    const FlowLevel<Dim>& m_fine;
    PseudoTimeCriteria m_criteria;
    double m_reference;
    LoadsWindow m_settling;
    Conserved<Dim> m_norms = Conserved<Dim>::Zero();
    std::optional<CycleFailure> m_failure;
};

} // namespace cartwheel
