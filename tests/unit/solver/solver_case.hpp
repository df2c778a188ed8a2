#pragma once
// Meshes for the solver's tests, built in memory by the mesher library from case text.
#include "common/casefile/case.hpp"
#include "mesher/build_mesh.hpp"
#include "mesher/case_geometry.hpp"
#include "solver/mesh/flow_level.hpp"
#include "solver/physics/gas.hpp"
#include "tests/support/test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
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

/// A box [-1, 1]^Dim refined from level 3 to 5 (3D) or 6 (2D) inside a sub-box: refinement
/// jumps and no wall (the sphere or circle the text names is not passed to the mesher by the
/// tests that use it). Freestream at `mach`, alpha 20 deg and beta -10 deg (3D) or alpha 30 deg
/// (2D); with `time_scale` also a temperature and a length in metres (motions need them).
/// `more` is appended (a motion, a [time] table).
template <int Dim> std::string refined_box_text(const std::string& name, double mach,
                                                bool time_scale, const std::string& more) {
    const std::string scale_t = time_scale ? "temperature_k = 288.15\n" : "";
    const std::string scale_l = time_scale ? "length_m = 0.1\n" : "";
    std::string text = "[case]\nname = \"" + name + "\"\ndimension = " + std::to_string(Dim) + "\n";
    if (Dim == 3)
        text += R"([geometry]
max_level = 5
[[geometry.part]]
shape = "sphere"
radius = 0.1
[domain]
lo = [-1.0, -1.0, -1.0]
hi = [1.0, 1.0, 1.0]
root_cells = [1, 1, 1]
base_level = 3
[[refine]]
kind = "box"
lo = [-0.3, -0.2, -0.45]
hi = [0.25, 0.35, 0.1]
level = 5
[freestream]
alpha_deg = 20.0
beta_deg = -10.0
)";
    else
        text += R"([geometry]
max_level = 6
[[geometry.part]]
shape = "circle"
radius = 0.1
[domain]
lo = [-1.0, -1.0]
hi = [1.0, 1.0]
root_cells = [1, 1]
base_level = 3
[[refine]]
kind = "box"
lo = [-0.3, -0.45]
hi = [0.25, 0.1]
level = 6
[freestream]
alpha_deg = 30.0
)";
    text += "mach = " + std::to_string(mach) + "\n" + scale_t;
    text += "[reference]\nlength = 1.0\narea = 1.0\n" + scale_l;
    text += Dim == 3 ? "moment_centre = [0.0, 0.0, 0.0]\n" : "moment_centre = [0.0, 0.0]\n";
    return text + more;
}

/// AGARD CT5's airfoil, domain and freestream (cases/agard-ct5): the airfoil's cells
/// 20 / 2^max_level c, `box_cell` in the box about it, small cells merged, the correction
/// damped by 0.8. With `steps_per_cycle` > 0 the relative-motion pitching case of one cycle of
/// that many steps; else a steady case at alpha 0 (150 W-cycles, 4 orders).
inline std::string agard_ct5_text(int max_level, double box_cell, int steps_per_cycle) {
    std::string text = R"(
[case]
name = "agard-ct5-test"
dimension = 2
[geometry]
max_level = )" + std::to_string(max_level) +
                       R"(
[[geometry.part]]
shape = "naca4"
digits = "0012"
chord = 1.0
[domain]
lo = [-20.0, -20.0]
hi = [20.0, 20.0]
root_cells = [2, 2]
[[refine]]
kind = "box"
lo = [-0.5, -0.5]
hi = [1.5, 0.5]
cell_size = )" + std::to_string(box_cell) +
                       R"(
[freestream]
mach = 0.755
speed_of_sound_m_s = 319.49
[reference]
length = 1.0
length_m = 0.1
moment_centre = [0.25, 0.0]
[solver]
small_cell_fraction = 0.1
correction_damping = 0.8
)";
    if (steps_per_cycle <= 0) return text + "[time]\ncycles = 150\nresidual_drop = 4.0\n";
    return text + R"(
[motion.pitching]
mean_deg = 0.016
amplitude_deg = 2.51
reduced_frequency = 0.0814
pitch_point = [0.25, 0.0]
treatment = "relative"
components = ["airfoil"]
[time]
mode = "unsteady"
oscillations = 1
steps_per_cycle = )" +
           std::to_string(steps_per_cycle) + "\n";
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

/// The columns `names` of every row of a solver CSV table (forces.csv, steps.csv, ...).
inline std::vector<std::vector<double>> csv_columns(const std::filesystem::path& path,
                                                    const std::vector<std::string>& names) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
    std::vector<std::size_t> at;
    for (const auto& name : names) {
        const auto found = std::find(header.begin(), header.end(), name);
        EXPECT_NE(found, header.end()) << path << " has no column " << name;
        at.push_back(static_cast<std::size_t>(found - header.begin()));
    }
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> values;
        for (std::stringstream s(line); std::getline(s, line, ',');)
            values.push_back(std::stod(line));
        std::vector<double> row;
        for (std::size_t i : at) row.push_back(values.at(i));
        rows.push_back(row);
    }
    return rows;
}

} // namespace cartwheel::test
