#pragma once
/// \file
/// The step plan of a case: which mesh every time step needs, which of those meshes are the
/// same, and which operators I_n^{n+1} the solver will need (`mesher plan CASE.toml -o
/// out/steps.mk`). It is what the case Makefile builds (cases/pipeline.mk).
///
/// Steps. The plan covers the steps a case's meshes must be built for:
/// - nothing moves relative to the mesh (steady; roll only; fixed canards): one step, step 0,
///   and every step of the run uses its mesh;
/// - a periodic relative motion (a canard schedule or table over N revolutions, a relative
///   pitching) whose period is a whole number P of time steps, and a run of at least P steps:
///   steps 0..P-1, one period; step n of the run uses the mesh of step n mod P, and the pair
///   (P-1, 0) (the last step to the first step of the next period) is the wrap-around pair;
/// - otherwise: steps 0..time.steps, every one of the run, without a wrap-around pair.
///
/// Placements. A step's placement is what the mesher moves at that step: the canard deflection
/// delta(t_n) (degrees) for every canard component, the relative pitch angle alpha(t_n)
/// (degrees) of the relatively pitching components: step_placement (case_geometry.hpp), the
/// very function assemble_case_surface places the components with. Steps of one position
/// (StepPlacement::same_position: angles equal to within position_tolerance_deg, 1e-9 deg)
/// share one mesh, built at the first of them (its *representative step*); the others differ
/// from it by rounding only (the reversal of schedule 1 reaches the ramp's angles to a few
/// ulps), far below what the mesh resolves.
///
/// Operators. Every consecutive pair of steps whose meshes differ needs an operator; a pair
/// mapping a mesh to itself needs none (identity steps store nothing). Pairs between the same
/// two meshes, in the same order, share one operator.

#include "common/casefile/case.hpp"
#include "mesher/case_geometry.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cartwheel {

/// One operator I between two distinct meshes (indices into StepPlan::mesh_step).
struct PlannedOperator {
    std::int64_t from_mesh = 0;
    std::int64_t to_mesh = 0;
};

/// The plan of a case (see the file comment).
struct StepPlan {
    std::string case_name;
    int dimension = 3;
    std::int64_t run_steps = 0; ///< time.steps of the case (0 when steady)
    bool periodic = false;      ///< the plan is one period and wraps around
    /// The whole motion's period in steps (roll revolution, canard schedule, pitch cycle: their
    /// lcm), 0 if nothing moves or one is not whole in steps: the default sweep of the sequential
    /// statics (cases/pipeline.mk).
    std::int64_t motion_period_steps = 0;
    std::vector<StepPlacement> steps;    ///< steps 0..steps.size()-1 of the plan
    std::vector<std::int64_t> step_mesh; ///< per step: index of its unique mesh
    std::vector<std::int64_t> mesh_step; ///< per unique mesh: its representative step
    std::vector<std::int64_t> mesh_uses; ///< per unique mesh: the steps it serves
    /// Per consecutive pair (n, n+1), and last the wrap-around pair when periodic: index into
    /// `operators`, or -1 for an identity pair (same mesh).
    std::vector<std::int64_t> pair_operator;
    std::vector<PlannedOperator> operators; ///< the distinct operators
    std::int64_t base_mesh = 0; ///< the mesh serving the most steps (the first such): the base
    std::vector<std::filesystem::path> inputs; ///< surface files the meshes are built from
};

/// Evaluates every step's placement and groups the steps. Throws InputError if the case's
/// motion cannot be evaluated (a time-dependent motion without the time scale).
StepPlan make_step_plan(const Case& c);

/// File stem of unique mesh `m`: "step_NNNN" with its representative step.
std::string mesh_stem(const StepPlan& plan, std::int64_t m);
/// File stem of operator `k`: "op_AAAA_BBBB" with the representative steps of its meshes.
std::string operator_stem(const StepPlan& plan, std::int64_t k);

/// The make fragment (variables only, no rules; see docs/mesher.md "mesher plan"), written
/// atomically. Paths are relative to the make variable $(OUT).
void write_step_makefile(const std::filesystem::path& path, const StepPlan& plan,
                         const std::filesystem::path& case_file);
/// A text summary (steps, unique meshes, pairs, operators; one line per step), atomically.
void write_plan_summary(const std::filesystem::path& path, const StepPlan& plan);

/// `mesher plan CASE.toml -o STEPS.mk [--summary PLAN.txt]`.
struct PlanRequest {
    std::filesystem::path case_file;
    std::filesystem::path output;
    std::optional<std::filesystem::path> summary; ///< default: plan.txt beside `output`
};

void run_plan(const PlanRequest& request);

} // namespace cartwheel
