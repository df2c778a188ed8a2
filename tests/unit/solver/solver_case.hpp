#pragma once
// Meshes for the solver's tests, built in memory by the mesher library from case text.
#include "common/casefile/case.hpp"
#include "mesher/build_mesh.hpp"
#include "mesher/case_geometry.hpp"
#include "solver/mesh/flow_level.hpp"
#include "solver/physics/gas.hpp"
#include "tests/support/test_paths.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace cartwheel::test {

/// Writes `text` as case.toml in a fresh scratch folder `name` and loads it.
inline Case solver_case(const std::string& name, const std::string& text) {
    const std::filesystem::path dir = scratch_dir(name);
    std::ofstream(dir / "case.toml") << text;
    return load_case(dir / "case.toml");
}

/// The case's step-0 mesh, built in memory.
template <int Dim> CartesianMesh<Dim> mesh_of(const Case& c, int multigrid_levels = 6) {
    const CaseSurface<Dim> surface = assemble_case_surface<Dim>(c, 0);
    MeshOptions options;
    options.multigrid_levels = multigrid_levels;
    MeshSummary summary;
    CartesianMesh<Dim> mesh = build_cut_cell_mesh<Dim>(c, surface.surface, options, summary);
    mesh.case_name = c.info.name;
    return mesh;
}

/// The 15 deg wedge at M 2 (quadtree levels 6-7): its apex at (apex_x, 0); `solver` is
/// appended as the [solver] table's keys (empty: no table).
inline std::string wedge_m2_text(double apex_x = 0.0, const std::string& solver = "") {
    return R"(
[case]
name = "wedge-m2"
dimension = 2
[geometry]
max_level = 7
[[geometry.part]]
shape = "wedge"
apex = [)" +
           std::to_string(apex_x) +
           R"(, 0.0]
half_angle = 15.0
length = 1.0
segments = 64
[domain]
lo = [-0.5, -1.0]
hi = [1.5, 1.0]
root_cells = [2, 2]
base_level = 6
[freestream]
mach = 2.0
[reference]
length = 1.0
area = 1.0
moment_centre = [0.0, 0.0]
)" + (solver.empty() ? std::string() : "[solver]\n" + solver + "\n") +
           R"([time]
cycles = 400
residual_drop = 6.0
)";
}

/// The wedge's plateau p / p_inf: the pressure of the control volumes whose wall pieces lie on
/// the upper face between 30% and 80% of its length, weighted with their wall areas.
inline double wedge_plateau_ratio(const FlowLevel<2>& level, const std::vector<Conserved<2>>& q) {
    const Gas gas{1.4};
    double p_sum = 0.0, a_sum = 0.0;
    for (std::size_t w = 0; w < level.wall_count(); ++w) {
        const Vec2& x = level.wall_centroid[w];
        if (!(level.wall_area[w].y() < 0.0) || x.x() < 0.3 || x.x() > 0.8) continue;
        const double p = gas.primitive<2>(q[static_cast<std::size_t>(level.wall_cell[w])]).p;
        p_sum += p * level.wall_area[w].norm();
        a_sum += level.wall_area[w].norm();
    }
    return a_sum > 0.0 ? p_sum / a_sum * gas.gamma : 0.0; // p_inf = 1 / gamma
}

} // namespace cartwheel::test
