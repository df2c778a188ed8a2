#include "solver/unsteady/mesh_stream.hpp"

#include "common/cli/program.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace cartwheel {

template <int Dim>
MeshStream<Dim>::MeshStream(const Case& c, const PremeshedPlan* plan,
                            const UnsteadyOptions<Dim>& options, double time_per_index)
    : m_case(c), m_plan(plan), m_options(options), m_time_per_index(time_per_index) {}

template <int Dim> std::unique_ptr<Stage<Dim>>
MeshStream<Dim>::first_stage(const CartesianMesh<Dim>* single_mesh, std::int64_t step) const {
    if (!m_plan) return make_stage("", m_options.mesh_id, single_mesh, nullptr, step);
    const std::string stem = m_plan->mesh_of(step);
    StepMesh<Dim> m = read_mesh(stem);
    return make_stage(stem, m.content_id, nullptr,
                      std::make_unique<CartesianMesh<Dim>>(std::move(m.mesh)), step);
}

template <int Dim> void MeshStream<Dim>::read_ahead(std::int64_t step, const Stage<Dim>& current,
                                                    std::int64_t last_step) {
    if (!m_plan) return;
    std::int64_t k = step + 1;
    while (k <= last_step && m_plan->mesh_of(k) == current.stem) ++k;
    if (k > last_step) return;
    const std::uint64_t from_id = current.id;
    m_read_ahead = std::async(std::launch::async, [this, k, from_id]() {
        ReadAhead<Dim> next;
        next.step = k;
        next.stem = m_plan->mesh_of(k);
        next.mesh = read_mesh(next.stem);
        const std::string& op = m_plan->operator_into(k);
        if (op == "identity")
            throw InputError(fmt::format("{}: plans the identity into step {}, whose mesh {} "
                                         "differs from step {}'s",
                                         (m_plan->folder / "steps.mk").string(), k, next.stem,
                                         k - 1));
        next.op = read_remap_operator(m_plan->operator_path(op), from_id, next.mesh.content_id);
        return next;
    });
}

template <int Dim> ReadAhead<Dim> MeshStream<Dim>::take(std::int64_t step) {
    ReadAhead<Dim> next = m_read_ahead.get();
    if (next.step != step) throw std::logic_error("read-ahead out of step with the run");
    return next;
}

template <int Dim> std::unique_ptr<Stage<Dim>>
MeshStream<Dim>::stage_of(ReadAhead<Dim>& next, std::int64_t at_step) const {
    return make_stage(next.stem, next.mesh.content_id, nullptr,
                      std::make_unique<CartesianMesh<Dim>>(std::move(next.mesh.mesh)), at_step);
}

template <int Dim> StepMesh<Dim> MeshStream<Dim>::read_mesh(const std::string& stem) const {
    const std::filesystem::path path = m_plan->mesh_path(stem);
    StepMesh<Dim> m = read_step_mesh<Dim>(path);
    if (!m.mesh.case_name.empty() && m.mesh.case_name != m_case.info.name)
        throw InputError(fmt::format("{}: is a mesh of case '{}', not of '{}'", path.string(),
                                     m.mesh.case_name, m_case.info.name));
    return m;
}

template <int Dim> std::unique_ptr<Stage<Dim>>
MeshStream<Dim>::make_stage(std::string stem, std::uint64_t id, const CartesianMesh<Dim>* mesh,
                            std::unique_ptr<CartesianMesh<Dim>> owned, std::int64_t at_step) const {
    auto stage = std::make_unique<Stage<Dim>>();
    stage->stem = std::move(stem);
    stage->id = id;
    stage->owned = std::move(owned);
    stage->mesh = stage->owned ? stage->owned.get() : mesh;
    stage->session = std::make_unique<FlowSession<Dim>>(
        m_case, *stage->mesh, m_options.multigrid_levels, stage->owned.get());
    stage->motion = std::make_unique<CaseMotion<Dim>>(m_case, stage->mesh->components);
    stage->snapshots = std::make_unique<SolutionSnapshots<Dim>>(
        m_case.output, m_options.output_folder, *stage->mesh, stage->session->fine(),
        stage->session->gas(), stage->session->boundary().freestream, at_step, m_time_per_index);
    return stage;
}

template class MeshStream<2>;
template class MeshStream<3>;

} // namespace cartwheel
