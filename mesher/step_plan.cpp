#include "mesher/step_plan.hpp"

#include "common/core/error.hpp"
#include "common/io/atomic_output.hpp"

#include <cmath>
#include <map>
#include <numeric>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace cartwheel {

namespace {

/// `period_s` as a whole number of time steps of `dt_s`, if it is one (to 1e-9 relative).
std::optional<std::int64_t> whole_steps(double period_s, double dt_s) {
    const double n = period_s / dt_s;
    if (!std::isfinite(n) || n < 0.5 || n > 1e9) return std::nullopt;
    const double r = std::round(n);
    if (std::abs(n - r) > 1e-9 * r) return std::nullopt;
    return static_cast<std::int64_t>(r);
}

/// The period, in time steps, of what moves relative to the mesh: 1 if nothing does, nullopt
/// if the motion is not periodic in whole steps.
std::optional<std::int64_t> relative_period_steps(const Case& c) {
    std::vector<double> periods_s;
    if (c.motion.canards && c.motion.canards->mode != CanardSettings::Mode::fixed) {
        const CanardMotion& m = c.motion.canards->motion;
        periods_s.push_back(m.profile().period_deg() / std::abs(m.roll().roll_rate_deg_s()));
    }
    if (c.motion.pitching && c.motion.pitching->treatment == PitchingSettings::Treatment::relative)
        periods_s.push_back(c.motion.pitching->motion.period_s());
    if (periods_s.empty()) return 1;
    if (!c.time.dt_s) return std::nullopt;
    std::int64_t period = 1;
    for (double p : periods_s) {
        const std::optional<std::int64_t> n = whole_steps(p, *c.time.dt_s);
        if (!n) return std::nullopt;
        period = std::lcm(period, *n);
    }
    return period;
}

/// The period, in time steps, of the whole motion: the lcm of the roll's revolution, the canard
/// schedule's period and the pitch cycle; 0 if nothing moves or one is not whole in steps. A
/// free roll's revolution is not known in advance: it has no period.
std::int64_t motion_period_steps(const Case& c) {
    if (!c.time.dt_s) return 0;
    std::vector<double> periods_s;
    if (c.motion.roll && !c.motion.free_roll) periods_s.push_back(c.motion.roll->period_s());
    if (c.motion.canards && c.motion.canards->mode != CanardSettings::Mode::fixed) {
        const CanardMotion& m = c.motion.canards->motion;
        periods_s.push_back(m.profile().period_deg() / std::abs(m.roll().roll_rate_deg_s()));
    }
    if (c.motion.pitching) periods_s.push_back(c.motion.pitching->motion.period_s());
    if (periods_s.empty()) return 0;
    std::int64_t period = 1;
    for (double p : periods_s) {
        const std::optional<std::int64_t> n = whole_steps(p, *c.time.dt_s);
        if (!n) return 0;
        period = std::lcm(period, *n);
    }
    return period;
}

/// Items joined by spaces, `per_line` to a line, continued with backslashes.
std::string make_list(const std::vector<std::string>& items, std::size_t per_line = 8) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) s += (i % per_line == 0) ? " \\\n  " : " ";
        s += items[i];
    }
    return s;
}

} // namespace

std::string mesh_stem(const StepPlan& plan, std::int64_t m) {
    return fmt::format("step_{:04d}", plan.mesh_step[static_cast<std::size_t>(m)]);
}

std::string operator_stem(const StepPlan& plan, std::int64_t k) {
    const PlannedOperator& op = plan.operators[static_cast<std::size_t>(k)];
    return fmt::format("op_{:04d}_{:04d}", plan.mesh_step[static_cast<std::size_t>(op.from_mesh)],
                       plan.mesh_step[static_cast<std::size_t>(op.to_mesh)]);
}

