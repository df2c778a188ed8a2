#pragma once
// Step pairs for remap's tests, meshed in memory by the mesher library: a NACA 0012 pitched
// about its quarter chord between step n and step n+1 (2D) and a sphere moved by a fraction of
// a cell (3D). Each pair is built once per test binary.
#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "mesher/build_mesh.hpp"
#include "mesher/case_geometry.hpp"
#include "tests/support/fpe.hpp"
#include "tests/support/test_paths.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

namespace cartwheel::test {

template <int Dim> struct StepPair {
    std::string name;
    CartesianMesh<Dim> from;
    CartesianMesh<Dim> to;
};

/// Meshes the case in `text` twice: its step-0 surface as is (step n) and moved by `move`
/// (step n+1).
template <int Dim> StepPair<Dim> mesh_pair(const std::string& name, const std::string& text,
                                           const std::function<Vec<Dim>(const Vec<Dim>&)>& move) {
    FpeTrapsOff traps; // CGAL's filters and Embree compute with infinities on purpose
    const std::filesystem::path dir = scratch_dir("remap_case_" + name);
    std::ofstream(dir / "case.toml") << text;
    const Case c = load_case(dir / "case.toml");
    const Surface<Dim> surface = assemble_case_surface<Dim>(c, 0).surface;
    Surface<Dim> moved = surface;
    for (auto& v : moved.vertices) v = move(v);
    MeshOptions options;
    options.multigrid_levels = 1;
    MeshSummary summary;
    StepPair<Dim> pair{name, build_cut_cell_mesh<Dim>(c, surface, options, summary),
                       build_cut_cell_mesh<Dim>(c, moved, options, summary)};
    pair.from.step = 0;
    pair.to.step = 1;
    pair.from.case_name = pair.to.case_name = c.info.name;
    return pair;
}

/// Meshes two cases (the same domain; typically canards at two deflections) at step 0.
template <int Dim> StepPair<Dim>
mesh_pair_of_cases(const std::string& name, const std::string& text_n, const std::string& text_n1) {
    FpeTrapsOff traps;
    const std::filesystem::path dir = scratch_dir("remap_case_" + name);
    std::ofstream(dir / "n.toml") << text_n;
    std::ofstream(dir / "n1.toml") << text_n1;
    const Case cn = load_case(dir / "n.toml");
    const Case cn1 = load_case(dir / "n1.toml");
    MeshOptions options;
    options.multigrid_levels = 1;
    MeshSummary summary;
    return {
        name,
        build_cut_cell_mesh<Dim>(cn, assemble_case_surface<Dim>(cn, 0).surface, options, summary),
        build_cut_cell_mesh<Dim>(cn1, assemble_case_surface<Dim>(cn1, 0).surface, options,
                                 summary)};
}

/// The coarse RM-1 (cases/rm1-dither-coarse's geometry and mesh: cells of D/4 at the body,
/// D/16 at the canards) with its canards fixed at `delta_deg` degrees.
inline std::string rm1_coarse_case(double delta_deg) {
    return R"(
[case]
name = "remap-rm1-coarse"
dimension = 3
[geometry]
max_level = 7
[[geometry.part]]
shape = "missile"
body = { azimuthal_segments = 48, axial_spacing = 0.5 }
[geometry.component.canard_left]
max_level = 9
[geometry.component.canard_right]
max_level = 9
[domain]
lo = [-22.0, -16.0, -16.0]
hi = [42.0, 16.0, 16.0]
root_cells = [2, 1, 1]
[[refine]]
kind = "cone"
start = [-1.0, 0.0, 0.0]
end = [21.0, 0.0, 0.0]
start_radius = 1.5
end_radius = 16.0
cell_size = 2.0
[[refine]]
kind = "shell"
start = [2.5, 0.0, 0.0]
end = [22.0, 0.0, 0.0]
inner_radius = 0.5
outer_radius = 1.6
cell_size = 1.0
[freestream]
mach = 1.6
alpha_deg = 3.0
[reference]
length = 1.0
area = 0.7853981633974483
moment_centre = [10.0, 0.0, 0.0]
[motion.canards]
components = ["canard_left", "canard_right"]
hinge_point = [3.0, 0.0, 0.0]
max_deg = 15.0
fixed_deg = )" +
           std::to_string(delta_deg) + "\n";
}

/// Coarse RM-1, canards from 0 to 3 deg.
inline const StepPair<3>& rm1_pair() {
    static const StepPair<3> pair = mesh_pair_of_cases<3>(
        "rm1-coarse-canards-0-3deg", rm1_coarse_case(0.0), rm1_coarse_case(3.0));
    return pair;
}

/// NACA 0012 (chord 1), pitched nose-up by `degrees` about its quarter chord at step n+1.
inline const StepPair<2>& naca_pair() {
    static const StepPair<2> pair = [] {
        const double a = 1.0 * std::numbers::pi / 180.0;
        return mesh_pair<2>("naca0012-pitch-1deg", R"(
[case]
name = "remap-naca0012"
dimension = 2
[geometry]
max_level = 10
feature_levels = 1
[[geometry.part]]
shape = "naca4"
digits = "0012"
points_per_side = 257
[domain]
lo = [-8.0, -8.0]
hi = [8.0, 8.0]
root_cells = [1, 1]
base_level = 3
[[refine]]
kind = "box"
lo = [-0.5, -0.5]
hi = [1.5, 0.5]
level = 8
[freestream]
mach = 0.755
[reference]
length = 1.0
area = 1.0
moment_centre = [0.25, 0.0]
)",
                            [a](const Vec<2>& x) {
                                const double dx = x[0] - 0.25, dy = x[1];
                                // nose up: the leading edge (x < 0.25) rises
                                return Vec<2>(0.25 + std::cos(a) * dx + std::sin(a) * dy,
                                              -std::sin(a) * dx + std::cos(a) * dy);
                            });
    }();
    return pair;
}

/// Sphere of radius 0.3 moved by 0.3 of its cut cells' size along x and 0.2 along z.
inline const StepPair<3>& sphere_pair() {
    static const StepPair<3> pair = [] {
        const double h = 2.0 / 64.0; // level 6 on a root box of edge 2
        return mesh_pair<3>(
            "sphere-shift", R"(
[case]
name = "remap-sphere"
dimension = 3
[geometry]
max_level = 6
feature_levels = 0
[[geometry.part]]
shape = "sphere"
radius = 0.3
subdivisions = 3
[domain]
lo = [-1.0, -1.0, -1.0]
hi = [1.0, 1.0, 1.0]
root_cells = [1, 1, 1]
base_level = 2
[freestream]
mach = 2.0
[reference]
length = 1.0
area = 1.0
moment_centre = [0.0, 0.0, 0.0]
)",
            [h](const Vec<3>& x) { return Vec<3>(x[0] + 0.3 * h, x[1], x[2] + 0.2 * h); });
    }();
    return pair;
}

} // namespace cartwheel::test
