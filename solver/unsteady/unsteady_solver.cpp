#include "solver/unsteady/unsteady_solver.hpp"

#include "common/cli/program.hpp"
#include "common/log/log.hpp"
#include "common/log/progress.hpp"
#include "solver/loads/loads.hpp"
#include "solver/motion/face_motion.hpp"
#include "solver/output/restart.hpp"
#include "solver/session/pseudo_time_iteration.hpp"
#include "solver/unsteady/bdf.hpp"
#include "solver/unsteady/dual_time_tables.hpp"
#include "solver/unsteady/free_roll_coupling.hpp"
#include "solver/unsteady/mesh_stream.hpp"
#include "solver/unsteady/periodicity.hpp"
#include "solver/unsteady/remapped_states.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

namespace cartwheel {

namespace {

/// Below this density residual (solver units) a step has converged to round-off whatever its
/// first cycle's residual was (a flow already at rest in the moving frame).
constexpr double round_off_residual = 1e-12;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point from) {
    return std::chrono::duration<double>(Clock::now() - from).count();
}

/// The drawing placement of a domain turned by `r` about `pivot` (3D embedding of 2D).
template <int Dim> PointPlacement placement_of(const Rotation<Dim>& r, const Vec<Dim>& pivot) {
    PointPlacement p;
    for (int i = 0; i < Dim; ++i) {
        p.pivot[static_cast<std::size_t>(i)] = pivot[i];
        for (int j = 0; j < Dim; ++j) p.rotation[static_cast<std::size_t>(3 * i + j)] = r(i, j);
    }
    return p;
}

/// The inner iteration's stopping rules of the case's [time] table.
PseudoTimeCriteria inner_criteria(const Case& c) {
    PseudoTimeCriteria criteria;
    criteria.residual_drop = c.time.inner_residual_drop;
    criteria.residual_floor = round_off_residual;
    criteria.loads_window = static_cast<std::size_t>(c.time.inner_loads_window);
    criteria.loads_tolerance = c.time.inner_loads_tolerance;
    return criteria;
}

/// What the remap of Q^n onto the mesh of step `step` did (`record`).
template <int Dim> RemapReport remap_report_of(std::int64_t step, const RemapRecord<Dim>& record) {
    RemapReport r;
    r.step = step;
    r.relative_defect = record.relative_defect;
    r.largest_density_ratio = record.largest_density_ratio;
    r.smallest_density_ratio = record.smallest_density_ratio;
    r.non_physical = record.non_physical;
    r.redistributed = record.redistributed;
    return r;
}

/// The remap of Q^n onto the mesh `stem` of step `step` in detail (debug level).
template <int Dim>
void log_remap(std::int64_t step, const std::string& stem, const RemapRecord<Dim>& record) {
    spdlog::debug("step {}: remapped onto {}: density {:.4g} to {:.4g} of the source field's "
                  "extremes ({} non-physical), {} neighbourhoods mixed (then {:.4g} to {:.4g}), "
                  "totals changed by {:.2e} (relative)",
                  step, stem, record.smallest_density_ratio, record.largest_density_ratio,
                  record.non_physical, record.redistributed, record.mixed_smallest_density_ratio,
                  record.mixed_largest_density_ratio, record.relative_defect);
}

/// A state of a time level with its time and the rotation of its body axes.
template <int Dim> struct TimeLevel {
    std::vector<Conserved<Dim>> q;
    double time = 0.0;
    Rotation<Dim> body_to_inertial = Rotation<Dim>::Identity();
    bool present() const { return !q.empty(); }
};

/// A step onto a new mesh: what the remap did and the state the pseudo time starts from
/// (interpolated_states: the conservative Q^n is far off in swept cells), momentum in the body
/// axes of t_n.
template <int Dim> struct MeshChange {
    RemapReport report;
    std::vector<Conserved<Dim>> start;
};

/// The inner iteration of a step: its report (but the wall time) and the smoother updates it
/// refused.
struct InnerIteration {
    StepReport report;
    std::size_t positivity_guards = 0;
};

/// One dual-time run (see unsteady_solver.hpp), on one mesh (`plan` null) or premeshed. The
/// run's state between its steps: the time levels n and n-1, the step reached, the stage of
/// the current mesh, the tables and the report.
template <int Dim> class DualTimeRun {
  public:
    /// Checks the case and the plan against each other, reads the restart's header and builds
    /// the stage of the first step. Throws InputError on a mismatch.
    DualTimeRun(const Case& c, const CartesianMesh<Dim>* single_mesh, const PremeshedPlan* plan,
                const UnsteadyOptions<Dim>& options);
    /// Runs the steps and writes the final outputs; `final_state` as solve_unsteady's.
    UnsteadyReport run(std::vector<Conserved<Dim>>* final_state);

  private:
    /// Throws InputError if the plan is another case's or was made for another time step.
    void check_plan() const;

    /// The state at the run's first step: from a steady restart, a dual-time one, or the
    /// initial state (the freestream unless the options give one).
    void start();
    void start_from_steady_restart();
    void resume_dual_time_restart();
    void start_from_initial_state();
    /// A free roll's level 0: the loads of the initial state with the motion at t = 0.
    void start_free_roll();
    /// The motion at solver time t reached by a step dt, a free roll at `roll` (ignored
    /// otherwise).
    MotionState<Dim> motion_at(double t, double dt, const std::optional<RollState>& roll) const {
        return m_stage->motion->at(t, dt, roll ? &*roll : nullptr);
    }
    /// A free roll's level n; none without.
    std::optional<RollState> roll_now() const {
        return m_free_roll ? std::optional<RollState>(m_free_roll->now()) : std::nullopt;
    }
    /// Writes the restart of the step reached and flushes the tables (nothing if not writing).
    void save_restart();

    /// The steps until the last, a stop request or periodicity; on a failure the restart of
    /// the last finished step is written before the exception goes on.
    void march();
    /// One step n -> n+1; false if the run stops there (time.stop_when_periodic).
    bool take_step(Progress& progress);
    /// 0. A new mesh for step n+1: Q^n and Q^{n-1} carried onto it, its stage made current.
    std::optional<MeshChange<Dim>> remap_onto_next_mesh(Clock::time_point step_start);
    /// 1-3. The boundaries and faces at t_{n+1}, the BDF source, the pseudo-time start.
    void prepare_step(const MotionState<Dim>& m1, std::vector<Conserved<Dim>>* remapped_start);
    /// The freestream in the body axes of t_{n+1} and every level's face motion.
    void set_motion(const MotionState<Dim>& m1);
    /// The BDF source of the earlier levels `q_n`, `q_nm1` (body axes of t_{n+1}).
    void set_bdf_source(const std::vector<Conserved<Dim>>& q_n,
                        const std::vector<Conserved<Dim>>& q_nm1);
    /// 3. The multigrid cycles in pseudo time at t_{n+1} = `t1`, to the drop, the round-off
    /// floor, settled loads or the cap; history.csv gets each cycle.
    InnerIteration iterate_in_pseudo_time(double t1, const MotionState<Dim>& m1);
    /// 4. Q^{n+1} made level n, its loads, the rows of forces.csv and steps.csv, periodicity,
    /// the snapshot and restart when due. Returns the step's total coefficients.
    std::vector<double> record_step(InnerIteration& inner, double t1, const MotionState<Dim>& m1,
                                    const RemapReport& remap, Clock::time_point step_start);
    /// The load coefficients of the last residual evaluation, as forces.csv has them.
    StepCoefficients step_coefficients(const MotionState<Dim>& m1) const;
    /// The run's loads history with the last step's totals added; logs when it turns periodic.
    void update_periodicity(const std::vector<double>& coefficients);
    /// The VTK snapshot of Q^n at step n (the motion `m` places the domain, if drawn inertial).
    void write_snapshot(const MotionState<Dim>& m, bool final);
    void log_step(const StepReport& s, const std::vector<double>& coefficients,
                  const std::optional<MeshChange<Dim>>& change) const;

    /// The final state, restart and snapshot, and the run's summary in the log.
    void finish(std::vector<Conserved<Dim>>* final_state);
    void log_summary() const;

    const Case& m_case;
    const PremeshedPlan* m_plan;
    const UnsteadyOptions<Dim>& m_options;
    const Clock::time_point m_start = Clock::now();
    const bool m_writing;
    const std::filesystem::path m_restart_path;
    // Solver units: lengths in geometry units, speeds in a_inf; t V_inf / L_ref = t M / L.
    const double m_to_nd;
    const double m_dt;
    const std::int64_t m_total_steps;
    const int m_bdf_order;
    /// The time between snapshot indices (steps): seconds where the case has a time scale, else t*.
    const double m_time_per_index;

    UnsteadyReport m_report;
    MeshStream<Dim> m_meshes;
    TimeLevel<Dim> m_now, m_before;
    std::int64_t m_step = 0;
    bool m_resuming = false; ///< from a dual-time restart (a steady one starts at t = 0)
    std::unique_ptr<Stage<Dim>> m_stage;
    std::vector<Component> m_components;
    bool m_rolling = false;
    std::unique_ptr<DualTimeTables<Dim>> m_tables;
    Primitive<Dim> m_freestream_inertial;
    std::vector<std::vector<double>> m_load_rows; ///< total coefficients of every step
    std::optional<FreeRollCoupling> m_free_roll;  ///< motion.roll.free: the roll's levels
};

template <int Dim>
DualTimeRun<Dim>::DualTimeRun(const Case& c, const CartesianMesh<Dim>* single_mesh,
                              const PremeshedPlan* plan, const UnsteadyOptions<Dim>& options)
    : m_case(c), m_plan(plan), m_options(options), m_writing(!options.output_folder.empty()),
      m_restart_path(options.output_folder / "restart.cwr"),
      m_to_nd(c.freestream.mach / c.reference.length), m_dt(c.time.dt_nd / m_to_nd),
      m_total_steps(options.max_steps >= 0 ? options.max_steps : c.time.steps),
      m_bdf_order(c.time.scheme == TimeSettings::Scheme::bdf2 ? 2 : 1),
      m_time_per_index(c.time_scale ? c.time.dt_nd * c.time_scale->reference_time_s()
                                    : c.time.dt_nd),
      m_meshes(c, plan, options, m_time_per_index) {
    if (c.time.mode != TimeSettings::Mode::unsteady)
        throw InputError(c.info.file.string() + ": time.mode is not \"unsteady\"");
    if (m_writing) std::filesystem::create_directories(options.output_folder);
    if (m_plan) check_plan();
    m_report.coefficient_names = load_coefficient_names(Dim);
    if (options.restart_from) {
        const RestartHeader header = read_restart_header(*options.restart_from, Dim);
        m_resuming = header.dual_time;
        if (m_resuming) m_step = header.cycle;
    }
    m_stage = m_meshes.first_stage(single_mesh, m_step);
    m_components = m_stage->mesh->components;
    m_rolling = Dim == 3 && c.motion.roll.has_value();
    if (c.motion.free_roll) m_free_roll.emplace(c, m_stage->motion->seconds_per_unit());
    m_tables =
        std::make_unique<DualTimeTables<Dim>>(options.output_folder, m_report.coefficient_names,
                                              m_components, m_rolling, m_free_roll.has_value());
    m_freestream_inertial = m_stage->session->boundary().freestream;
    m_report.periodicity.period_steps = period_steps_of(c);
}

template <int Dim> void DualTimeRun<Dim>::check_plan() const {
    const Case& c = m_case;
    if (m_plan->case_name != c.info.name || m_plan->dimension != Dim)
        throw InputError(fmt::format("{}: is the plan of case '{}' ({}D), not of '{}' ({}D)",
                                     (m_plan->folder / "steps.mk").string(), m_plan->case_name,
                                     m_plan->dimension, c.info.name, Dim));
    const double dt_s = c.time.dt_s.value_or(c.time.dt_nd);
    for (std::size_t k = 0; k < m_plan->step_time_s.size(); ++k) {
        const double expected = static_cast<double>(k) * dt_s;
        if (std::abs(m_plan->step_time_s[k] - expected) > 1e-6 * std::max(dt_s, std::abs(expected)))
            throw InputError(fmt::format(
                "{}: step {} is planned at t = {:.7g} s, the case's time step puts it at {:.7g} "
                "s: the meshes were built for another time step; re-run make (mesher plan)",
                (m_plan->folder / "plan.txt").string(), k, m_plan->step_time_s[k], expected));
    }
}

template <int Dim> UnsteadyReport DualTimeRun<Dim>::run(std::vector<Conserved<Dim>>* final_state) {
    start();
    march();
    finish(final_state);
    return m_report;
}

template <int Dim> void DualTimeRun<Dim>::start() {
    if (!m_options.restart_from)
        start_from_initial_state();
    else if (m_resuming)
        resume_dual_time_restart();
    else
        start_from_steady_restart();
    if (m_free_roll && !m_resuming) start_free_roll();
}

template <int Dim> void DualTimeRun<Dim>::start_free_roll() {
    // The trapezoidal rule of the first step needs the moment at t = 0: that of the initial
    // state in the motion at t = 0 (the faces and walls moving at the initial rate).
    set_motion(motion_at(0.0, 0.0, roll_now()));
    Multigrid<Dim>& mg = m_stage->session->multigrid();
    mg.solution() = m_now.q;
    mg.evaluate_residual(0);
    m_free_roll->start(m_stage->session->loads().first);
    spdlog::info("free roll from phi {:.4g} deg at {:.6g} Hz, C_l about the roll axis {:.6g} "
                 "(inertia_nd {:g})",
                 m_free_roll->now().phi_deg, m_free_roll->now().rate_deg_s / 360.0,
                 m_free_roll->rolling_moment_coefficient(), m_case.motion.free_roll->inertia_nd);
}

template <int Dim> void DualTimeRun<Dim>::start_from_steady_restart() {
    // A converged steady state of the step-0 mesh as the start, its momentum taken in the body
    // axes of t = 0 (the steady solve's freestream is the unturned domain's: the start is the
    // steady flow when the motion starts at zero roll and pitch).
    RestartData<Dim> r = read_restart<Dim>(*m_options.restart_from, m_case.info.name, m_stage->id,
                                           m_stage->session->fine().cell_count());
    m_now.body_to_inertial = motion_at(0.0, 0.0, roll_now()).body_to_inertial;
    m_now.q = std::move(r.state);
    spdlog::info("starting from the steady state of {} (after its {} cycles)",
                 m_options.restart_from->string(), r.cycle);
}

template <int Dim> void DualTimeRun<Dim>::resume_dual_time_restart() {
    RestartData<Dim> r = read_restart<Dim>(*m_options.restart_from, m_case.info.name, m_stage->id,
                                           m_stage->session->fine().cell_count());
    const std::string file = m_options.restart_from->string();
    if (m_free_roll.has_value() != !r.free_roll.empty())
        throw InputError(fmt::format("{}: was written by a run {} a free roll, this case {}", file,
                                     r.free_roll.empty() ? "without" : "with",
                                     m_free_roll ? "has one (motion.roll.free)" : "has none"));
    if (m_free_roll) m_free_roll->resume(r.free_roll, file);
    m_now.q = std::move(r.state);
    m_now.time = r.time;
    m_now.body_to_inertial = motion_at(m_now.time, 0.0, roll_now()).body_to_inertial;
    if (m_step > 0) {
        m_before.q = std::move(r.previous_state);
        m_before.time = r.previous_time;
        m_before.body_to_inertial =
            motion_at(m_before.time, 0.0, m_free_roll ? m_free_roll->before() : std::nullopt)
                .body_to_inertial;
    }
    if (!m_tables->restore(r))
        throw InputError(fmt::format("{}: its tables do not match this case's columns",
                                     m_options.restart_from->string()));
    m_load_rows = m_tables->total_coefficients(r.forces_csv);
    spdlog::info("resuming from {} at step {}", m_options.restart_from->string(), m_step);
}

template <int Dim> void DualTimeRun<Dim>::start_from_initial_state() {
    const FlowLevel<Dim>& fine = m_stage->session->fine();
    const Gas gas = m_stage->session->gas();
    const MotionState<Dim> m0 = motion_at(0.0, 0.0, roll_now());
    m_now.body_to_inertial = m0.body_to_inertial;
    m_now.q.resize(fine.cell_count());
    for (std::size_t i = 0; i < fine.cell_count(); ++i) {
        Conserved<Dim> q = m_options.initial_state ? m_options.initial_state(fine.centroid[i])
                                                   : gas.conserved<Dim>(m_freestream_inertial);
        const Vec<Dim> momentum = q.template segment<Dim>(1);
        q.template segment<Dim>(1) = m0.body_to_inertial.transpose() * momentum;
        m_now.q[i] = q;
    }
}

template <int Dim> void DualTimeRun<Dim>::save_restart() {
    if (!m_writing) return;
    RestartData<Dim> data;
    data.case_name = m_case.info.name;
    data.mesh_id = m_stage->id;
    data.cycle = m_step;
    data.state = m_now.q;
    data.time = m_now.time;
    // A first step has no level before: its own state stands in (never used: BDF1 then).
    data.previous_state = m_before.present() ? m_before.q : m_now.q;
    data.previous_time = m_before.present() ? m_before.time : m_now.time;
    if (m_free_roll) data.free_roll = m_free_roll->record();
    m_tables->store(data);
    write_restart(m_restart_path, data);
    m_tables->flush();
}

template <int Dim> void DualTimeRun<Dim>::march() {
    m_meshes.read_ahead(m_step, *m_stage, m_total_steps);
    Progress progress("physical steps", static_cast<std::uint64_t>(
                                            std::max<std::int64_t>(m_total_steps - m_step, 0)));
    try {
        while (m_step < m_total_steps) {
            if (m_options.stop_requested && m_options.stop_requested()) {
                m_report.interrupted = true;
                spdlog::warn("stop requested after step {}: writing the restart file and the "
                             "tables",
                             m_step);
                break;
            }
            if (!take_step(progress)) break;
        }
    } catch (...) {
        // Bad input found mid-run (a mesh or operator read ahead), or a numerical failure: the
        // last finished step is kept as the restart.
        save_restart();
        m_meshes.wait();
        throw;
    }
    m_meshes.wait(); // a read-ahead beyond a stop: let it finish
}

template <int Dim> bool DualTimeRun<Dim>::take_step(Progress& progress) {
    const auto step_start = Clock::now();
    std::optional<MeshChange<Dim>> change = remap_onto_next_mesh(step_start);
    const double t1 = m_now.time + m_dt;
    // A free roll: the motion predicted from its levels n and n-1.
    std::optional<RollState> roll1;
    if (m_free_roll) roll1 = m_free_roll->predict(m_dt);
    const MotionState<Dim> m1 = motion_at(t1, m_dt, roll1);
    prepare_step(m1, change ? &change->start : nullptr);
    InnerIteration inner = iterate_in_pseudo_time(t1, m1);
    const std::vector<double> coefficients =
        record_step(inner, t1, m1, change ? change->report : RemapReport{}, step_start);
    progress.advance();
    log_step(inner.report, coefficients, change);
    if (m_case.time.stop_when_periodic && m_report.periodicity.periodic) {
        spdlog::info("stopping: periodic (time.stop_when_periodic)");
        return false;
    }
    return true;
}

template <int Dim> std::optional<MeshChange<Dim>>
DualTimeRun<Dim>::remap_onto_next_mesh(Clock::time_point step_start) {
    if (!m_meshes.changes_mesh(m_step + 1, *m_stage)) return std::nullopt;
    ReadAhead<Dim> next = m_meshes.take(m_step + 1);
    const FlowLevel<Dim>& from = m_stage->session->fine();
    const std::vector<double>& from_volume = m_stage->mesh->volume;
    std::unique_ptr<Stage<Dim>> to = m_meshes.stage_of(next, m_step);
    const FlowLevel<Dim>& onto = to->session->fine();
    const std::vector<double>& onto_volume = to->mesh->volume;
    // Carried into temporaries and swapped in with the stage, so that a failure leaves the last
    // finished step's state and mesh together for the restart.
    RemapRecord<Dim> record;
    std::vector<Conserved<Dim>> q_now =
        remap_states<Dim>(next.op, from, from_volume, onto, onto_volume, m_now.q, record);
    MeshChange<Dim> change;
    change.start = interpolated_states<Dim>(next.op, from, onto, onto_volume, m_now.q, q_now);
    change.report = remap_report_of(m_step + 1, record);
    // BDF2 needs Q^{n-1} on the new mesh too; time.after_remap = "bdf1" drops it.
    const bool keep_before =
        m_before.present() && m_case.time.after_remap == TimeSettings::AfterRemap::bdf2;
    std::vector<Conserved<Dim>> q_before;
    if (keep_before) {
        RemapRecord<Dim> earlier;
        q_before =
            remap_states<Dim>(next.op, from, from_volume, onto, onto_volume, m_before.q, earlier);
        change.report.non_physical += earlier.non_physical;
    }
    m_stage = std::move(to);
    m_now.q = std::move(q_now);
    if (keep_before)
        m_before.q = std::move(q_before);
    else
        m_before = TimeLevel<Dim>{}; // BDF1 on this step
    change.report.seconds = seconds_since(step_start);
    log_remap(m_step + 1, m_stage->stem, record);
    m_report.remaps.push_back(change.report);
    m_meshes.read_ahead(m_step, *m_stage, m_total_steps);
    return change;
}

template <int Dim>
void DualTimeRun<Dim>::prepare_step(const MotionState<Dim>& m1,
                                    std::vector<Conserved<Dim>>* remapped_start) {
    // 1. What the boundaries and faces see at t_{n+1}.
    set_motion(m1);
    // 2. The earlier levels in the body axes of t_{n+1}, and the BDF source.
    std::vector<Conserved<Dim>> q_n = m_now.q, q_nm1;
    turn_momentum(q_n, m_now.body_to_inertial, m1.body_to_inertial);
    if (m_before.present()) {
        q_nm1 = m_before.q;
        turn_momentum(q_nm1, m_before.body_to_inertial, m1.body_to_inertial);
    }
    set_bdf_source(q_n, q_nm1);
    // 3. Pseudo time from Q^n, its extrapolation, or on a new mesh the interpolated Q^n.
    std::vector<Conserved<Dim>>& q = m_stage->session->multigrid().solution();
    if (remapped_start) {
        q = std::move(*remapped_start);
        turn_momentum(q, m_now.body_to_inertial, m1.body_to_inertial);
    } else {
        q = q_n;
    }
    if (m_case.time.predictor == TimeSettings::Predictor::linear && m_before.present() &&
        !remapped_start)
        for (std::size_t i = 0; i < q.size(); ++i) {
            const Conserved<Dim> guess = 2.0 * q_n[i] - q_nm1[i];
            if (is_physical<Dim>(guess)) q[i] = guess;
        }
}

template <int Dim> void DualTimeRun<Dim>::set_motion(const MotionState<Dim>& m1) {
    FlowSession<Dim>& session = *m_stage->session;
    Multigrid<Dim>& mg = session.multigrid();
    BoundaryData<Dim> boundary = session.boundary();
    boundary.freestream.u = m1.body_to_inertial.transpose() * m_freestream_inertial.u;
    mg.set_boundary(boundary);
    const std::vector<FlowLevel<Dim>>& levels = session.levels();
    for (std::size_t k = 0; k < levels.size(); ++k)
        mg.set_face_motion(k, face_motion_of(levels[k], m1.domain, m1.components));
}

template <int Dim> void DualTimeRun<Dim>::set_bdf_source(const std::vector<Conserved<Dim>>& q_n,
                                                         const std::vector<Conserved<Dim>>& q_nm1) {
    const FlowLevel<Dim>& fine = m_stage->session->fine();
    const BdfCoefficients bdf =
        bdf_coefficients(m_bdf_order, m_dt, m_before.present() ? m_now.time - m_before.time : 0.0);
    std::vector<Conserved<Dim>> source(fine.cell_count());
    for (std::size_t i = 0; i < source.size(); ++i) {
        Conserved<Dim> b = bdf.a1 * q_n[i];
        if (m_before.present() && bdf.a2 != 0.0) b += bdf.a2 * q_nm1[i];
        source[i] = fine.volume[i] * b;
    }
    m_stage->session->multigrid().set_physical_time(bdf.a0, std::move(source));
}

template <int Dim>
InnerIteration DualTimeRun<Dim>::iterate_in_pseudo_time(double t1, const MotionState<Dim>& m1) {
    const FlowSession<Dim>& session = *m_stage->session;
    Multigrid<Dim>& mg = m_stage->session->multigrid();
    const std::size_t guards_before = mg.positivity_guards();
    InnerIteration inner;
    StepReport& sr = inner.report;
    sr.step = m_step + 1;
    sr.time_nd = t1 * m_to_nd;
    const LoadReference reference = load_reference(m_case, m1.incidence_deg);
    PseudoTimeIteration<Dim> iteration(mg, session.fine(), inner_criteria(m_case));
    for (int cycle = 1; cycle <= m_case.time.inner_cycles; ++cycle) {
        const Conserved<Dim>& norms = iteration.cycle();
        if (const std::optional<CycleFailure>& failure = iteration.failure())
            throw NumericalFailure(fmt::format(
                "step {}, inner cycle {}: {} in {}{}", m_step + 1, cycle,
                failure->non_finite_cell >= 0 ? "non-finite solution" : "residual overflow",
                cell_location(session.fine(), failure->cell),
                m_writing ? fmt::format("; the state after step {} is in {}", m_step,
                                        m_restart_path.string())
                          : std::string()));
        sr.inner_cycles = cycle;
        sr.orders = iteration.orders();
        m_tables->add_inner_cycle(m_step + 1, cycle, norms);
        if (iteration.residual_converged()) {
            sr.converged = true;
            break;
        }
        // The loads of the last fine residual (the cycle's smoothed state).
        if (iteration.watches_loads() &&
            iteration.loads_settled(
                load_coefficients(Dim, turned(m1.loads_frame, session.loads().first), reference))) {
            sr.converged = sr.loads_settled = true;
            break;
        }
    }
    inner.positivity_guards = mg.positivity_guards() - guards_before;
    return inner;
}

template <int Dim> std::vector<double>
DualTimeRun<Dim>::record_step(InnerIteration& inner, double t1, const MotionState<Dim>& m1,
                              const RemapReport& remap, Clock::time_point step_start) {
    // The loads of Q^{n+1} (the residual evaluation refreshes the wall fluxes).
    m_stage->session->multigrid().evaluate_residual(0);
    StepReport& sr = inner.report;
    // A free roll: its level n+1 corrected with the moment reached, which the run carries on
    // (the state's body axes, the tables, the snapshot); the loads stay in the frame the step
    // was solved in (m1: the predicted angle, O(dt^3) from the corrected one).
    MotionState<Dim> reached = m1;
    if (m_free_roll) {
        m_free_roll->correct(t1, m_stage->session->loads().first);
        reached = motion_at(t1, m_dt, m_free_roll->now());
        sr.roll_deg = reached.roll_deg;
        sr.roll_rate_hz = reached.roll_rate_hz;
        sr.predicted_roll_rate_hz = m_free_roll->predicted_rate_hz();
        sr.axis_rolling_moment = m_free_roll->rolling_moment_coefficient();
    }
    ++m_step;
    m_before = std::move(m_now);
    m_now.q = m_stage->session->multigrid().solution();
    m_now.time = t1;
    m_now.body_to_inertial = reached.body_to_inertial;

    const StepCoefficients coefficients = step_coefficients(m1);
    const double time_column = m_case.time_scale ? t1 * m_stage->motion->seconds_per_unit()
                                                 : t1 * m_to_nd; // seconds where known
    m_tables->add_forces(m_step, time_column, t1 * m_to_nd, reached, coefficients);
    m_report.coefficients.push_back(coefficients.total);
    update_periodicity(coefficients.total);

    sr.seconds = seconds_since(step_start);
    m_tables->add_step(sr, inner.positivity_guards, remap);
    m_report.step_reports.push_back(sr);
    if (m_stage->snapshots->due(m_step)) write_snapshot(reached, false);
    if (m_case.output.restart_every > 0 && m_step % m_case.output.restart_every == 0)
        save_restart();
    if (m_writing && m_step % 10 == 0) m_tables->flush();
    return coefficients.total;
}

template <int Dim>
StepCoefficients DualTimeRun<Dim>::step_coefficients(const MotionState<Dim>& m1) const {
    const LoadReference reference = load_reference(m_case, m1.incidence_deg);
    const auto [total, per_component] = m_stage->session->loads();
    StepCoefficients c;
    c.total = load_coefficients(Dim, turned(m1.loads_frame, total), reference);
    if (!m_components.empty())
        for (const auto& l : per_component)
            c.per_component.push_back(load_coefficients(Dim, turned(m1.loads_frame, l), reference));
    if (m_rolling) c.rolling_total = load_coefficients(Dim, total, reference);
    return c;
}

template <int Dim>
void DualTimeRun<Dim>::update_periodicity(const std::vector<double>& coefficients) {
    m_load_rows.push_back(coefficients);
    PeriodicReport& periodicity = m_report.periodicity;
    const bool was_periodic = periodicity.periodic;
    check_periodicity(periodicity, m_load_rows, m_case.time.periodic_tolerance);
    if (periodicity.periodic && !was_periodic)
        spdlog::info("periodic at step {}: every load coefficient of the last {} steps repeats "
                     "the period before within {:.2g} (tolerance {:g})",
                     m_step, periodicity.period_steps, periodicity.largest_change,
                     m_case.time.periodic_tolerance);
    if (m_writing && !periodicity.averages.empty())
        write_averages(m_options.output_folder / "averages.csv", periodicity, m_step,
                       m_report.coefficient_names);
}

template <int Dim> void DualTimeRun<Dim>::write_snapshot(const MotionState<Dim>& m, bool final) {
    Multigrid<Dim>& mg = m_stage->session->multigrid();
    const PointPlacement place = placement_of<Dim>(m.body_to_inertial, m.domain.pivot);
    m_stage->snapshots->write(m_step, final, mg.discretization(0), m_now.q, mg.residual(0),
                              m_case.output.frame == OutputSettings::Frame::inertial ? &place
                                                                                     : nullptr);
}

template <int Dim>
void DualTimeRun<Dim>::log_step(const StepReport& s, const std::vector<double>& coefficients,
                                const std::optional<MeshChange<Dim>>& change) const {
    const std::vector<std::string>& names = m_report.coefficient_names;
    spdlog::info("step {:5d}/{}  t* {:.5g}  {:2d} inner cycles, {:.2f} orders{}  {} {:.5f}  {} "
                 "{:.5f}{}  {:.2f} s{}",
                 s.step, m_total_steps, s.time_nd, s.inner_cycles, s.orders,
                 s.loads_settled ? " (loads settled)"
                 : s.converged   ? ""
                                 : " (cap)",
                 names[0], coefficients[0], names[1], coefficients[1],
                 m_free_roll ? fmt::format("  phi {:.2f} deg  p {:.5f} Hz  C_l(axis) {:.5f}",
                                           s.roll_deg, s.roll_rate_hz, s.axis_rolling_moment)
                             : std::string(),
                 s.seconds,
                 change ? fmt::format(" (remap {:.2f} s)", change->report.seconds) : std::string());
}

template <int Dim> void DualTimeRun<Dim>::finish(std::vector<Conserved<Dim>>* final_state) {
    m_report.steps = m_step;
    if (final_state) {
        *final_state = m_now.q;
        turn_momentum(*final_state, m_now.body_to_inertial, Rotation<Dim>::Identity().eval());
    }
    if (m_writing) {
        save_restart();
        m_stage->session->multigrid().evaluate_residual(0);
        write_snapshot(motion_at(m_now.time, 0.0, roll_now()), true);
    }
    log_periodicity(m_report.periodicity);
    m_report.seconds = seconds_since(m_start);
    log_summary();
}

template <int Dim> void DualTimeRun<Dim>::log_summary() const {
    const UnsteadyReport& r = m_report;
    if (r.step_reports.empty()) return;
    int cycles = 0;
    double remap_seconds = 0.0;
    for (const auto& s : r.step_reports) cycles += s.inner_cycles;
    for (const auto& remap : r.remaps) remap_seconds += remap.seconds;
    const double n = static_cast<double>(r.step_reports.size());
    spdlog::info(
        "unsteady: {} steps ({} this run), {:.1f} inner cycles per step, {:.2f} s per step, "
        "{:.2f} s in all ({} threads), peak memory {} bytes per cell{}",
        r.steps, r.step_reports.size(), cycles / n, r.seconds / n, r.seconds, solver_threads(),
        peak_memory_bytes() / std::max<std::size_t>(m_stage->session->fine().cell_count(), 1),
        r.remaps.empty()
            ? std::string()
            : fmt::format("; {} remaps, {:.2f} s in all ({:.1f}% of the run)", r.remaps.size(),
                          remap_seconds, 100.0 * remap_seconds / r.seconds));
}

} // namespace

template <int Dim> UnsteadyReport solve_unsteady(const Case& c, const CartesianMesh<Dim>& mesh,
                                                 const UnsteadyOptions<Dim>& options,
                                                 std::vector<Conserved<Dim>>* final_state) {
    return DualTimeRun<Dim>(c, &mesh, nullptr, options).run(final_state);
}

template <int Dim> UnsteadyReport solve_premeshed(const Case& c, const PremeshedPlan& plan,
                                                  const UnsteadyOptions<Dim>& options,
                                                  std::vector<Conserved<Dim>>* final_state) {
    return DualTimeRun<Dim>(c, nullptr, &plan, options).run(final_state);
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