StepPlan make_step_plan(const Case& c) {
    StepPlan plan;
    plan.case_name = c.info.name;
    plan.dimension = c.info.dimension;
    const bool steady = c.time.mode == TimeSettings::Mode::steady;
    plan.run_steps = steady ? 0 : c.time.steps;
    for (const GeometryPart& part : c.geometry.parts)
        if (const auto* file = std::get_if<FilePart>(&part.source))
            plan.inputs.push_back(file->path);

    std::int64_t count = 1;
    if (!steady) {
        plan.motion_period_steps = motion_period_steps(c);
        const std::optional<std::int64_t> period = relative_period_steps(c);
        if (period && *period <= plan.run_steps) {
            count = *period;
            plan.periodic = true;
        } else {
            count = plan.run_steps + 1;
        }
    }
    plan.steps.reserve(static_cast<std::size_t>(count));
    for (std::int64_t n = 0; n < count; ++n) plan.steps.push_back(step_placement(c, n));

    // Group the steps of one position (same_position: angles within position_tolerance_deg of
    // the mesh's first step). A linear scan over the meshes found so far would be quadratic for
    // a long non-periodic run; the meshes are indexed by their first step's leading angle (the
    // canards', else the pitch) and only those within the tolerance of a step's are compared.
    const auto leading_angle = [](const StepPlacement& p) {
        return p.canard_deg ? *p.canard_deg : p.pitch_deg ? *p.pitch_deg : 0.0;
    };
    std::multimap<double, std::int64_t> mesh_at_angle;
    for (const StepPlacement& p : plan.steps) {
        const double angle = leading_angle(p);
        std::int64_t mesh = -1;
        for (auto it = mesh_at_angle.lower_bound(angle - position_tolerance_deg);
             it != mesh_at_angle.end() && it->first <= angle + position_tolerance_deg; ++it) {
            const auto first =
                static_cast<std::size_t>(plan.mesh_step[static_cast<std::size_t>(it->second)]);
            if (p.same_position(plan.steps[first])) {
                mesh = it->second;
                break;
            }
        }
        if (mesh < 0) {
            mesh = static_cast<std::int64_t>(plan.mesh_step.size());
            mesh_at_angle.emplace(angle, mesh);
            plan.mesh_step.push_back(p.step);
            plan.mesh_uses.push_back(0);
        }
        plan.step_mesh.push_back(mesh);
        ++plan.mesh_uses[static_cast<std::size_t>(mesh)];
    }
    for (std::size_t m = 1; m < plan.mesh_uses.size(); ++m)
        if (plan.mesh_uses[m] > plan.mesh_uses[static_cast<std::size_t>(plan.base_mesh)])
            plan.base_mesh = static_cast<std::int64_t>(m);

    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> operator_of;
    const std::size_t n = plan.steps.size();
    const std::size_t pairs = plan.periodic ? n : n - 1;
    for (std::size_t i = 0; i < pairs; ++i) {
        const std::int64_t from = plan.step_mesh[i];
        const std::int64_t to = plan.step_mesh[(i + 1) % n];
        if (from == to) {
            plan.pair_operator.push_back(-1);
            continue;
        }
        auto [it, inserted] =
            operator_of.try_emplace({from, to}, static_cast<std::int64_t>(plan.operators.size()));
        if (inserted) plan.operators.push_back({from, to});
        plan.pair_operator.push_back(it->second);
    }
    return plan;
}

void write_step_makefile(const std::filesystem::path& path, const StepPlan& plan,
                         const std::filesystem::path& case_file) {
    std::vector<std::string> meshes, step_mesh, operators, pair_operator, inputs;
    for (std::size_t m = 0; m < plan.mesh_step.size(); ++m)
        meshes.push_back(mesh_stem(plan, static_cast<std::int64_t>(m)));
    for (std::int64_t m : plan.step_mesh) step_mesh.push_back(meshes[static_cast<std::size_t>(m)]);
    for (std::size_t k = 0; k < plan.operators.size(); ++k)
        operators.push_back(operator_stem(plan, static_cast<std::int64_t>(k)));
    for (std::int64_t k : plan.pair_operator)
        pair_operator.push_back(k < 0 ? "identity" : operators[static_cast<std::size_t>(k)]);
    for (const std::filesystem::path& p : plan.inputs) {
        if (p.string().find_first_of(" \t#$:%") != std::string::npos)
            throw InputError(fmt::format("{}: make cannot name a file with spaces or any of "
                                         "#$:% in a prerequisite; rename it",
                                         p.string()));
        inputs.push_back(p.string());
    }
    std::string s = fmt::format(
        "# Step plan of case '{}' ({}), written by `mesher plan`. Do not edit: the case Makefile\n"
        "# remakes it from the case file. File stems name $(OUT)/meshes/STEM.cwm and\n"
        "# $(OUT)/operators/STEM.cwo; the format is described in docs/mesher.md.\n",
        plan.case_name, case_file.string());
    s += fmt::format("PLAN_CASE := {}\n", plan.case_name);
    s += fmt::format("PLAN_DIMENSION := {}\n", plan.dimension);
    s += fmt::format("PLAN_STEPS := {}\n", plan.steps.size());
    s += fmt::format("PLAN_RUN_STEPS := {}\n", plan.run_steps);
    s += fmt::format("PLAN_PERIODIC := {}\n", plan.periodic ? "yes" : "no");
    s += fmt::format("PLAN_PERIOD_STEPS := {}\n", plan.motion_period_steps);
    s += fmt::format("PLAN_PAIRS := {}\n", plan.pair_operator.size());
    s += fmt::format("PLAN_UNIQUE_MESHES := {}\n", meshes.size());
    s += fmt::format("PLAN_OPERATOR_COUNT := {}\n", operators.size());
    s += fmt::format("PLAN_INPUTS := {}\n", make_list(inputs, 1));
    s += fmt::format("PLAN_BASE := {}\n", meshes[static_cast<std::size_t>(plan.base_mesh)]);
    s += "\n# The unique meshes; the step each is built at and the number of steps it serves.\n";
    s += fmt::format("PLAN_MESHES := {}\n", make_list(meshes));
    for (std::size_t m = 0; m < meshes.size(); ++m)
        s += fmt::format("PLAN_MESH_STEP.{0} := {1}\nPLAN_MESH_USES.{0} := {2}\n", meshes[m],
                         plan.mesh_step[m], plan.mesh_uses[m]);
    s += fmt::format("\n# Steps 0..{} in order: the mesh of each.\n", plan.steps.size() - 1);
    s += fmt::format("PLAN_STEP_MESH := {}\n", make_list(step_mesh));
    s += "\n# The operators, each from one mesh to another.\n";
    s += fmt::format("PLAN_OPERATORS := {}\n", make_list(operators));
    for (std::size_t k = 0; k < operators.size(); ++k) {
        const PlannedOperator& op = plan.operators[k];
        s += fmt::format("PLAN_OPERATOR_FROM.{} := {}\n", operators[k],
                         meshes[static_cast<std::size_t>(op.from_mesh)]);
        s += fmt::format("PLAN_OPERATOR_TO.{} := {}\n", operators[k],
                         meshes[static_cast<std::size_t>(op.to_mesh)]);
    }
    s += fmt::format("\n# Pairs (n, n+1) for n = 0..{}{}: the operator of each, or identity.\n",
                     plan.steps.size() - (plan.periodic ? 1 : 2),
                     plan.periodic ? ", the last the wrap-around pair (last step, step 0)" : "");
    s += fmt::format("PLAN_PAIR_OPERATOR := {}\n", make_list(pair_operator));
    AtomicOutput out(path, false);
    out.stream() << s;
    out.commit();
}

