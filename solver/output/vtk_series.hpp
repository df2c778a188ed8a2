#pragma once
/// \file
/// VTK snapshots of a run and their ParaView collections.
///
/// Files in the output folder (case.hpp OutputSettings):
/// - every output.vtk_every cycles (if > 0): solution_<cycle>.vtu and surface_<cycle>.vtp, the
///   cycle zero-padded to 6 digits;
/// - at the end of the run: solution.vtu and surface.vtp;
/// - solution.pvd and surface.pvd: the collections of the snapshots in cycle order (timestep =
///   cycle), the final files included unless a numbered snapshot of the same cycle is listed;
///   a resumed run keeps the numbered snapshots of the earlier run up to its restart cycle.
/// output.vtk_volume and output.vtk_surface switch the two kinds on or off. Every file is
/// written atomically (temporary file + rename), the collections after their snapshots.

#include "common/casefile/case.hpp"
#include "common/io/vtk_output.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "solver/discretization/level_residual.hpp"
#include "solver/physics/gas.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace cartwheel {

/// A ParaView collection file (.pvd): (timestep, file) entries, rewritten whole on each add.
class PvdSeries {
  public:
    explicit PvdSeries(std::filesystem::path path);
    /// Lists the files `<stem>_<N><extension>` already beside the .pvd with N <= up_to (the
    /// snapshots of the run a restart resumes), in order of N, at timestep N x time_per_index.
    void adopt_existing(const std::string& stem, const std::string& extension, std::int64_t up_to,
                        double time_per_index = 1.0);
    /// Appends `file` (a name in the .pvd's folder) at `timestep` and rewrites the .pvd.
    void add(double timestep, const std::string& file);
    /// True if an entry of this timestep is listed.
    bool has(double timestep) const;
    const std::vector<std::pair<double, std::string>>& entries() const { return m_entries; }

  private:
    void write() const;
    std::filesystem::path m_path;
    std::vector<std::pair<double, std::string>> m_entries;
};

/// The snapshot writer of one run on one mesh (see the file comment). Keeps references to
/// `mesh` and `fine`, which must outlive it.
template <int Dim> class SolutionSnapshots {
  public:
    /// Writes nothing if `folder` is empty. `resumed_cycle` > 0 adopts that run's snapshots.
    /// The collections' timestep of snapshot N is N x `time_per_index` (1: the cycle of a
    /// steady run; the physical time step of a dual-time run, so ParaView shows the time).
    SolutionSnapshots(const OutputSettings& settings, std::filesystem::path folder,
                      const CartesianMesh<Dim>& mesh, const FlowLevel<Dim>& fine, const Gas& gas,
                      const Primitive<Dim>& freestream, std::int64_t resumed_cycle,
                      double time_per_index = 1.0);

    /// True if a numbered snapshot is due after `cycle`.
    bool due(std::int64_t cycle) const;
    /// Writes the snapshot of state `q` after `cycle` (numbered, or the final files if
    /// `final`). `residual` must have just evaluated `q` (its slot fluxes give the wall
    /// pressures); `r` is the residual of `q`.
    /// `placement`, if given, draws the mesh where the moving domain is (write_solution_vtu).
    void write(std::int64_t cycle, bool final, const LevelResidual<Dim>& residual,
               const std::vector<Conserved<Dim>>& q, const std::vector<Conserved<Dim>>& r,
               const PointPlacement* placement = nullptr);
    /// The same with the per-cell wall pressures already taken (wall_pressures in
    /// vtk_solution.hpp), so that the solver may free its working memory first.
    void write(std::int64_t cycle, bool final, const std::vector<Conserved<Dim>>& q,
               const std::vector<Conserved<Dim>>& r, const std::vector<double>& wall_pressure,
               const PointPlacement* placement = nullptr);

  private:
    bool m_volume;
    bool m_surface;
    int m_every;
    double m_time_per_index;
    std::filesystem::path m_folder;
    const CartesianMesh<Dim>& m_mesh;
    const FlowLevel<Dim>& m_fine;
    Gas m_gas;
    Primitive<Dim> m_freestream;
    std::vector<std::int64_t> m_facet_cell; ///< facet_cells(mesh, fine), once
    PvdSeries m_volume_series;
    PvdSeries m_surface_series;
};

} // namespace cartwheel
