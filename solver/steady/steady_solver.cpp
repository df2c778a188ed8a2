#include "solver/steady/steady_solver.hpp"

#include "common/cli/program.hpp"
#include "common/log/progress.hpp"
#include "solver/adaptation/refine_sensor.hpp"
#include "solver/loads/loads.hpp"
#include "solver/mesh/flow_levels.hpp"
#include "solver/mesh/small_cell_merging.hpp"
#include "solver/multigrid/multigrid.hpp"
#include "solver/output/csv_table.hpp"
#include "solver/output/restart.hpp"
#include "solver/output/vtk_series.hpp"
#include "solver/output/vtk_solution.hpp"
#include "solver/session/flow_session.hpp"
#include "solver/session/pseudo_time_iteration.hpp"
#include "solver/settings.hpp"

#include "common/log/log.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <array>
#include <chrono>
#include <cmath>
#include <memory>

namespace cartwheel {

namespace {

std::vector<std::string> history_columns(int dim, const std::vector<std::string>& coefficients) {
    std::vector<std::string> c{"cycle", "wall_s"};
    for (const auto& name : residual_column_names(dim)) c.push_back(name);
    for (const auto& name : coefficients) c.push_back(name);
    c.push_back("positivity_guards");
    c.push_back("reconstruction_fallbacks");
    return c;
}

/// The steady iteration's stopping rules of the case's [time] table.
PseudoTimeCriteria steady_criteria(const Case& c) {
    PseudoTimeCriteria criteria;
    criteria.residual_drop = c.time.residual_drop;
    criteria.divergence_orders = c.time.divergence_orders;
    criteria.loads_window = static_cast<std::size_t>(c.time.loads_window);
    criteria.loads_tolerance = c.time.loads_tolerance;
    return criteria;
}

/// What failed in a cycle of density residual norm `norms[0]` (the run's first cycle's:
/// `reference`), for the message naming the cell.
template <int Dim> std::string failure_description(const CycleFailure& failure,
                                                   const Conserved<Dim>& norms, double reference,
                                                   const std::vector<Conserved<Dim>>& residual,
                                                   const FlowLevel<Dim>& fine) {
    if (failure.non_finite_cell >= 0) return "non-finite solution";
    const double worst = std::abs(residual[failure.cell][0]) / fine.volume[failure.cell];
    // Every value finite but the norm's sum of squares overflowed: the cell named is the one
    // of the largest density residual.
    if (!failure.grew) return fmt::format("residual overflow (|R/V| = {:.3g})", worst);
    return fmt::format("residual {:.3g}, {:.1f} orders above the first cycle's (largest |R/V| "
                       "{:.3g})",
                       norms[0], std::log10(norms[0] / reference), worst);
}

std::vector<std::string> forces_columns(int dim, const std::vector<std::string>& coefficients,
                                        const std::vector<Component>& components) {
    std::vector<std::string> c =
        dim == 3 ? std::vector<std::string>{"step", "time", "phi_deg", "delta_deg"}
                 : std::vector<std::string>{"step", "time", "alpha_deg"};
    for (const auto& name : coefficients) c.push_back(name);
    for (const auto& component : components)
        for (const auto& name : coefficients) c.push_back(name + "_" + component.name);
    return c;
}

} // namespace

namespace {

/// The steady solve; `releasable`, if given, is `mesh` itself, whose flow geometry may be freed
/// once the flow levels hold it.
template <int Dim> SteadyReport solve_steady_on(const Case& c, const CartesianMesh<Dim>& mesh,
                                                CartesianMesh<Dim>* releasable,
                                                const SteadyOptions& options,
                                                std::vector<Conserved<Dim>>* final_state) {
    const auto start = std::chrono::steady_clock::now();
    auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    FlowSession<Dim> session(c, mesh, options.multigrid_levels, releasable);
    const Gas& gas = session.gas();
    const std::vector<FlowLevel<Dim>>& levels = session.levels();
    const BoundaryData<Dim>& boundary = session.boundary();
    Multigrid<Dim>& mg = session.multigrid();

    SteadyReport report;
    report.levels = levels.size();
    report.coefficient_names = load_coefficient_names(Dim);
    const std::vector<Component>& components = mesh.components;
    const bool writing = !options.output_folder.empty();
    if (writing) std::filesystem::create_directories(options.output_folder);
    CsvTable history(options.output_folder / "history.csv",
                     history_columns(Dim, report.coefficient_names));
    CsvTable forces(options.output_folder / "forces.csv",
                    forces_columns(Dim, report.coefficient_names, components));
    const std::filesystem::path restart_path = options.output_folder / "restart.cwr";

    const HeldAttitude held = options.held.value_or(
        HeldAttitude{Eigen::Matrix3d::Identity(), c.freestream.alpha_deg, 0.0, 0.0,
                     c.motion.canards && c.motion.canards->mode == CanardSettings::Mode::fixed
                         ? c.motion.canards->fixed_deg
                         : 0.0});
    const LoadReference reference = load_reference(c, held.incidence_deg);
    auto coefficients_of = [&](const ForceMoment& l) {
        return load_coefficients(Dim, turned(held.loads_frame, l), reference);
    };

    std::int64_t cycle = 0;
    double reference_residual = 0.0; // of the run's first cycle (a resumed run's: its first run's)
    if (options.restart_from) {
        RestartData<Dim> restart = read_restart<Dim>(*options.restart_from, c.info.name,
                                                     options.mesh_id, levels[0].cell_count());
        mg.solution() = std::move(restart.state);
        cycle = restart.cycle;
        reference_residual = restart.reference_residual;
        if (!history.restore(restart.history_csv) || !forces.restore(restart.forces_csv))
            throw InputError(fmt::format("{}: its tables do not match this case's columns",
                                         options.restart_from->string()));
        spdlog::info("resuming from {} at cycle {}", options.restart_from->string(), cycle);
    } else if (c.solver.full_multigrid && levels.size() > 1) {
        for (std::size_t k = levels.size() - 1; k >= 1; --k) {
            for (int i = 0; i < c.solver.full_multigrid_cycles; ++i) mg.cycle(k);
            mg.prolong_solution(k - 1);
            spdlog::debug("full multigrid: level {} done", k);
        }
    }

    SolutionSnapshots<Dim> snapshots(c.output, options.output_folder, mesh, levels[0], gas,
                                     boundary.freestream, options.restart_from ? cycle : 0);
    PseudoTimeIteration<Dim> iteration(mg, levels[0], steady_criteria(c), reference_residual);

    auto save_restart = [&](const std::vector<Conserved<Dim>>& state, std::int64_t at_cycle) {
        if (!writing) return;
        RestartData<Dim> data;
        data.case_name = c.info.name;
        data.mesh_id = options.mesh_id;
        data.cycle = at_cycle;
        data.reference_residual = iteration.reference_residual();
        data.state = state;
        data.forces_csv = forces.text();
        data.history_csv = history.text();
        write_restart(restart_path, data);
    };

    auto loads_now = [&] { return session.loads(); };

    const int cap = options.max_cycles >= 0 ? options.max_cycles : c.time.cycles;
    std::vector<Conserved<Dim>> last_good = mg.solution();
    Progress progress("steady cycles",
                      static_cast<std::uint64_t>(std::max(cap - cycle, std::int64_t{0})));
    const auto cycling = std::chrono::steady_clock::now();
    while (cycle < cap) {
        if (options.stop_requested && options.stop_requested()) {
            report.interrupted = true;
            spdlog::warn("stop requested after cycle {}: writing the restart file and the outputs "
                         "as at the cycle cap",
                         cycle);
            break;
        }
        if (c.output.restart_every > 0 && cycle > 0 && cycle % c.output.restart_every == 0)
            save_restart(mg.solution(), cycle);
        const Conserved<Dim> norms = iteration.cycle();
        ++cycle;
        if (const std::optional<CycleFailure>& failure = iteration.failure()) {
            save_restart(last_good, cycle - 1);
            throw NumericalFailure(
                fmt::format("cycle {}: {} in {}{}", cycle,
                            failure_description(*failure, norms, iteration.reference_residual(),
                                                mg.residual(0), levels[0]),
                            cell_location(levels[0], failure->cell),
                            writing ? fmt::format("; the state after cycle {} is in {}", cycle - 1,
                                                  restart_path.string())
                                    : std::string()));
        }
        last_good = mg.solution();
        report.density_residual.push_back(norms[0]);
        const auto [total, per_component] = loads_now();
        const std::vector<double> coefficients = coefficients_of(total);

        std::vector<double> row{static_cast<double>(cycle), seconds()};
        for (int e = 0; e < Dim + 2; ++e) row.push_back(norms[e]);
        row.insert(row.end(), coefficients.begin(), coefficients.end());
        row.push_back(static_cast<double>(mg.positivity_guards()));
        row.push_back(static_cast<double>(mg.discretization(0).positivity_fallbacks()));
        history.add_row(row);
        std::vector<double> frow =
            Dim == 3
                ? std::vector<double>{static_cast<double>(cycle), held.time, held.phi_deg,
                                      held.delta_deg}
                : std::vector<double>{static_cast<double>(cycle), held.time, held.incidence_deg};
        frow.insert(frow.end(), coefficients.begin(), coefficients.end());
        if (!components.empty())
            for (const auto& l : per_component) {
                const auto cc = coefficients_of(l);
                frow.insert(frow.end(), cc.begin(), cc.end());
            }
        forces.add_row(frow);
        report.reconstruction_fallbacks += mg.discretization(0).positivity_fallbacks();
        if (snapshots.due(cycle)) {
            // At the state after the cycle (the next cycle recomputes everything it uses).
            mg.evaluate_residual(0);
            snapshots.write(cycle, false, mg.discretization(0), mg.solution(), mg.residual(0));
        }
        progress.advance();

        // A residual that is exactly zero (no flux imbalance anywhere) has converged.
        const double orders = iteration.orders();
        if (cycle % 25 == 0 || cycle == 1)
            spdlog::info("cycle {:5d}  res_rho {:.3e} ({:.2f} orders)  {} {:.5f}  {} {:.5f}", cycle,
                         norms[0], orders, report.coefficient_names[0], coefficients[0],
                         report.coefficient_names[1], coefficients[1]);
        if (spdlog::should_log(spdlog::level::debug)) {
            const std::size_t w = worst_residual_cell<Dim>(mg.residual(0), levels[0]);
            spdlog::debug("  largest |res_rho| in cell {} at ({:.4g}), level {}, volume {:.3e}: "
                          "{:.3e}",
                          w, fmt::join(levels[0].centroid[w], ", "),
                          int{levels[0].refinement_level[w]}, levels[0].volume[w],
                          std::abs(mg.residual(0)[w][0]) / levels[0].volume[w]);
            // The volume-weighted L2 norm of res_rho, which small cut cells barely move.
            double weighted = 0.0, volume = 0.0;
            for (std::size_t i = 0; i < levels[0].cell_count(); ++i) {
                weighted += mg.residual(0)[i][0] * mg.residual(0)[i][0] / levels[0].volume[i];
                volume += levels[0].volume[i];
            }
            spdlog::debug("  volume-weighted res_rho {:.3e}", std::sqrt(weighted / volume));
        }
        if (writing && cycle % 25 == 0) {
            history.flush();
            forces.flush();
        }
        report.orders = orders;
        if (iteration.residual_converged()) {
            report.converged = true;
            break;
        }
        if (iteration.loads_settled(coefficients)) {
            report.loads_settled = true;
            spdlog::info("loads settled: every coefficient within {:g} over the last {} cycles "
                         "(residual down {:.2f} orders)",
                         c.time.loads_tolerance, c.time.loads_window, orders);
            break;
        }
    }
    report.cycles = static_cast<int>(cycle);
    report.cycle_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - cycling).count();

