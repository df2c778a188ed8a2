#include "solver/unsteady/unsteady_solver.hpp"

#include "common/cli/program.hpp"
#include "common/log/log.hpp"
#include "common/log/progress.hpp"
#include "common/mesh/mesh_difference.hpp"
#include "remap/operator/remap_operator.hpp"
#include "solver/loads/loads.hpp"
#include "solver/loads/loads_window.hpp"
#include "solver/motion/face_motion.hpp"
#include "solver/output/csv_table.hpp"
#include "solver/output/restart.hpp"
#include "solver/output/vtk_series.hpp"
#include "solver/session/flow_session.hpp"
#include "solver/unsteady/bdf.hpp"
#include "solver/unsteady/case_motion.hpp"
#include "solver/unsteady/remapped_states.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <memory>
#include <sstream>

namespace cartwheel {

namespace {

/// Below this density residual (solver units) a step has converged to round-off whatever its
/// first cycle's residual was (a flow already at rest in the moving frame).
constexpr double round_off_residual = 1e-12;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point from) {
    return std::chrono::duration<double>(Clock::now() - from).count();
}

std::vector<std::string> forces_columns(int dim, const std::vector<std::string>& coefficients,
                                        const std::vector<Component>& components, bool rolling) {
    std::vector<std::string> c =
        dim == 3 ? std::vector<std::string>{"step", "time", "time_nd", "phi_deg", "delta_deg"}
                 : std::vector<std::string>{"step", "time", "time_nd", "alpha_deg"};
    for (const auto& name : coefficients) c.push_back(name);
    for (const auto& component : components)
        for (const auto& name : coefficients) c.push_back(name + "_" + component.name);
    if (rolling)
        for (const auto& name : coefficients) c.push_back("rolling_" + name);
    return c;
}

std::vector<std::string> history_columns(int dim) {
    std::vector<std::string> c{"step", "cycle", "res_rho"};
    const char* axes[] = {"x", "y", "z"};
    for (int d = 0; d < dim; ++d) c.push_back(fmt::format("res_rho_u{}", axes[d]));
    c.push_back("res_rho_E");
    return c;
}

const std::vector<std::string> steps_columns{
    "step",          "time_nd",       "inner_cycles",      "orders",
    "wall_s",        "remap_s",       "positivity_guards", "remap_defect",
    "remap_rho_max", "remap_rho_min", "remap_mixed",       "loads_settled"};

ForceMoment turned(const Eigen::Matrix3d& frame, const ForceMoment& l) {
    ForceMoment out;
    out.force = frame * l.force;
    out.moment = frame * l.moment;
    return out;
}

/// A state of an earlier time level with its time and the rotation of its body axes.
template <int Dim> struct TimeLevel {
    std::vector<Conserved<Dim>> q;
    double time = 0.0;
    Rotation<Dim> body_to_inertial = Rotation<Dim>::Identity();
    bool present() const { return !q.empty(); }
};

/// One mesh of the run and what is built on it.
template <int Dim> struct Stage {
    std::string stem; ///< its plan stem ("" for a single-mesh run)
    std::uint64_t id = 0;
    std::unique_ptr<CartesianMesh<Dim>> owned; ///< premeshed: the mesh, read from its file
    const CartesianMesh<Dim>* mesh = nullptr;
    std::unique_ptr<FlowSession<Dim>> session;
    std::unique_ptr<CaseMotion<Dim>> motion;
    std::unique_ptr<SolutionSnapshots<Dim>> snapshots;
};

/// A mesh read ahead and the operator onto it.
template <int Dim> struct ReadAhead {
    std::int64_t step = -1; ///< the first step that uses the mesh
    std::string stem;
    StepMesh<Dim> mesh;
    RemapOperator op;
};

/// The drawing placement of a domain turned by `r` about `pivot` (3D embedding of 2D).
template <int Dim> PointPlacement placement_of(const Rotation<Dim>& r, const Vec<Dim>& pivot) {
    PointPlacement p;
    for (int i = 0; i < Dim; ++i) {
        p.pivot[static_cast<std::size_t>(i)] = pivot[i];
        for (int j = 0; j < Dim; ++j) p.rotation[static_cast<std::size_t>(3 * i + j)] = r(i, j);
    }
    return p;
}

/// The motion's period in whole steps of `dt_s` seconds, or 0 (no period, or not a whole number
/// of steps).
std::int64_t period_steps_of(const Case& c) {
    const MotionSettings& m = c.motion;
    double period_s = 0.0;
    if (m.roll && m.roll->frequency_hz() != 0.0) {
        const double revolutions =
            m.canards ? m.canards->motion.profile().period_deg() / 360.0 : 1.0;
        period_s = m.roll->period_s() * revolutions;
    } else if (m.pitching) {
        period_s = m.pitching->motion.period_s();
    }
    if (!(period_s > 0.0) || !c.time.dt_s) return 0;
    const double steps = period_s / *c.time.dt_s;
    const double whole = std::round(steps);
    return whole >= 1.0 && std::abs(steps - whole) <= 1e-6 * whole
               ? static_cast<std::int64_t>(whole)
               : 0;
}

/// The total coefficients of each row of a forces table's text (the columns after the first
/// `leading`, `count` of them).
std::vector<std::vector<double>> coefficient_rows(const std::string& text, std::size_t leading,
                                                  std::size_t count) {
    std::vector<std::vector<double>> rows;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line); // the header
    while (std::getline(in, line)) {
        std::vector<double> values;
        std::istringstream fields(line);
        std::string field;
        for (std::size_t k = 0; std::getline(fields, field, ',') && k < leading + count; ++k)
            if (k >= leading) values.push_back(std::stod(field));
        if (values.size() == count) rows.push_back(std::move(values));
    }
    return rows;
}

