#include "common/mesh/cartesian_mesh.hpp"

#include "common/core/error.hpp"
#include "common/io/container.hpp"
#include "common/mesh/mesh_content_id.hpp"

#include <cmath>

#include <fmt/format.h>

namespace cartwheel {

namespace {

std::string component_names_text(const std::vector<Component>& components) {
    std::string text;
    for (const Component& c : components) text += c.name + "\n";
    return text;
}

template <class T> bool all_positive(const std::vector<T>& values) {
    for (const T& v : values)
        if (!(std::isfinite(v) && v > 0)) return false;
    return true;
}

} // namespace

template <int Dim> std::string check_mesh(const CartesianMesh<Dim>& m) {
    const std::size_t n = m.volume.size();
    if (m.morton.size() != n || m.level.size() != n || m.region.size() != n ||
        m.flags.size() != n || m.centroid.size() != n)
        return fmt::format("cell arrays disagree in size ({} volumes, {} keys)", n,
                           m.morton.size());
    const std::size_t f = m.face_area.size();
    if (m.face_cells.size() != f || m.face_axis.size() != f || m.face_centroid.size() != f)
        return fmt::format("face arrays disagree in size ({} areas)", f);
    const std::size_t w = m.wall_area.size();
    if (m.wall_cell.size() != w || m.wall_component.size() != w || m.wall_centroid.size() != w)
        return fmt::format("wall arrays disagree in size ({} pieces)", w);
    for (int a = 0; a < Dim; ++a)
        if (!(m.hi[a] > m.lo[a]) || m.root_cells[a] < 1) return "invalid grid box";
    if (!all_positive(m.volume)) return "a control volume is not positive";
    if (!all_positive(m.face_area)) return "a face area is not positive";
    for (std::size_t i = 0; i < f; ++i) {
        const auto [owner, neighbour] = m.face_cells[i];
        if (owner < 0 || static_cast<std::size_t>(owner) >= n ||
            neighbour >= static_cast<std::int32_t>(n) || neighbour < -2 * Dim ||
            m.face_axis[i] >= Dim)
            return fmt::format("face {} has invalid cells ({}, {}) or axis", i, owner, neighbour);
    }
    for (std::size_t i = 0; i < w; ++i)
        if (m.wall_cell[i] < 0 || static_cast<std::size_t>(m.wall_cell[i]) >= n ||
            m.wall_component[i] < 0 ||
            static_cast<std::size_t>(m.wall_component[i]) >= m.components.size())
            return fmt::format("wall piece {} has an invalid cell or component", i);
    const Surface<Dim>& s = m.wetted_surface;
    if (s.facet_component.size() != s.facets.size())
        return fmt::format("wetted surface: {} facets but {} facet components", s.facets.size(),
                           s.facet_component.size());
    for (std::size_t i = 0; i < s.facets.size(); ++i) {
        for (std::int32_t v : s.facets[i])
            if (v < 0 || static_cast<std::size_t>(v) >= s.vertices.size())
                return fmt::format("wetted surface facet {} names vertex {} of {}", i, v,
                                   s.vertices.size());
        if (s.facet_component[i] < 0 ||
            static_cast<std::size_t>(s.facet_component[i]) >= m.components.size())
            return fmt::format("wetted surface facet {} has an invalid component", i);
    }
    if (m.coarse_volume.size() != m.parent.size()) return "multigrid arrays disagree";
    std::size_t fine = n;
    const std::vector<double>* fine_volume = &m.volume;
    for (std::size_t k = 0; k < m.parent.size(); ++k) {
        const auto& parent = m.parent[k];
        const auto& coarse = m.coarse_volume[k];
        if (parent.size() != fine) return fmt::format("multigrid level {}: parent count", k + 1);
        std::vector<double> sum(coarse.size(), 0.0);
        for (std::size_t i = 0; i < fine; ++i) {
            if (parent[i] < 0 || static_cast<std::size_t>(parent[i]) >= coarse.size())
                return fmt::format("multigrid level {}: parent out of range", k + 1);
            sum[static_cast<std::size_t>(parent[i])] += (*fine_volume)[i];
        }
        for (std::size_t c = 0; c < coarse.size(); ++c)
            if (!(std::abs(sum[c] - coarse[c]) <= 1e-12 * coarse[c]))
                return fmt::format("multigrid level {}: cell {} volume {} is not the sum of its "
                                   "children's ({})",
                                   k + 1, c, coarse[c], sum[c]);
        fine = coarse.size();
        fine_volume = &coarse;
    }
    return {};
}

template <int Dim> MeshSections<Dim>::MeshSections(const CartesianMesh<Dim>& m)
    : m_mesh(m), m_box{m.lo, m.hi}, m_names(component_names_text(m.components)) {
    for (const Component& c : m.components) m_tags.push_back(c.tag);
    // The container stores trivially copyable elements only: surface vertices as plain arrays.
    m_surface_vertices.resize(m.wetted_surface.vertices.size());
    for (std::size_t i = 0; i < m_surface_vertices.size(); ++i)
        for (int a = 0; a < Dim; ++a)
            m_surface_vertices[i][static_cast<std::size_t>(a)] = m.wetted_surface.vertices[i][a];
}

template <int Dim> template <class Sink> void MeshSections<Dim>::add(Sink& w) const {
    const CartesianMesh<Dim>& m = m_mesh;
    w.set_metadata("case", m.case_name);
    w.set_metadata("step", std::to_string(m.step));
    w.set_metadata("time_s", fmt::format("{}", m.time_s));
    w.add_array("grid.box", std::span<const Coords<Dim>>(m_box));
    w.add_array("grid.root_cells", std::span<const std::int32_t>(m.root_cells));
    w.add_array("cell.morton", m.morton);
    w.add_array("cell.level", m.level);
    w.add_array("cell.region", m.region);
    w.add_array("cell.flags", m.flags);
    w.add_array("cell.volume", m.volume);
    w.add_array("cell.centroid", m.centroid);
    w.add_array("face.cells", m.face_cells);
    w.add_array("face.axis", m.face_axis);
    w.add_array("face.area", m.face_area);
    w.add_array("face.centroid", m.face_centroid);
    w.add_array("wall.cell", m.wall_cell);
    w.add_array("wall.component", m.wall_component);
    w.add_array("wall.area", m.wall_area);
    w.add_array("wall.centroid", m.wall_centroid);
    w.add_array("component.tag", m_tags);
    w.add_bytes("component.names", std::as_bytes(std::span(m_names.data(), m_names.size())));
    // The wetted surface (its components are the mesh's).
    w.add_array("surface.vertices", m_surface_vertices);
    w.add_array("surface.facets", m.wetted_surface.facets);
    w.add_array("surface.component", m.wetted_surface.facet_component);
    for (std::size_t k = 0; k < m.parent.size(); ++k) {
        w.add_array(fmt::format("mg.{}.parent", k + 1), m.parent[k]);
        w.add_array(fmt::format("mg.{}.volume", k + 1), m.coarse_volume[k]);
    }
}

template <int Dim> void MeshSections<Dim>::add_to(ContainerWriter& writer) const { add(writer); }
template <int Dim> void MeshSections<Dim>::add_to(ContentIdBuilder& builder) const { add(builder); }

template <int Dim>
std::uint64_t write_mesh(const std::filesystem::path& path, const CartesianMesh<Dim>& m) {
    if (const std::string problem = check_mesh(m); !problem.empty())
        throw std::invalid_argument("write_mesh: " + problem);
    ContainerWriter w(ContainerKind::mesh, Dim);
    const MeshSections<Dim> sections(m);
    sections.add_to(w);
    return w.write(path);
}

namespace {

/// read_mesh_sections from a ContainerReader or a SectionMap (same calls).
template <int Dim, class Source> CartesianMesh<Dim> read_sections(const Source& r) {
    const std::filesystem::path& path = r.path();
    CartesianMesh<Dim> m;
    m.case_name = r.metadata("case");
    const auto box = r.template array<Coords<Dim>>("grid.box");
    const auto roots = r.template array<std::int32_t>("grid.root_cells");
    if (box.size() != 2 || roots.size() != static_cast<std::size_t>(Dim))
        throw InputError(fmt::format("{}: invalid grid section", path.string()));
    m.lo = box[0];
    m.hi = box[1];
    for (int a = 0; a < Dim; ++a) m.root_cells[a] = roots[static_cast<std::size_t>(a)];
    try {
        m.step = std::stoll(r.metadata("step"));
        m.time_s = std::stod(r.metadata("time_s"));
    } catch (const std::exception&) {
        throw InputError(fmt::format("{}: missing or invalid step/time metadata", path.string()));
    }
    m.morton = r.template array<std::uint64_t>("cell.morton");
    m.level = r.template array<std::uint8_t>("cell.level");
    m.region = r.template array<std::uint8_t>("cell.region");
    m.flags = r.template array<std::uint8_t>("cell.flags");
    m.volume = r.template array<double>("cell.volume");
    m.centroid = r.template array<Coords<Dim>>("cell.centroid");
    m.face_cells = r.template array<std::array<std::int32_t, 2>>("face.cells");
    m.face_axis = r.template array<std::uint8_t>("face.axis");
    m.face_area = r.template array<double>("face.area");
    m.face_centroid = r.template array<Coords<Dim>>("face.centroid");
    m.wall_cell = r.template array<std::int32_t>("wall.cell");
    m.wall_component = r.template array<std::int32_t>("wall.component");
    m.wall_area = r.template array<Coords<Dim>>("wall.area");
    m.wall_centroid = r.template array<Coords<Dim>>("wall.centroid");
    const auto tags = r.template array<std::int32_t>("component.tag");
    const auto raw = r.bytes("component.names");
    std::string names(reinterpret_cast<const char*>(raw.data()), raw.size());
    std::size_t start = 0;
    for (std::int32_t tag : tags) {
        const std::size_t end = names.find('\n', start);
        if (end == std::string::npos)
            throw InputError(
                fmt::format("{}: component names do not match the tags", path.string()));
        m.components.push_back({tag, names.substr(start, end - start)});
        start = end + 1;
    }
    // Optional: meshes written before the surface was stored read with an empty one.
    const bool has_surface = r.has("surface.vertices");
    if (has_surface != r.has("surface.facets") || has_surface != r.has("surface.component"))
        throw InputError(fmt::format("{}: incomplete wetted-surface sections", path.string()));
    if (has_surface) {
        Surface<Dim>& s = m.wetted_surface;
        for (const Coords<Dim>& x : r.template array<Coords<Dim>>("surface.vertices")) {
            Vec<Dim> v;
            for (int a = 0; a < Dim; ++a) v[a] = x[static_cast<std::size_t>(a)];
            s.vertices.push_back(v);
        }
        s.facets = r.template array<typename Surface<Dim>::Facet>("surface.facets");
        s.facet_component = r.template array<std::int32_t>("surface.component");
    }
    m.wetted_surface.components = m.components;
    for (std::size_t k = 1; r.has(fmt::format("mg.{}.parent", k)); ++k) {
        m.parent.push_back(r.template array<std::int32_t>(fmt::format("mg.{}.parent", k)));
        m.coarse_volume.push_back(r.template array<double>(fmt::format("mg.{}.volume", k)));
    }
    return m;
}

} // namespace

template <int Dim> CartesianMesh<Dim> read_mesh_sections(const ContainerReader& reader) {
    return read_sections<Dim>(reader);
}
template <int Dim> CartesianMesh<Dim> read_mesh_sections(const SectionMap& sections) {
    return read_sections<Dim>(sections);
}

template <int Dim> CartesianMesh<Dim> read_mesh(const std::filesystem::path& path) {
    const ContainerReader r(path, ContainerKind::mesh, Dim);
    CartesianMesh<Dim> m = read_mesh_sections<Dim>(r);
    if (const std::string problem = check_mesh(m); !problem.empty())
        throw InputError(fmt::format("{}: inconsistent mesh: {}", path.string(), problem));
    return m;
}

template class MeshSections<2>;
template class MeshSections<3>;
template CartesianMesh<2> read_mesh_sections(const ContainerReader&);
template CartesianMesh<3> read_mesh_sections(const ContainerReader&);
template CartesianMesh<2> read_mesh_sections(const SectionMap&);
template CartesianMesh<3> read_mesh_sections(const SectionMap&);
template std::string check_mesh(const CartesianMesh<2>&);
template std::string check_mesh(const CartesianMesh<3>&);
template std::uint64_t write_mesh(const std::filesystem::path&, const CartesianMesh<2>&);
template std::uint64_t write_mesh(const std::filesystem::path&, const CartesianMesh<3>&);
template CartesianMesh<2> read_mesh(const std::filesystem::path&);
template CartesianMesh<3> read_mesh(const std::filesystem::path&);

} // namespace cartwheel
