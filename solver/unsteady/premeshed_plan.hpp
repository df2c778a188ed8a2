#pragma once
/// \file
/// The step plan of a premeshed case as the solver reads it: the make fragment `mesher plan`
/// writes (out/steps.mk; docs/mesher.md, "mesher plan") and the step times of its summary
/// (out/plan.txt). Which mesh file each run step uses, which operator carries the solution from
/// one step's mesh to the next.
///
/// Files, beside steps.mk: meshes/STEM.cwm (full or difference meshes: read_step_mesh) and
/// operators/STEM.cwo (remap/operator/remap_operator.hpp).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

struct PremeshedPlan {
    std::filesystem::path folder; ///< the folder of steps.mk ($(OUT) of the pipeline)
    std::string case_name;
    int dimension = 0;
    bool periodic = false;                  ///< the planned steps are one period of the run
    std::int64_t run_steps = 0;             ///< time.steps of the case the plan was made for
    std::vector<std::string> step_mesh;     ///< per planned step: the stem of its mesh
    std::vector<std::string> pair_operator; ///< per planned pair: "identity" or an operator stem
    std::vector<double> step_time_s;        ///< per planned step: its time (plan.txt), seconds

    /// The planned step run step `step` (>= 0) uses: itself, or step mod P when periodic, or 0
    /// for a plan of one step and no pairs (nothing moves relative to the mesh: every step
    /// uses it). Throws InputError if the run goes beyond a non-periodic plan.
    std::size_t planned_step(std::int64_t step) const;
    /// The mesh stem of run step `step`.
    const std::string& mesh_of(std::int64_t step) const { return step_mesh[planned_step(step)]; }
    /// The operator stem carrying run step `step` - 1 onto step `step` (>= 1), or "identity".
    const std::string& operator_into(std::int64_t step) const;
    std::filesystem::path mesh_path(const std::string& stem) const {
        return folder / "meshes" / (stem + ".cwm");
    }
    std::filesystem::path operator_path(const std::string& stem) const {
        return folder / "operators" / (stem + ".cwo");
    }
};

/// Reads `steps_mk` and the plan.txt beside it. Throws InputError (one line, naming the file)
/// if either is missing or malformed.
PremeshedPlan read_premeshed_plan(const std::filesystem::path& steps_mk);

} // namespace cartwheel
