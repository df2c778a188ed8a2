#pragma once
/// \file
/// The tables a dual-time run records, kept in memory, flushed to its output folder and held
/// in its restart files:
/// - forces.csv, one row per physical step: step, time (seconds where the case has a time
///   scale, else t*), t* = t V_inf / L_ref, then 3D the roll and canard angles phi_deg,
///   delta_deg (and with a free roll its rate roll_rate_hz, revolutions per second, positive
///   in the roll sense), 2D the incidence alpha_deg; the total coefficients in the reporting
///   frame, the same per mesh component (NAME_component), and for a rolling airframe the totals
///   in its rolling body axes (rolling_NAME);
/// - history.csv, one row per inner cycle: step, cycle and the residual norms;
/// - steps.csv, one row per step: inner cycles, orders, wall time, and what a remap onto the
///   step's mesh did (solver/unsteady/unsteady_solver.hpp, RemapReport).

#include "common/mesh/cartesian_mesh.hpp"
#include "solver/output/csv_table.hpp"
#include "solver/output/restart.hpp"
#include "solver/physics/gas.hpp"
#include "solver/unsteady/case_motion.hpp"
#include "solver/unsteady/unsteady_solver.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

/// The load coefficients of one physical step, in forces.csv's order.
struct StepCoefficients {
    std::vector<double> total;                      ///< reporting frame
    std::vector<std::vector<double>> per_component; ///< reporting frame; empty: no components
    std::vector<double> rolling_total; ///< a rolling airframe's totals in its rolling axes
};

template <int Dim> class DualTimeTables {
  public:
    /// The tables in `folder` for the coefficients `coefficient_names`, per component of
    /// `components`, with the rolling totals if `rolling` and the roll rate if `free_roll`.
    /// Writes nothing until flushed.
    DualTimeTables(const std::filesystem::path& folder,
                   const std::vector<std::string>& coefficient_names,
                   const std::vector<Component>& components, bool rolling, bool free_roll = false);

    /// history.csv: the residual norms of inner cycle `cycle` of step `step`.
    void add_inner_cycle(std::int64_t step, int cycle, const Conserved<Dim>& norms);
    /// forces.csv: step `step` at solver time `time` (its time column `time_column`, t*
    /// `time_nd`) with the motion `m` and the coefficients `coefficients`.
    void add_forces(std::int64_t step, double time_column, double time_nd,
                    const MotionState<Dim>& m, const StepCoefficients& coefficients);
    /// steps.csv: the step `s`, the smoother updates refused in it, and the remap onto its
    /// mesh (a default RemapReport where there was none).
    void add_step(const StepReport& s, std::size_t positivity_guards, const RemapReport& remap);

    /// The tables of a restart; false if one's columns are not these tables'.
    bool restore(const RestartData<Dim>& r);
    /// Puts the tables into the restart `r`.
    void store(RestartData<Dim>& r) const;
    /// Writes the three tables.
    void flush() const;

    /// The total coefficients of every row of forces.csv's text `forces_text` (a restart's).
    std::vector<std::vector<double>> total_coefficients(const std::string& forces_text) const;

  private:
    std::size_t m_coefficient_count;
    bool m_free_roll;
    CsvTable m_forces;
    CsvTable m_history;
    CsvTable m_steps;
};

} // namespace cartwheel
