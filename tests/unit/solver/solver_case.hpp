#pragma once
// Meshes for the solver's tests, built in memory by the mesher library from case text.
#include "common/casefile/case.hpp"
#include "mesher/build_mesh.hpp"
#include "mesher/case_geometry.hpp"
#include "tests/support/test_paths.hpp"

#include <fstream>
#include <string>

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

} // namespace cartwheel::test
