#include "solver/output/vtk_series.hpp"

#include "common/io/atomic_output.hpp"
#include "solver/output/vtk_solution.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>

namespace cartwheel {

PvdSeries::PvdSeries(std::filesystem::path path) : m_path(std::move(path)) {}

void PvdSeries::adopt_existing(const std::string& stem, const std::string& extension,
                               std::int64_t up_to, double time_per_index) {
    std::error_code error;
    const std::filesystem::path folder = m_path.parent_path();
    if (!std::filesystem::is_directory(folder, error)) return;
    std::vector<std::pair<std::int64_t, std::string>> found;
    const std::string prefix = stem + "_";
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        if (name.size() <= prefix.size() + extension.size() || !name.starts_with(prefix) ||
            !name.ends_with(extension))
            continue;
        const std::string digits =
            name.substr(prefix.size(), name.size() - prefix.size() - extension.size());
        if (digits.size() > 18 ||
            !std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(c); }))
            continue;
        const std::int64_t n = std::stoll(digits);
        if (n <= up_to) found.emplace_back(n, name);
    }
    std::sort(found.begin(), found.end());
    for (const auto& [n, name] : found)
        m_entries.emplace_back(static_cast<double>(n) * time_per_index, name);
}

bool PvdSeries::has(double timestep) const {
    return std::any_of(m_entries.begin(), m_entries.end(),
                       [&](const auto& e) { return e.first == timestep; });
}

void PvdSeries::add(double timestep, const std::string& file) {
    m_entries.emplace_back(timestep, file);
    write();
}

void PvdSeries::write() const {
    AtomicOutput out(m_path, false);
    std::ostream& s = out.stream();
    s << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
    for (const auto& [timestep, file] : m_entries)
        s << fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                         timestep, file);
    s << "  </Collection>\n</VTKFile>\n";
    out.commit();
}

template <int Dim>
SolutionSnapshots<Dim>::SolutionSnapshots(const OutputSettings& settings,
                                          std::filesystem::path folder,
                                          const CartesianMesh<Dim>& mesh,
                                          const FlowLevel<Dim>& fine, const Gas& gas,
                                          const Primitive<Dim>& freestream,
                                          std::int64_t resumed_cycle, double time_per_index)
    : m_volume(!folder.empty() && settings.vtk_volume),
      m_surface(!folder.empty() && settings.vtk_surface), m_every(settings.vtk_every),
      m_time_per_index(time_per_index), m_folder(std::move(folder)), m_mesh(mesh), m_fine(fine),
      m_gas(gas), m_freestream(freestream), m_volume_series(m_folder / "solution.pvd"),
      m_surface_series(m_folder / "surface.pvd") {
    if (m_surface) {
        if (mesh.wetted_surface.facet_count() == 0 && fine.wall_count() > 0)
            spdlog::warn("the mesh carries no wetted surface (written by an older mesher?): "
                         "surface.vtp will be empty; re-run the mesher");
        m_facet_cell = facet_cells(mesh, fine);
        const auto lost = std::count(m_facet_cell.begin(), m_facet_cell.end(), -1);
        if (lost > 0)
            spdlog::warn("{} of {} surface facets lie in no fluid cell: written with p_inf", lost,
                         m_facet_cell.size());
    }
    if (resumed_cycle > 0) {
        if (m_volume)
            m_volume_series.adopt_existing("solution", ".vtu", resumed_cycle, time_per_index);
        if (m_surface)
            m_surface_series.adopt_existing("surface", ".vtp", resumed_cycle, time_per_index);
    }
}

template <int Dim> bool SolutionSnapshots<Dim>::due(std::int64_t cycle) const {
    return (m_volume || m_surface) && m_every > 0 && cycle % m_every == 0;
}

template <int Dim> void SolutionSnapshots<Dim>::write(std::int64_t cycle, bool final,
                                                      const LevelResidual<Dim>& residual,
                                                      const std::vector<Conserved<Dim>>& q,
                                                      const std::vector<Conserved<Dim>>& r,
                                                      const PointPlacement* placement) {
    write(cycle, final, q, r, m_surface ? wall_pressures(residual, q) : std::vector<double>{},
          placement);
}

template <int Dim> void SolutionSnapshots<Dim>::write(std::int64_t cycle, bool final,
                                                      const std::vector<Conserved<Dim>>& q,
                                                      const std::vector<Conserved<Dim>>& r,
                                                      const std::vector<double>& wall_pressure,
                                                      const PointPlacement* placement) {
    const double timestep = static_cast<double>(cycle) * m_time_per_index;
    const std::string tag = final ? std::string() : fmt::format("_{:06d}", cycle);
    // The final files join a collection unless the same cycle's numbered snapshot is in it.
    if (m_volume) {
        const std::string name = "solution" + tag + ".vtu";
        write_solution_vtu(m_folder / name, m_mesh, m_fine, m_gas, m_freestream, q, r, placement);
        if (!final || !m_volume_series.has(timestep)) m_volume_series.add(timestep, name);
    }
    if (m_surface) {
        const std::string name = "surface" + tag + ".vtp";
        write_surface_cp_vtp(m_folder / name, m_mesh, m_freestream, m_facet_cell, wall_pressure,
                             placement);
        if (!final || !m_surface_series.has(timestep)) m_surface_series.add(timestep, name);
    }
}

template class SolutionSnapshots<2>;
template class SolutionSnapshots<3>;

} // namespace cartwheel