/// Updates `p` with the loads history `rows` (one per step, the first the run's step 1).
void check_periodicity(PeriodicReport& p, const std::vector<std::vector<double>>& rows,
                       double tolerance) {
    const auto period = static_cast<std::size_t>(p.period_steps);
    if (period == 0 || rows.size() < period) return;
    const std::size_t n = rows.size();
    p.averages.assign(rows.back().size(), 0.0);
    for (std::size_t k = n - period; k < n; ++k)
        for (std::size_t e = 0; e < rows[k].size(); ++e)
            p.averages[e] += rows[k][e] / static_cast<double>(period);
    if (n < 2 * period) return;
    double change = 0.0;
    for (std::size_t k = n - period; k < n; ++k)
        for (std::size_t e = 0; e < rows[k].size(); ++e)
            change = std::max(change, std::abs(rows[k][e] - rows[k - period][e]));
    p.largest_change = change;
    if (!p.periodic && change <= tolerance) {
        p.periodic = true;
        p.periodic_at = static_cast<std::int64_t>(n);
    }
}

/// averages.csv: the last period's mean total coefficients and whether the run was periodic.
void write_averages(const std::filesystem::path& path, const PeriodicReport& p,
                    std::int64_t last_step, const std::vector<std::string>& names) {
    std::vector<std::string> columns{"first_step", "last_step",   "period_steps",
                                     "periodic",   "periodic_at", "largest_change"};
    columns.insert(columns.end(), names.begin(), names.end());
    CsvTable table(path, columns);
    std::vector<double> row{static_cast<double>(last_step - p.period_steps + 1),
                            static_cast<double>(last_step),
                            static_cast<double>(p.period_steps),
                            p.periodic ? 1.0 : 0.0,
                            static_cast<double>(p.periodic_at),
                            p.largest_change};
    row.insert(row.end(), p.averages.begin(), p.averages.end());
    table.add_row(row);
    table.flush();
}

