#pragma once
/// \file
/// The multilevel Cartesian cut-cell mesh of one time step: what `mesher` writes and `remap`
/// and `solver` read (container kind "mesh", common/io/container.hpp).
///
/// Conventions (docs/mesher.md):
/// - Control volumes are stored in space-filling-curve (Morton) order of their octree leaf; a
///   leaf split by the surface into several fluid regions gives one control volume per region
///   (same key, region 0, 1, ...). Uncut leaves carry their full box volume and centre.
/// - A face joins an owner and a neighbour control volume; its unit normal is +e_axis, from
///   owner to neighbour (the owner is on the lower side). A neighbour < 0 is a face of the
///   domain box, -1 - (2 axis + side), side 0 the lower box face: there the owner is the
///   control volume inside and the normal points out of the domain (-e_axis on a lower box
///   face, +e_axis on an upper one). Face areas are fluid apertures (> 0; faces of zero
///   aperture are not stored).
/// - A wall piece is part of the wetted surface inside a control volume; its area vector points
///   out of the fluid, into the body. For every control volume the outward face area vectors
///   and its wall area vectors sum to zero.
/// - Multigrid: coarse level k+1 agglomerates level k; `parent[k][i]` is the level-(k+1) cell of
///   level-k cell i (level 0 is the fine mesh). Coarse volumes are the sums of their children's.
/// - The wetted surface is the union of the components the mesher cut the cells with (common/
///   geometry/surface.hpp conventions: oriented into the fluid). Its `components` are the
///   mesh's `components` (facet_component indexes both). Meshes written before it was stored
///   read with an empty surface.
/// - Lengths in geometry units; 2D meshes use Dim = 2 throughout.

#include "common/geometry/surface.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

template <int Dim> using Coords = std::array<double, Dim>;

/// Control-volume flags.
enum CellFlags : std::uint8_t {
    cell_cut = 1u << 0,   ///< the surface passes through the leaf
    cell_split = 1u << 1, ///< one of several fluid regions of its leaf
};

template <int Dim> struct CartesianMesh {
    // The grid: root box and level-0 cells per axis.
    Coords<Dim> lo{};
    Coords<Dim> hi{};
    std::array<std::int32_t, Dim> root_cells{};

    // Control volumes.
    std::vector<std::uint64_t> morton; ///< Morton code of the leaf (mesh/cell_key.hpp)
    std::vector<std::uint8_t> level;   ///< refinement level of the leaf
    std::vector<std::uint8_t> region;  ///< fluid region within the leaf (0 unless split)
    std::vector<std::uint8_t> flags;   ///< CellFlags
    std::vector<double> volume;        ///< fluid volume (area in 2D), > 0
    std::vector<Coords<Dim>> centroid; ///< fluid centroid

    // Faces.
    std::vector<std::array<std::int32_t, 2>> face_cells; ///< owner, neighbour (see above)
    std::vector<std::uint8_t> face_axis;                 ///< normal axis
    std::vector<double> face_area;                       ///< fluid aperture, > 0
    std::vector<Coords<Dim>> face_centroid;              ///< centroid of the fluid part

    // Wall pieces.
    std::vector<std::int32_t> wall_cell;
    std::vector<std::int32_t> wall_component; ///< index into `components`
    std::vector<Coords<Dim>> wall_area;       ///< area vector, out of the fluid
    std::vector<Coords<Dim>> wall_centroid;
    std::vector<Component> components;

    /// The wetted surface (triangles in 3D, segments in 2D) the cells were cut by; empty if
    /// the file predates it.
    Surface<Dim> wetted_surface;

    // Multigrid levels above the fine one.
    std::vector<std::vector<std::int32_t>> parent;
    std::vector<std::vector<double>> coarse_volume; ///< coarse_volume[k]: cells of level k+1

    // Provenance.
    std::string case_name;
    std::int64_t step = 0;
    double time_s = 0.0;

    std::size_t cell_count() const { return volume.size(); }
    std::size_t face_count() const { return face_area.size(); }
    std::size_t wall_count() const { return wall_area.size(); }
};

class ContainerWriter;
class ContainerReader;
class ContentIdBuilder;
class SectionMap;

/// The container sections of a mesh exactly as write_mesh lays them out (names, element types,
/// order, metadata): views into `mesh` plus the few arrays converted for storage, owned here.
/// Used by write_mesh, by containers that embed a mesh's arrays (mesh differences,
/// common/mesh/mesh_difference.hpp) and to compute a mesh's content id without writing it
/// (mesh_content_id, common/mesh/mesh_content_id.hpp). Keep the mesh and this object alive
/// until the writer has written; the mesh is not checked here.
template <int Dim> class MeshSections {
  public:
    explicit MeshSections(const CartesianMesh<Dim>& mesh);
    MeshSections(const MeshSections&) = delete;
    MeshSections& operator=(const MeshSections&) = delete;

    void add_to(ContainerWriter& writer) const;
    void add_to(ContentIdBuilder& builder) const;

  private:
    template <class Sink> void add(Sink& sink) const;
    const CartesianMesh<Dim>& m_mesh;
    std::array<Coords<Dim>, 2> m_box;
    std::vector<std::int32_t> m_tags;
    std::string m_names;
    std::vector<Coords<Dim>> m_surface_vertices;
};

/// Reads the sections MeshSections writes from an open container of any kind, checksums
/// verified, without check_mesh (a mesh difference stores rows that are no mesh on their
/// own). Throws InputError naming the file for missing or malformed sections.
template <int Dim> CartesianMesh<Dim> read_mesh_sections(const ContainerReader& reader);
/// The same from sections held in memory (common/mesh/mesh_content_id.hpp).
template <int Dim> CartesianMesh<Dim> read_mesh_sections(const SectionMap& sections);

/// Writes `mesh` atomically as a container of kind mesh; returns its content id.
/// Throws std::invalid_argument if the arrays are inconsistent (see check_mesh).
template <int Dim>
std::uint64_t write_mesh(const std::filesystem::path& path, const CartesianMesh<Dim>& mesh);

/// Reads a mesh, checksums verified, structure checked (check_mesh). Throws InputError naming
/// the file: wrong kind or dimension, truncation, corruption, inconsistent contents.
template <int Dim> CartesianMesh<Dim> read_mesh(const std::filesystem::path& path);

/// Structural checks: array sizes agree, indices in range, volumes and areas positive and
/// finite, parents in range, coarse volumes the sums of their children's (to 1e-12 relative),
/// wetted-surface facets naming existing vertices and mesh components.
/// Returns "" if consistent, else the first problem in one line.
template <int Dim> std::string check_mesh(const CartesianMesh<Dim>& mesh);

} // namespace cartwheel
