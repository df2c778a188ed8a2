#pragma once
/// \file
/// A step mesh stored as what differs from a shared base mesh (DESIGN.md, "Moving geometry and
/// premeshed motion"): only the cells near the moving components change, so a step costs the
/// changed rows, not all rows. The solver and remap read a step with read_step_mesh, which
/// takes either kind of file (a full mesh or a difference) and returns the full mesh.
///
/// Encoding. A mesh is a set of *tables* of rows: cells (key, flags, volume, centroid), faces,
/// wall pieces, per multigrid level k+1 its coarse volumes and the parent of every level-k
/// cell, wetted-surface vertices and facets. Every table of the step is a sequence of runs
/// (CopyRun): either `count` consecutive base rows from `base_first`, or `count` *literal*
/// rows stored in the difference. Rows that hold indices into another table (a face's cells,
/// a wall's cell, a parent, a facet's vertices) are compared and copied *translated*: a base
/// index is mapped to the step's index of the same row, so inserting or removing cells shifts
/// nothing that did not change. The maps, all computable from the base and the already
/// assembled tables, hence identical when writing and reading:
/// - cells: by key (morton, level, region), matched whatever their values (a face between an
///   unchanged cell and a re-cut one is still copied);
/// - coarse cells of level k+1 and surface vertices: by the copy runs of their own table
///   (a base row maps to the step row it was copied to);
/// - domain-face codes (neighbour < 0) and component indices are not translated.
/// An index with no image becomes an invalid value, so such a row can only be literal.
/// A copy is taken only where the translated base row is bitwise equal to the step's (every
/// double compared as bits), hence apply_difference(base, make_difference(base, step))
/// reproduces `step` array by array, and its content id is the one write_mesh(step) returns.
/// Literal rows are stored as the arrays of a CartesianMesh (`literal`: the step's grid,
/// provenance and components, and the literal rows of every table, indices in the step's
/// numbering), so the file reuses the mesh's section layout; their geometry (volumes,
/// centroids, face areas and centroids, wall centroids) holds residuals against what the keys
/// predict (geometry_residuals.hpp), decoded by apply_difference.
///
/// Which base row a step row is compared with (it only decides the size, never correctness):
/// cells by key; faces and walls among the base faces (walls) of the base twin of the step's
/// owner cell; coarse cells through the base parent of their first child that has a twin;
/// parents by the twin of their row; surface rows by exact content (hash), preferring the row
/// after the previous copy. Everything is linear in the mesh size (plus O(n log n) only if a
/// mesh's cells are not in key order) and runs in parallel (TBB).
///
/// Files: a container of kind mesh_difference with the literal mesh's sections (names as in a
/// mesh file, prefixed "z.": each transposed by element bytes and deflated, about a third of
/// its raw size), the runs packed alike ("z.runs.*", CopyRun arrays), "base.shape" (the base's
/// table sizes) and
/// metadata `base` (the base file, relative to the difference's folder so an out/ folder can
/// move), `base_id` and `step_id` (content ids, 16 hex digits). A base is a full mesh, never
/// itself a difference.

#include "common/mesh/cartesian_mesh.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace cartwheel {

/// `count` step rows: base rows [base_first, base_first + count) if base_first >= 0, else the
/// next `count` literal rows.
struct CopyRun {
    std::uint32_t count = 0;
    std::int32_t base_first = -1;
    friend bool operator==(const CopyRun&, const CopyRun&) = default;
};

/// The sizes of the base's tables, checked before a difference is applied.
struct MeshShape {
    std::uint64_t cells = 0, faces = 0, walls = 0, vertices = 0, facets = 0;
    std::vector<std::uint64_t> coarse_cells; ///< per multigrid level above the fine one
    friend bool operator==(const MeshShape&, const MeshShape&) = default;
};

/// The shape of `mesh`.
template <int Dim> MeshShape mesh_shape(const CartesianMesh<Dim>& mesh);

