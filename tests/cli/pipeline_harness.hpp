#pragma once
// What the pipeline tests share: running make on a copy of a case (cases/pipeline.mk), reading
// the plan it wrote (out/steps.mk), and checking what it built: every file whole, every
// operator conservative.
#include <cstddef>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace cartwheel::test {

struct Shell {
    int status = -1;
    std::string out; ///< stdout and stderr
};

/// Runs `command` with /bin/sh, stdout and stderr captured together.
Shell sh(const std::string& command);

std::string slurp(const std::filesystem::path& p);

/// Starts `command` (/bin/sh, output discarded) as the leader of a new process group, so that
/// kill(-group, SIG) reaches make and every child it started; returns the group's id.
pid_t start_group(const std::string& command);

/// Waits (at most `seconds`) until no process of `group` is left: after a signal to a group,
/// children that handle it (the solver writes its restart on SIGTERM) outlive their parents.
/// Returns false if some are still running at the deadline.
bool wait_until_group_gone(pid_t group, double seconds);

/// The words of make variable `name` (`NAME := ...`, backslash continuations) in `file`.
std::vector<std::string> make_words(const std::filesystem::path& file, const std::string& name);

/// The source tree's root.
std::filesystem::path source_dir();

/// A copy of cases/NAME (and the shared pipeline files) in a scratch folder; returns the copy.
std::filesystem::path copy_case(const std::string& name, const std::string& scratch);

/// `make -C dir BIN=<build>/bin args`.
std::string make_in(const std::filesystem::path& dir, const std::string& args);

/// A step mesh of the plan in `dir` by name (out/meshes/NAME.cwm).
std::filesystem::path plan_mesh(const std::filesystem::path& dir, const std::string& name);

/// Every file of the plan in `dir`: the meshes (read back whole: checksums, structure, a
/// difference's base and content id) and, if `operators`, the operators (present and
/// non-empty). Returns the mesh paths.
template <int Dim> std::vector<std::filesystem::path>
expect_products_whole(const std::filesystem::path& dir, bool operators = true);

/// The conservation check of a planned revolution.
struct PlanConservation {
    std::size_t operators = 0;
    double worst = 0.0; ///< largest |relative defect| of a total, over variables and operators
    std::string worst_operator; ///< where it is
    std::size_t refused_swapped =
        0; ///< operators read_remap_operator refused with the meshes swapped
};

/// Applies every operator of the plan in `dir` (the wrap-around pair included) to a smooth,
/// non-uniform state of Dim + 2 variables on its source mesh and measures the change of each
/// total; also tries each operator with its meshes swapped. Meshes are read in plan order and
/// at most two are held at a time.
template <int Dim> PlanConservation check_plan_conservation(const std::filesystem::path& dir);

} // namespace cartwheel::test
