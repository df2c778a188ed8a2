#pragma once
/// \file
/// The meshes of a dual-time run as its steps reach them. A run on one mesh has one stage; a
/// premeshed run has a stage per stretch of steps on the same step mesh, and reads the next
/// mesh and the operator onto it (I_n^{n+1}) in the background while the current steps solve,
/// so that only what the current step needs, and the next mesh, stay in memory.

#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "common/mesh/mesh_difference.hpp"
#include "remap/operator/remap_operator.hpp"
#include "solver/output/vtk_series.hpp"
#include "solver/session/flow_session.hpp"
#include "solver/unsteady/case_motion.hpp"
#include "solver/unsteady/premeshed_plan.hpp"
#include "solver/unsteady/unsteady_solver.hpp"

#include <cstdint>
#include <future>
#include <memory>
#include <string>

namespace cartwheel {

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

/// Builds the stages of a run (`plan` null: one mesh) and, premeshed, reads ahead. Holds
/// references to the case, the plan and the options, which must outlive it.
template <int Dim> class MeshStream {
  public:
    /// The snapshots of every stage number their files by step, `time_per_index` apart.
    MeshStream(const Case& c, const PremeshedPlan* plan, const UnsteadyOptions<Dim>& options,
               double time_per_index);
    MeshStream(const MeshStream&) = delete;
    MeshStream& operator=(const MeshStream&) = delete;
    ~MeshStream() { wait(); }

    /// The stage of the run's first step, `step` (a resumed run's): the plan's mesh of that
    /// step, or `single_mesh` (bound to options.mesh_id).
    std::unique_ptr<Stage<Dim>> first_stage(const CartesianMesh<Dim>* single_mesh,
                                            std::int64_t step) const;
    /// True if step `step` (premeshed) has another mesh than `current`.
    bool changes_mesh(std::int64_t step, const Stage<Dim>& current) const {
        return m_plan && m_plan->mesh_of(step) != current.stem;
    }
    /// Premeshed: starts reading the mesh of the first step after `step` (up to `last_step`)
    /// whose mesh is not `current`'s, and the operator onto it.
    void read_ahead(std::int64_t step, const Stage<Dim>& current, std::int64_t last_step);
    /// The mesh read ahead for step `step` and its operator (waits for the read; rethrows what
    /// failed in it). Throws std::logic_error if it was read for another step.
    ReadAhead<Dim> take(std::int64_t step);
    /// The stage of the mesh `next` read ahead (its mesh moved out of it), its snapshots
    /// numbered from `at_step`.
    std::unique_ptr<Stage<Dim>> stage_of(ReadAhead<Dim>& next, std::int64_t at_step) const;
    /// Waits for a read-ahead under way (one beyond a stop, or after a failure).
    void wait() {
        if (m_read_ahead.valid()) m_read_ahead.wait();
    }

  private:
    /// The plan's mesh `stem`; throws InputError if it is another case's.
    StepMesh<Dim> read_mesh(const std::string& stem) const;
    std::unique_ptr<Stage<Dim>> make_stage(std::string stem, std::uint64_t id,
                                           const CartesianMesh<Dim>* mesh,
                                           std::unique_ptr<CartesianMesh<Dim>> owned,
                                           std::int64_t at_step) const;

    const Case& m_case;
    const PremeshedPlan* m_plan;
    const UnsteadyOptions<Dim>& m_options;
    double m_time_per_index;
    std::future<ReadAhead<Dim>> m_read_ahead;
};

} // namespace cartwheel