template <int Dim>
UnsteadyReport run_dual_time(const Case& c, const CartesianMesh<Dim>* single_mesh,
                             const PremeshedPlan* plan, const UnsteadyOptions<Dim>& options,
                             std::vector<Conserved<Dim>>* final_state) {
    const auto start = Clock::now();
    if (c.time.mode != TimeSettings::Mode::unsteady)
        throw InputError(c.info.file.string() + ": time.mode is not \"unsteady\"");
    const bool writing = !options.output_folder.empty();
    if (writing) std::filesystem::create_directories(options.output_folder);
    const std::filesystem::path restart_path = options.output_folder / "restart.cwr";

    // Solver units: lengths in geometry units, speeds in a_inf; t V_inf / L_ref = t M / L.
    const double to_nd = c.freestream.mach / c.reference.length;
    const double dt = c.time.dt_nd / to_nd;
    const std::int64_t total_steps = options.max_steps >= 0 ? options.max_steps : c.time.steps;
    const int order = c.time.scheme == TimeSettings::Scheme::bdf2 ? 2 : 1;
    const double drop = c.time.inner_residual_drop;
    const double time_per_index =
        c.time_scale ? c.time.dt_nd * c.time_scale->reference_time_s() : c.time.dt_nd;

    if (plan) {
        if (plan->case_name != c.info.name || plan->dimension != Dim)
            throw InputError(fmt::format("{}: is the plan of case '{}' ({}D), not of '{}' ({}D)",
                                         (plan->folder / "steps.mk").string(), plan->case_name,
                                         plan->dimension, c.info.name, Dim));
        const double dt_s = c.time.dt_s.value_or(c.time.dt_nd);
        for (std::size_t k = 0; k < plan->step_time_s.size(); ++k) {
            const double expected = static_cast<double>(k) * dt_s;
            if (std::abs(plan->step_time_s[k] - expected) >
                1e-6 * std::max(dt_s, std::abs(expected)))
                throw InputError(fmt::format(
                    "{}: step {} is planned at t = {:.7g} s, the case's time step puts it at "
                    "{:.7g} "
                    "s: the meshes were built for another time step; re-run make (mesher plan)",
                    (plan->folder / "plan.txt").string(), k, plan->step_time_s[k], expected));
        }
    }

    UnsteadyReport report;
    report.coefficient_names = load_coefficient_names(Dim);
    std::unique_ptr<CsvTable> forces;
    CsvTable history(options.output_folder / "history.csv", history_columns(Dim));
    CsvTable steps_table(options.output_folder / "steps.csv", steps_columns);

    // Time levels n and n-1, and the step reached.
    TimeLevel<Dim> now, before;
    std::int64_t step = 0;
    std::optional<RestartData<Dim>> restart;
    // A dual-time restart resumes at its step; a steady one gives the state at t = 0.
    const bool restarting = options.restart_from.has_value();
    const RestartHeader header =
        restarting ? read_restart_header(*options.restart_from, Dim) : RestartHeader{};
    if (restarting && header.dual_time) step = header.cycle;

    auto read_mesh = [&](const std::string& stem) {
        const std::filesystem::path path = plan->mesh_path(stem);
        StepMesh<Dim> m = read_step_mesh<Dim>(path);
        if (!m.mesh.case_name.empty() && m.mesh.case_name != c.info.name)
            throw InputError(fmt::format("{}: is a mesh of case '{}', not of '{}'", path.string(),
                                         m.mesh.case_name, c.info.name));
        return m;
    };
    // The stage of a mesh: its flow levels, the motion of its components, its snapshots.
    auto make_stage = [&](std::string stem, std::uint64_t id, const CartesianMesh<Dim>* mesh,
                          std::unique_ptr<CartesianMesh<Dim>> owned, std::int64_t at_step) {
        auto stage = std::make_unique<Stage<Dim>>();
        stage->stem = std::move(stem);
        stage->id = id;
        stage->owned = std::move(owned);
        stage->mesh = stage->owned ? stage->owned.get() : mesh;
        stage->session = std::make_unique<FlowSession<Dim>>(
            c, *stage->mesh, options.multigrid_levels, stage->owned.get());
        stage->motion = std::make_unique<CaseMotion<Dim>>(c, stage->mesh->components);
        stage->snapshots = std::make_unique<SolutionSnapshots<Dim>>(
            c.output, options.output_folder, *stage->mesh, stage->session->fine(),
            stage->session->gas(), stage->session->boundary().freestream, at_step, time_per_index);
        return stage;
    };

    std::unique_ptr<Stage<Dim>> stage;
    if (plan) {
        const std::string stem = plan->mesh_of(step);
        StepMesh<Dim> m = read_mesh(stem);
        stage = make_stage(stem, m.content_id, nullptr,
                           std::make_unique<CartesianMesh<Dim>>(std::move(m.mesh)), step);
    } else {
        stage = make_stage("", options.mesh_id, single_mesh, nullptr, step);
    }
    const std::vector<Component> components = stage->mesh->components;
    const bool rolling = Dim == 3 && c.motion.roll.has_value();
    forces = std::make_unique<CsvTable>(
        options.output_folder / "forces.csv",
        forces_columns(Dim, report.coefficient_names, components, rolling));
    const Primitive<Dim> freestream_inertial = stage->session->boundary().freestream;
    const std::size_t leading_columns = Dim == 3 ? 5 : 4;
    std::vector<std::vector<double>> load_rows; // total coefficients of every step
    report.periodicity.period_steps = period_steps_of(c);
    const Gas gas = stage->session->gas();

    if (restarting && !header.dual_time) {
        // A converged steady state of the step-0 mesh as the start, its momentum taken in the
        // body axes of t = 0 (the steady solve's freestream is the unturned domain's: the start
        // is the steady flow when the motion starts at zero roll and pitch).
        RestartData<Dim> r = read_restart<Dim>(*options.restart_from, c.info.name, stage->id,
                                               stage->session->fine().cell_count());
        const MotionState<Dim> m0 = stage->motion->at(0.0);
        now.body_to_inertial = m0.body_to_inertial;
        now.q = std::move(r.state);
        spdlog::info("starting from the steady state of {} (after its {} cycles)",
                     options.restart_from->string(), r.cycle);
    } else if (restarting) {
        RestartData<Dim> r = read_restart<Dim>(*options.restart_from, c.info.name, stage->id,
                                               stage->session->fine().cell_count());
        now.q = std::move(r.state);
        now.time = r.time;
        now.body_to_inertial = stage->motion->at(now.time).body_to_inertial;
        if (step > 0) {
            before.q = std::move(r.previous_state);
            before.time = r.previous_time;
            before.body_to_inertial = stage->motion->at(before.time).body_to_inertial;
        }
        if (!forces->restore(r.forces_csv) || !history.restore(r.history_csv) ||
            !steps_table.restore(r.steps_csv))
            throw InputError(fmt::format("{}: its tables do not match this case's columns",
                                         options.restart_from->string()));
        load_rows =
            coefficient_rows(r.forces_csv, leading_columns, report.coefficient_names.size());
        spdlog::info("resuming from {} at step {}", options.restart_from->string(), step);
    } else {
        const FlowLevel<Dim>& fine = stage->session->fine();
        const MotionState<Dim> m0 = stage->motion->at(0.0);
        now.body_to_inertial = m0.body_to_inertial;
        now.q.resize(fine.cell_count());
        for (std::size_t i = 0; i < fine.cell_count(); ++i) {
            Conserved<Dim> q = options.initial_state ? options.initial_state(fine.centroid[i])
                                                     : gas.conserved<Dim>(freestream_inertial);
            const Vec<Dim> momentum = q.template segment<Dim>(1);
            q.template segment<Dim>(1) = m0.body_to_inertial.transpose() * momentum;
            now.q[i] = q;
        }
    }

    auto save_restart = [&]() {
        if (!writing) return;
        RestartData<Dim> data;
        data.case_name = c.info.name;
        data.mesh_id = stage->id;
        data.cycle = step;
        data.state = now.q;
        data.time = now.time;
        // A first step has no level before: its own state stands in (never used: BDF1 then).
        data.previous_state = before.present() ? before.q : now.q;
        data.previous_time = before.present() ? before.time : now.time;
        data.forces_csv = forces->text();
        data.history_csv = history.text();
        data.steps_csv = steps_table.text();
        write_restart(restart_path, data);
        forces->flush();
        history.flush();
        steps_table.flush();
    };

    // Premeshed: the next mesh and its operator, read while the current steps solve.
    std::future<ReadAhead<Dim>> read_ahead;
    auto start_read_ahead = [&]() {
        if (!plan) return;
        std::int64_t k = step + 1;
        while (k <= total_steps && plan->mesh_of(k) == stage->stem) ++k;
        if (k > total_steps) return;
        const std::uint64_t from_id = stage->id;
        read_ahead = std::async(std::launch::async, [&, k, from_id]() {
            ReadAhead<Dim> next;
            next.step = k;
            next.stem = plan->mesh_of(k);
            next.mesh = read_mesh(next.stem);
            const std::string& op = plan->operator_into(k);
            if (op == "identity")
                throw InputError(fmt::format("{}: plans the identity into step {}, whose mesh {} "
                                             "differs from step {}'s",
                                             (plan->folder / "steps.mk").string(), k, next.stem,
                                             k - 1));
            next.op = read_remap_operator(plan->operator_path(op), from_id, next.mesh.content_id);
            return next;
        });
    };
    start_read_ahead();

    Progress progress("physical steps",
                      static_cast<std::uint64_t>(std::max<std::int64_t>(total_steps - step, 0)));
    try {
        while (step < total_steps) {
            if (options.stop_requested && options.stop_requested()) {
                report.interrupted = true;
                spdlog::warn(
                    "stop requested after step {}: writing the restart file and the tables", step);
                break;
            }
            const auto step_start = Clock::now();
            double remap_seconds = 0.0, remap_defect = 0.0;
            double remap_rho_max = 1.0, remap_rho_min = 1.0, remap_mixed = 0.0;
            bool remapped = false;
            std::vector<Conserved<Dim>> remapped_start; // the pseudo-time start on a new mesh
            // 0. A new mesh for step n+1: carry Q^n and Q^{n-1} onto it.
            if (plan && plan->mesh_of(step + 1) != stage->stem) {
                ReadAhead<Dim> next = read_ahead.get();
                if (next.step != step + 1)
                    throw std::logic_error("read-ahead out of step with the run");
                const FlowSession<Dim>& from = *stage->session;
                const std::vector<double> from_volume = stage->mesh->volume;
                auto to = make_stage(
                    next.stem, next.mesh.content_id, nullptr,
                    std::make_unique<CartesianMesh<Dim>>(std::move(next.mesh.mesh)), step);
                RemapReport rr;
                rr.step = step + 1;
                RemapRecord<Dim> record;
                // Carried into temporaries and swapped in with the stage, so that a failure
                // leaves the last finished step's state and mesh together for the restart.
                std::vector<Conserved<Dim>> q_now =
                    remap_states<Dim>(next.op, from.fine(), from_volume, to->session->fine(),
                                      to->mesh->volume, now.q, record);
                std::vector<Conserved<Dim>> q_start = interpolated_states<Dim>(
                    next.op, from.fine(), to->session->fine(), to->mesh->volume, now.q, q_now);
                std::vector<Conserved<Dim>> q_before;
                rr.relative_defect = record.relative_defect;
                rr.largest_density_ratio = record.largest_density_ratio;
                rr.smallest_density_ratio = record.smallest_density_ratio;
                rr.non_physical = record.non_physical;
                rr.redistributed = record.redistributed;
                const bool keep_before =
                    before.present() && c.time.after_remap == TimeSettings::AfterRemap::bdf2;
                if (keep_before) {
                    RemapRecord<Dim> earlier;
                    q_before =
                        remap_states<Dim>(next.op, from.fine(), from_volume, to->session->fine(),
                                          to->mesh->volume, before.q, earlier);
                    rr.non_physical += earlier.non_physical;
                }
                stage = std::move(to);
                now.q = std::move(q_now);
                remapped_start = std::move(q_start);
                if (keep_before)
                    before.q = std::move(q_before);
                else
                    before = TimeLevel<Dim>{}; // BDF1 on this step
                rr.seconds = seconds_since(step_start);
                remap_seconds = rr.seconds;
                remap_defect = rr.relative_defect;
                remap_rho_max = rr.largest_density_ratio;
                remap_rho_min = rr.smallest_density_ratio;
                remap_mixed = static_cast<double>(rr.redistributed);
                remapped = true;
                spdlog::debug("step {}: remapped onto {}: density {:.4g} to {:.4g} of the source "
                              "field's extremes ({} non-physical), {} neighbourhoods mixed "
                              "(then {:.4g} to {:.4g}), totals changed by {:.2e} (relative)",
                              step + 1, stage->stem, record.smallest_density_ratio,
                              record.largest_density_ratio, record.non_physical,
                              record.redistributed, record.mixed_smallest_density_ratio,
                              record.mixed_largest_density_ratio, record.relative_defect);
                report.remaps.push_back(rr);
                start_read_ahead();
            }
            Stage<Dim>& st = *stage;
            FlowSession<Dim>& session = *st.session;
            const std::vector<FlowLevel<Dim>>& levels = session.levels();
            const FlowLevel<Dim>& fine = session.fine();
            Multigrid<Dim>& mg = session.multigrid();

            const double t1 = now.time + dt;
            const MotionState<Dim> m1 = st.motion->at(t1, dt);

            // 1. What the boundaries and faces see at t_{n+1}.
            BoundaryData<Dim> boundary = session.boundary();
            boundary.freestream.u = m1.body_to_inertial.transpose() * freestream_inertial.u;
            mg.set_boundary(boundary);
            for (std::size_t k = 0; k < levels.size(); ++k)
                mg.set_face_motion(k, face_motion_of(levels[k], m1.domain, m1.components));

            // 2. The earlier levels in the body axes of t_{n+1}, and the BDF source.
            std::vector<Conserved<Dim>> q_n = now.q, q_nm1;
            turn_momentum(q_n, now.body_to_inertial, m1.body_to_inertial);
            if (before.present()) {
                q_nm1 = before.q;
                turn_momentum(q_nm1, before.body_to_inertial, m1.body_to_inertial);
            }
            const BdfCoefficients bdf =
                bdf_coefficients(order, dt, before.present() ? now.time - before.time : 0.0);
            std::vector<Conserved<Dim>> source(fine.cell_count());
            for (std::size_t i = 0; i < source.size(); ++i) {
                Conserved<Dim> b = bdf.a1 * q_n[i];
                if (before.present() && bdf.a2 != 0.0) b += bdf.a2 * q_nm1[i];
                source[i] = fine.volume[i] * b;
            }
            mg.set_physical_time(bdf.a0, std::move(source));

            // 3. Pseudo time from Q^n, its extrapolation, or on a new mesh the interpolated Q^n
            //    (interpolated_states: the conservative one is far off in swept cells).
            std::vector<Conserved<Dim>>& q = mg.solution();
            if (remapped) {
                q = std::move(remapped_start);
                turn_momentum(q, now.body_to_inertial, m1.body_to_inertial);
            } else {
                q = q_n;
            }
            if (c.time.predictor == TimeSettings::Predictor::linear && before.present() &&
                !remapped)
                for (std::size_t i = 0; i < q.size(); ++i) {
                    const Conserved<Dim> guess = 2.0 * q_n[i] - q_nm1[i];
                    if (is_physical<Dim>(guess)) q[i] = guess;
                }
            const std::size_t guards_before = mg.positivity_guards();
            StepReport sr;
            sr.step = step + 1;
            sr.time_nd = t1 * to_nd;
            double first = 0.0;
            const LoadReference reference = load_reference(c, m1.incidence_deg);
            // The loads of the last fine residual (the cycle's smoothed state), for the window.
            LoadsWindow settling(static_cast<std::size_t>(c.time.inner_loads_window),
                                 c.time.inner_loads_tolerance);
            for (int cycle = 1; cycle <= c.time.inner_cycles; ++cycle) {
                mg.discretization(0).reset_positivity_fallbacks();
                mg.cycle(0);
                const Conserved<Dim> norms = residual_norms<Dim>(mg.residual(0), fine);
                if (!norms.allFinite()) {
                    const std::int64_t bad = first_non_finite<Dim>(mg.solution(), mg.residual(0));
                    const std::size_t cell = bad >= 0
                                                 ? static_cast<std::size_t>(bad)
                                                 : worst_residual_cell<Dim>(mg.residual(0), fine);
                    const Vec<Dim>& x = fine.centroid[cell];
                    throw NumericalFailure(fmt::format(
                        "step {}, inner cycle {}: non-finite solution in cell {} at ({:.6g}){}",
                        step + 1, cycle, cell,
                        fmt::join(std::vector<double>(x.data(), x.data() + Dim), ", "),
                        writing ? fmt::format("; the state after step {} is in {}", step,
                                              restart_path.string())
                                : std::string()));
                }
                if (cycle == 1) first = norms[0];
                sr.inner_cycles = cycle;
                sr.orders = norms[0] > 0.0 && first > 0.0 ? std::log10(first / norms[0])
                                                          : std::numeric_limits<double>::infinity();
                std::vector<double> row{static_cast<double>(step + 1), static_cast<double>(cycle)};
                for (int e = 0; e < Dim + 2; ++e) row.push_back(norms[e]);
                history.add_row(row);
                if (sr.orders >= drop || norms[0] <= round_off_residual) {
                    sr.converged = true;
                    break;
                }
                if (c.time.inner_loads_window > 0 &&
                    settling.add_and_check(load_coefficients(
                        Dim, turned(m1.loads_frame, session.loads().first), reference))) {
                    sr.converged = sr.loads_settled = true;
                    break;
                }
            }
            // 4. The loads of Q^{n+1} (the residual evaluation refreshes the wall fluxes).
            mg.evaluate_residual(0);
            ++step;
            before = std::move(now);
            now.q = mg.solution();
            now.time = t1;
            now.body_to_inertial = m1.body_to_inertial;

            const auto [total, per_component] = session.loads();
            const std::vector<double> coefficients =
                load_coefficients(Dim, turned(m1.loads_frame, total), reference);
            const double time_column = c.time_scale ? t1 * st.motion->seconds_per_unit()
                                                    : t1 * to_nd; // seconds where known
            std::vector<double> frow =
                Dim == 3 ? std::vector<double>{static_cast<double>(step), time_column, t1 * to_nd,
                                               m1.roll_deg, m1.deflection_deg}
                         : std::vector<double>{static_cast<double>(step), time_column, t1 * to_nd,
                                               m1.incidence_deg};
            frow.insert(frow.end(), coefficients.begin(), coefficients.end());
            if (!components.empty())
                for (const auto& l : per_component) {
                    const auto cc = load_coefficients(Dim, turned(m1.loads_frame, l), reference);
                    frow.insert(frow.end(), cc.begin(), cc.end());
                }
            if (rolling) {
                const auto cc = load_coefficients(Dim, total, reference);
                frow.insert(frow.end(), cc.begin(), cc.end());
            }
            forces->add_row(frow);
            report.coefficients.push_back(coefficients);
            load_rows.push_back(coefficients);
            PeriodicReport& periodicity = report.periodicity;
            const bool was_periodic = periodicity.periodic;
            check_periodicity(periodicity, load_rows, c.time.periodic_tolerance);
            if (periodicity.periodic && !was_periodic)
                spdlog::info("periodic at step {}: every load coefficient of the last {} steps "
                             "repeats the period before within {:.2g} (tolerance {:g})",
                             step, periodicity.period_steps, periodicity.largest_change,
                             c.time.periodic_tolerance);
            if (writing && !periodicity.averages.empty())
                write_averages(options.output_folder / "averages.csv", periodicity, step,
                               report.coefficient_names);

            sr.seconds = seconds_since(step_start);
            steps_table.add_row(
                {static_cast<double>(step), sr.time_nd, static_cast<double>(sr.inner_cycles),
                 sr.orders, sr.seconds, remap_seconds,
                 static_cast<double>(mg.positivity_guards() - guards_before), remap_defect,
                 remap_rho_max, remap_rho_min, remap_mixed, sr.loads_settled ? 1.0 : 0.0});
            report.step_reports.push_back(sr);
            if (st.snapshots->due(step)) {
                const PointPlacement place =
                    placement_of<Dim>(m1.body_to_inertial, m1.domain.pivot);
                st.snapshots->write(step, false, mg.discretization(0), now.q, mg.residual(0),
                                    c.output.frame == OutputSettings::Frame::inertial ? &place
                                                                                      : nullptr);
            }
            if (c.output.restart_every > 0 && step % c.output.restart_every == 0) save_restart();
            if (writing && step % 10 == 0) {
                forces->flush();
                history.flush();
                steps_table.flush();
            }
            progress.advance();
            spdlog::info(
                "step {:5d}/{}  t* {:.5g}  {:2d} inner cycles, {:.2f} orders{}  {} {:.5f}  {} "
                "{:.5f}  {:.2f} s{}",
                step, total_steps, sr.time_nd, sr.inner_cycles, sr.orders,
                sr.loads_settled ? " (loads settled)"
                : sr.converged   ? ""
                                 : " (cap)",
                report.coefficient_names[0], coefficients[0], report.coefficient_names[1],
                coefficients[1], sr.seconds,
                remapped ? fmt::format(" (remap {:.2f} s)", remap_seconds) : std::string());
            if (c.time.stop_when_periodic && report.periodicity.periodic) {
                spdlog::info("stopping: periodic (time.stop_when_periodic)");
                break;
            }
        }
    } catch (...) {
        // Bad input found mid-run (a mesh or operator read ahead), or a numerical failure: the
        // last finished step is kept as the restart.
        save_restart();
        if (read_ahead.valid()) read_ahead.wait();
        throw;
    }
    if (read_ahead.valid()) read_ahead.wait(); // a read-ahead beyond a stop: let it finish
    report.steps = step;
    if (final_state) {
        *final_state = now.q;
        turn_momentum(*final_state, now.body_to_inertial, Rotation<Dim>::Identity().eval());
    }
    if (writing) {
        save_restart();
        Multigrid<Dim>& mg = stage->session->multigrid();
        mg.evaluate_residual(0);
        const MotionState<Dim> m = stage->motion->at(now.time);
        const PointPlacement place = placement_of<Dim>(m.body_to_inertial, m.domain.pivot);
        stage->snapshots->write(step, true, mg.discretization(0), now.q, mg.residual(0),
                                c.output.frame == OutputSettings::Frame::inertial ? &place
                                                                                  : nullptr);
    }
    const PeriodicReport& periodicity = report.periodicity;
    if (periodicity.period_steps > 0 && !periodicity.averages.empty())
        spdlog::info("{} over the last period ({} steps, largest change from the one before "
                     "{:.3g}): averages {}",
                     periodicity.periodic
                         ? fmt::format("periodic since step {}", periodicity.periodic_at)
                         : std::string("NOT periodic"),
                     periodicity.period_steps, periodicity.largest_change,
                     fmt::join(periodicity.averages, ", "));
    else if (periodicity.period_steps > 0)
        spdlog::info("not one whole period run ({} steps a period): no averages",
                     periodicity.period_steps);
    report.seconds = seconds_since(start);
    int cycles = 0;
    double remap_seconds = 0.0;
    for (const auto& s : report.step_reports) cycles += s.inner_cycles;
    for (const auto& r : report.remaps) remap_seconds += r.seconds;
    if (!report.step_reports.empty()) {
        const double n = static_cast<double>(report.step_reports.size());
        spdlog::info(
            "unsteady: {} steps ({} this run), {:.1f} inner cycles per step, {:.2f} s per "
            "step, {:.2f} s in all ({} threads), peak memory {} bytes per cell{}",
            report.steps, report.step_reports.size(), cycles / n, report.seconds / n,
            report.seconds, solver_threads(),
            peak_memory_bytes() / std::max<std::size_t>(stage->session->fine().cell_count(), 1),
            report.remaps.empty() ? std::string()
                                  : fmt::format("; {} remaps, {:.2f} s in all ({:.1f}% of the run)",
                                                report.remaps.size(), remap_seconds,
                                                100.0 * remap_seconds / report.seconds));
    }
    return report;
}

} // namespace