/// A step mesh as edits of a base mesh (see the file comment).
template <int Dim> struct MeshDifference {
    MeshShape base;                        ///< the base it applies to
    CartesianMesh<Dim> literal;            ///< step grid, provenance, components; literal rows
    std::vector<CopyRun> cells;            ///< runs of the cell table (every per-cell array)
    std::vector<CopyRun> faces;            ///< runs of the face table
    std::vector<CopyRun> walls;            ///< runs of the wall table
    std::vector<CopyRun> vertices, facets; ///< runs of the wetted-surface tables
    std::vector<std::vector<CopyRun>> coarse_volume; ///< [k]: runs of coarse level k+1
    std::vector<std::vector<CopyRun>> parent;        ///< [k]: runs of parent[k]
    std::uint64_t step_content_id = 0;               ///< mesh_content_id of the step

    /// Rows stored literally, over every table (0: the step's arrays equal the base's).
    std::size_t literal_rows() const;
    /// Runs over every table.
    std::size_t run_count() const;
};

/// Encodes `step` as edits of `base`. Linear time, parallel. Any two meshes of the same
/// dimension work; the difference is small when they share most rows (same domain and
/// refinement, a component moved).
template <int Dim>
MeshDifference<Dim> make_difference(const CartesianMesh<Dim>& base, const CartesianMesh<Dim>& step);

/// The step mesh: `base` with `difference` applied; identical, array by array, to the mesh
/// the difference was made from. Throws std::invalid_argument if `base` is not the shape the
/// difference was made against or the runs are inconsistent (the result is not checked here:
/// read_step_mesh runs check_mesh and compares content ids).
template <int Dim> CartesianMesh<Dim> apply_difference(const CartesianMesh<Dim>& base,
                                                       const MeshDifference<Dim>& difference);

/// Writes `difference` atomically as a container of kind mesh_difference, naming the base file
/// `base_path` (stored relative to the folder of `path`) and its content id `base_content_id`
/// (what write_mesh returned for it, or read_step_mesh_content_id). Returns the step mesh's
/// content id (the id the full mesh would have: operators and solutions refer to it).
template <int Dim> std::uint64_t write_mesh_difference(const std::filesystem::path& path,
                                                       const MeshDifference<Dim>& difference,
                                                       const std::filesystem::path& base_path,
                                                       std::uint64_t base_content_id);

/// Reads a difference file without applying it (tests, tools). `base_path` receives the base
/// file resolved against the difference's folder, `base_content_id` its expected id.
template <int Dim> MeshDifference<Dim> read_mesh_difference(const std::filesystem::path& path,
                                                            std::filesystem::path& base_path,
                                                            std::uint64_t& base_content_id);

/// A full step mesh and its content id (that of the full mesh, whichever way it was stored).
template <int Dim> struct StepMesh {
    CartesianMesh<Dim> mesh;
    std::uint64_t content_id = 0;
};

/// Reads the mesh of a step from a full mesh file or a difference file. For a difference: reads
/// its base, checks the base's content id, assembles, runs check_mesh and compares the
/// assembled mesh's content id with the stored one. Throws InputError (one line, naming the
/// file) for: wrong kind or dimension, truncation or corruption, a missing or changed base, an
/// inconsistent result.
template <int Dim> StepMesh<Dim> read_step_mesh(const std::filesystem::path& path);

/// read_step_mesh for several files: the base mesh of the last difference read is kept, so
/// steps stored against one base (remap's two meshes, a run's sequence of steps) read it, and
/// verify its checksums, once. A base is reused only if its file (canonical path) and content
/// id are the ones the next difference names; it stays in memory until the reader goes.
template <int Dim> class StepMeshReader {
  public:
    /// As read_step_mesh(path).
    StepMesh<Dim> read(const std::filesystem::path& path);

  private:
    std::unique_ptr<CartesianMesh<Dim>> m_base;
    std::filesystem::path m_base_path;
    std::uint64_t m_base_id = 0;
};

/// The dimension (2 or 3) of a mesh or mesh-difference file, so callers can dispatch.
/// Throws InputError if the file is neither.
int step_mesh_dimension(const std::filesystem::path& path);

/// The content id of the full step mesh a file holds, without assembling it: a mesh file's own
/// id, or the id a difference file stores. Throws InputError as step_mesh_dimension.
std::uint64_t read_step_mesh_content_id(const std::filesystem::path& path);

/// True if `path` is a difference (kind mesh_difference), false if a full mesh.
bool is_mesh_difference(const std::filesystem::path& path);

} // namespace cartwheel