    // Loads of the final state (the residual evaluation also refreshes the wall fluxes).
    mg.evaluate_residual(0);
    if (report.density_residual.empty() && iteration.reference_residual() > 0.0) {
        // No cycle ran (a restart at or beyond the cycle cap): the orders of the state as it is.
        const double norm = residual_norms<Dim>(mg.residual(0), levels[0])[0];
        report.orders = orders_dropped(iteration.reference_residual(), norm);
        report.converged = report.orders >= c.time.residual_drop;
    }
    const auto [total, per_component] = loads_now();
    report.coefficients = coefficients_of(total);
    for (const auto& l : per_component) report.component_coefficients.push_back(coefficients_of(l));
    report.positivity_guards = mg.positivity_guards();
    report.rejected_corrections = mg.rejected_corrections();
    if (final_state) *final_state = mg.solution();
    std::vector<Conserved<Dim>> q; // the final state once the multigrid is freed
    if (writing) {
        history.flush();
        forces.flush();
        save_restart(mg.solution(), cycle);
        // The final snapshot once the solver's working memory is freed, so that the VTK grid
        // it builds (about 300 B per cell) does not add to the run's peak.
        const std::vector<double> wall_pressure =
            wall_pressures(mg.discretization(0), mg.solution());
        q = std::move(mg.solution());
        const std::vector<Conserved<Dim>> r = mg.residual(0);
        std::vector<Conserved<Dim>>().swap(last_good);
        session.release_multigrid();
        snapshots.write(cycle, true, q, r, wall_pressure);
    }
    if (options.refine_marks) {
        const RefineMarkSettings& settings = *options.refine_marks;
        const VelocitySensors sensors =
            velocity_sensors<Dim>(mesh, levels[0], gas, session.has_multigrid() ? mg.solution() : q,
                                  boundary.freestream.u.norm());
        log_sensor_counts(sensors, settings.threshold);
        const RefineMarks<Dim> marks = refine_marks_of<Dim>(mesh, levels[0], sensors, settings);
        write_refine_marks(settings.output, marks);
        spdlog::info("wrote {}: {} leaves marked ({}{}, {} layers about walls left out)",
                     settings.output.string(), marks.size(), marks.sensor,
                     settings.max_level >= 0 ? fmt::format(", below level {}", settings.max_level)
                                             : std::string(),
                     settings.wall_layers);
    }
    report.seconds = seconds();
    const int cycles_run = static_cast<int>(report.density_residual.size());
    spdlog::info("steady: {} cycles, residual down {:.2f} orders ({}), {:.2f} s", report.cycles,
                 report.orders,
                 report.converged       ? "converged"
                 : report.loads_settled ? "loads settled"
                 : report.interrupted   ? "interrupted"
                                        : "cycle cap reached",
                 report.seconds);
    const int threads = solver_threads();
    if (cycles_run > 0)
        spdlog::info("cost: {:.4f} s per cycle, {:.3f} us x cores per cell per cycle ({} threads), "
                     "peak memory {} bytes per cell",
                     report.cycle_seconds / cycles_run,
                     1e6 * report.cycle_seconds * threads /
                         (cycles_run * static_cast<double>(levels[0].cell_count())),
                     threads,
                     peak_memory_bytes() / std::max<std::size_t>(levels[0].cell_count(), 1));
    return report;
}

} // namespace

template <int Dim> SteadyReport solve_steady(const Case& c, const CartesianMesh<Dim>& mesh,
                                             const SteadyOptions& options,
                                             std::vector<Conserved<Dim>>* final_state) {
    return solve_steady_on<Dim>(c, mesh, nullptr, options, final_state);
}

template <int Dim> SteadyReport solve_steady(const Case& c, CartesianMesh<Dim>&& mesh,
                                             const SteadyOptions& options,
                                             std::vector<Conserved<Dim>>* final_state) {
    return solve_steady_on<Dim>(c, mesh, &mesh, options, final_state);
}

template SteadyReport solve_steady(const Case&, const CartesianMesh<2>&, const SteadyOptions&,
                                   std::vector<Conserved<2>>*);
template SteadyReport solve_steady(const Case&, const CartesianMesh<3>&, const SteadyOptions&,
                                   std::vector<Conserved<3>>*);
template SteadyReport solve_steady(const Case&, CartesianMesh<2>&&, const SteadyOptions&,
                                   std::vector<Conserved<2>>*);
template SteadyReport solve_steady(const Case&, CartesianMesh<3>&&, const SteadyOptions&,
                                   std::vector<Conserved<3>>*);

} // namespace cartwheel