void write_plan_summary(const std::filesystem::path& path, const StepPlan& plan) {
    std::size_t identity = 0;
    for (std::int64_t k : plan.pair_operator) identity += k < 0 ? 1 : 0;
    std::string s;
    s += fmt::format("case           {}\n", plan.case_name);
    s += fmt::format("dimension      {}\n", plan.dimension);
    if (plan.periodic)
        s += fmt::format("steps          {} (one period; step n of the run's {} uses the mesh of "
                         "step n mod {})\n",
                         plan.steps.size(), plan.run_steps, plan.steps.size());
    else
        s += fmt::format("steps          {} (steps 0..{} of the run)\n", plan.steps.size(),
                         plan.steps.size() - 1);
    s += fmt::format("unique meshes  {}\n", plan.mesh_step.size());
    s += fmt::format("pairs          {} ({} identity, {} with an operator{})\n",
                     plan.pair_operator.size(), identity, plan.pair_operator.size() - identity,
                     plan.periodic ? "; the last is the wrap-around pair" : "");
    s += fmt::format("operators      {}\n", plan.operators.size());
    s += fmt::format("base mesh      {} (serves {} steps)\n", mesh_stem(plan, plan.base_mesh),
                     plan.mesh_uses[static_cast<std::size_t>(plan.base_mesh)]);
    s += "\nstep  time_s        canard_deg    pitch_deg     mesh       operator_to_next\n";
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const StepPlacement& p = plan.steps[i];
        const auto angle = [](const std::optional<double>& a) {
            return a ? fmt::format("{:<13.9g}", *a) : fmt::format("{:<13}", "-");
        };
        std::string next = "-";
        if (i < plan.pair_operator.size()) {
            const std::int64_t k = plan.pair_operator[i];
            next = k < 0 ? "identity" : operator_stem(plan, k);
        }
        s += fmt::format("{:<5} {:<13.7g} {} {} {:<10} {}\n", p.step, p.time_s, angle(p.canard_deg),
                         angle(p.pitch_deg), mesh_stem(plan, plan.step_mesh[i]), next);
    }
    AtomicOutput out(path, false);
    out.stream() << s;
    out.commit();
}

void run_plan(const PlanRequest& request) {
    const Case c = load_case(request.case_file);
    const StepPlan plan = make_step_plan(c);
    const std::filesystem::path summary =
        request.summary ? *request.summary : request.output.parent_path() / "plan.txt";
    write_plan_summary(summary, plan);
    write_step_makefile(request.output, plan, request.case_file);
    spdlog::info("{}: {} steps{}, {} unique meshes, {} pairs, {} operators; wrote {} and {}",
                 c.info.name, plan.steps.size(), plan.periodic ? " (one period)" : "",
                 plan.mesh_step.size(), plan.pair_operator.size(), plan.operators.size(),
                 request.output.string(), summary.string());
}

} // namespace cartwheel