template <int Dim> UnsteadyReport solve_unsteady(const Case& c, const CartesianMesh<Dim>& mesh,
                                                 const UnsteadyOptions<Dim>& options,
                                                 std::vector<Conserved<Dim>>* final_state) {
    return run_dual_time<Dim>(c, &mesh, nullptr, options, final_state);
}

template <int Dim> UnsteadyReport solve_premeshed(const Case& c, const PremeshedPlan& plan,
                                                  const UnsteadyOptions<Dim>& options,
                                                  std::vector<Conserved<Dim>>* final_state) {
    return run_dual_time<Dim>(c, nullptr, &plan, options, final_state);
}

template UnsteadyReport solve_unsteady(const Case&, const CartesianMesh<2>&,
                                       const UnsteadyOptions<2>&, std::vector<Conserved<2>>*);
template UnsteadyReport solve_unsteady(const Case&, const CartesianMesh<3>&,
                                       const UnsteadyOptions<3>&, std::vector<Conserved<3>>*);
template UnsteadyReport solve_premeshed(const Case&, const PremeshedPlan&,
                                        const UnsteadyOptions<2>&, std::vector<Conserved<2>>*);
template UnsteadyReport solve_premeshed(const Case&, const PremeshedPlan&,
                                        const UnsteadyOptions<3>&, std::vector<Conserved<3>>*);

} // namespace cartwheel
