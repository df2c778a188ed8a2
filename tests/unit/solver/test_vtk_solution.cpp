// The solver's VTK output: the volume .vtu and the surface .vtp read back with VTK's own
// readers (counts, arrays and their components, freestream values), the facets' pressures
// against a known pressure field, facets lying in grid lines, and the snapshot series of a
// steady run (.pvd collections, the solve unchanged by writing them).
#include "common/mesh/grid.hpp"
#include "solver/mesh/flow_levels.hpp"
#include "solver/output/vtk_series.hpp"
#include "solver/output/vtk_solution.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/unsteady/unsteady_solver.hpp"
#include "tests/support/fpe.hpp"
#include "tests/unit/solver/solver_case.hpp"

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

namespace cartwheel {
namespace {

using test::mesh_of;
using test::solver_case;

/// A circle (2D) or sphere (3D) of radius 0.3 in [-1, 1]^Dim, cells of 2/2^5 (2D) or 2/2^4 (3D)
/// at the wall; `extra` is appended to the case text.
template <int Dim> Case body_case(const std::string& name, const std::string& extra = "") {
    const std::string body =
        Dim == 3 ? "dimension = 3\n[geometry]\nmax_level = 4\n[[geometry.part]]\nshape = "
                   "\"sphere\"\nradius = 0.3\n[domain]\nlo = [-1.0, -1.0, -1.0]\nhi = [1.0, 1.0, "
                   "1.0]\nroot_cells = [1, 1, 1]\nbase_level = 2\n[freestream]\nmach = 0.6\n"
                   "alpha_deg = 10.0\n[reference]\nlength = 1.0\narea = 1.0\nmoment_centre = "
                   "[0.0, 0.0, 0.0]\n"
                 : "dimension = 2\n[geometry]\nmax_level = 5\n[[geometry.part]]\nshape = "
                   "\"circle\"\nradius = 0.3\nsegments = 96\n[domain]\nlo = [-1.0, -1.0]\nhi = "
                   "[1.0, 1.0]\nroot_cells = [1, 1]\nbase_level = 3\n[freestream]\nmach = 0.6\n"
                   "alpha_deg = 10.0\n[reference]\nlength = 1.0\narea = 1.0\nmoment_centre = "
                   "[0.0, 0.0]\n";
    return solver_case("vtk_" + name,
                       "[case]\nname = \"" + name + "\"\n" + body + "[time]\ncycles = 4\n" + extra);
}

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const std::filesystem::path& path) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> read_vtp(const std::filesystem::path& path) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
}

/// The `file` attributes of a .pvd, in order.
std::vector<std::string> pvd_files(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    std::vector<std::string> files;
    const std::regex file_attribute("file=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), file_attribute);
         it != std::sregex_iterator(); ++it)
        files.push_back((*it)[1]);
    return files;
}

template <int Dim> Primitive<Dim> freestream_of(const Case& c, const Gas& gas) {
    return freestream_state<Dim>(gas, c.freestream.mach,
                                 c.freestream.direction(Dim).template head<Dim>());
}

/// A run of 0 cycles writes the freestream: every cell has Cp = 0, no entropy error, the
/// freestream Mach number and velocity; both files have one VTK cell per control volume or
/// surface facet, with every array and its number of components.
template <int Dim> void expect_freestream_files() {
    const Case c = body_case<Dim>("freestream" + std::to_string(Dim));
    const CartesianMesh<Dim> mesh = mesh_of<Dim>(c);
    ASSERT_GT(mesh.wetted_surface.facet_count(), 0u) << "the mesher must fill the surface";
    ASSERT_GT(mesh.wall_count(), 0u);
    const auto dir = test::scratch_dir("vtk_freestream" + std::to_string(Dim));
    SteadyOptions run;
    run.output_folder = dir;
    run.max_cycles = 0;
    solve_steady<Dim>(c, mesh, run);

    test::FpeTrapsOff traps; // VTK's readers compute with infinities on purpose
    const auto grid = read_vtu(dir / "solution.vtu");
    ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(mesh.cell_count()));
    EXPECT_EQ(grid->GetCellType(0), Dim == 3 ? VTK_VOXEL : VTK_PIXEL);
    vtkCellData* data = grid->GetCellData();
    for (const char* name : {"density", "pressure", "mach", "cp", "entropy_error", "level",
                             "region", "cut", "residual"}) {
        ASSERT_NE(data->GetArray(name), nullptr) << name;
        EXPECT_EQ(data->GetArray(name)->GetNumberOfComponents(), 1) << name;
    }
    vtkDataArray* velocity = data->GetArray("velocity");
    ASSERT_NE(velocity, nullptr);
    ASSERT_EQ(velocity->GetNumberOfComponents(), 3);
    const Gas gas{c.freestream.gamma};
    const Primitive<Dim> free = freestream_of<Dim>(c, gas);
    std::size_t cut = 0;
    for (vtkIdType i = 0; i < grid->GetNumberOfCells(); ++i) {
        EXPECT_NEAR(data->GetArray("cp")->GetTuple1(i), 0.0, 1e-13) << i;
        EXPECT_NEAR(data->GetArray("entropy_error")->GetTuple1(i), 0.0, 1e-13) << i;
        EXPECT_NEAR(data->GetArray("mach")->GetTuple1(i), c.freestream.mach, 1e-13) << i;
        EXPECT_NEAR(data->GetArray("density")->GetTuple1(i), 1.0, 1e-14) << i;
        const double* u = velocity->GetTuple3(i);
        for (int d = 0; d < 3; ++d)
            EXPECT_NEAR(u[d], d < Dim ? free.u[d] : 0.0, 1e-14) << i << " " << d;
        const auto cell = static_cast<std::size_t>(i);
        EXPECT_EQ(data->GetArray("level")->GetTuple1(i), mesh.level[cell]);
        EXPECT_EQ(data->GetArray("region")->GetTuple1(i), mesh.region[cell]);
        cut += data->GetArray("cut")->GetTuple1(i) == 1.0;
    }
    std::size_t mesh_cut = 0;
    for (std::uint8_t f : mesh.flags) mesh_cut += (f & cell_cut) != 0;
    EXPECT_EQ(cut, mesh_cut);

    const auto surface = read_vtp(dir / "surface.vtp");
    ASSERT_EQ(surface->GetNumberOfCells(),
              static_cast<vtkIdType>(mesh.wetted_surface.facet_count()));
    for (const char* name : {"cp", "pressure", "cell", "component", "component_tag"}) {
        ASSERT_NE(surface->GetCellData()->GetArray(name), nullptr) << name;
        EXPECT_EQ(surface->GetCellData()->GetArray(name)->GetNumberOfComponents(), 1) << name;
    }
    for (vtkIdType f = 0; f < surface->GetNumberOfCells(); ++f)
        EXPECT_GE(surface->GetCellData()->GetArray("cell")->GetTuple1(f), 0.0) << f;
    const auto files = pvd_files(dir / "solution.pvd");
    ASSERT_EQ(files, std::vector<std::string>{"solution.vtu"});
    EXPECT_EQ(pvd_files(dir / "surface.pvd"), std::vector<std::string>{"surface.vtp"});
}

TEST(VtkSolution, FreestreamFiles2D) { expect_freestream_files<2>(); }
TEST(VtkSolution, FreestreamFiles3D) { expect_freestream_files<3>(); }

/// Gas at rest with the pressure p_inf (1 + x / 10): at first order a wall piece carries its
/// cell's pressure exactly, so every facet must show the pressure of a cut cell whose leaf
/// box holds its centroid (nudged into the fluid), within a cell of the field's value there;
/// and sum p A over the facets, the discrete integral of p n over the body, must approach
/// grad p times the body volume.
template <int Dim> void expect_facets_take_their_cells_pressure() {
    const Case c = body_case<Dim>("field" + std::to_string(Dim));
    const CartesianMesh<Dim> mesh = mesh_of<Dim>(c, 1);
    const auto levels = make_flow_levels(mesh, 1);
    const FlowLevel<Dim>& fine = levels[0];
    const Gas gas{c.freestream.gamma};
    const Primitive<Dim> free = freestream_of<Dim>(c, gas);
    const double gradient = free.p / 10.0;
    std::vector<Conserved<Dim>> q(mesh.cell_count());
    for (std::size_t i = 0; i < q.size(); ++i) {
        Primitive<Dim> w;
        w.rho = 1.0;
        w.p = free.p + gradient * fine.centroid[i][0];
        q[i] = gas.conserved(w);
    }
    SpatialScheme first_order;
    first_order.order = 1;
    LevelResidual<Dim> residual(fine, gas, first_order, BoundaryData<Dim>{free, {}});
    std::vector<Conserved<Dim>> r;
    residual.residual(q, r, true);
    const std::vector<double> p_wall = wall_pressures(residual, q);
    for (std::size_t w = 0; w < fine.wall_count(); ++w) {
        const auto cell = static_cast<std::size_t>(fine.wall_cell[w]);
        EXPECT_NEAR(p_wall[cell], gas.primitive<Dim>(q[cell]).p, 1e-14) << w;
    }

    const std::vector<std::int64_t> facet_cell = facet_cells(mesh, fine);
    const auto path = test::scratch_dir("vtk_field" + std::to_string(Dim)) / "surface.vtp";
    write_surface_cp_vtp(path, mesh, free, facet_cell, p_wall);
    test::FpeTrapsOff traps;
    const auto poly = read_vtp(path);
    const Surface<Dim>& s = mesh.wetted_surface;
    ASSERT_EQ(poly->GetNumberOfCells(), static_cast<vtkIdType>(s.facet_count()));
    vtkDataArray* pressure = poly->GetCellData()->GetArray("pressure");
    vtkDataArray* cp = poly->GetCellData()->GetArray("cp");
    vtkDataArray* source = poly->GetCellData()->GetArray("cell");
    ASSERT_TRUE(pressure && cp && source);
    const Grid<Dim> grid = grid_of(mesh);
    std::vector<bool> has_wall(mesh.cell_count(), false);
    for (std::int32_t cell : mesh.wall_cell) has_wall[static_cast<std::size_t>(cell)] = true;
    const double q_inf = 0.5 * c.freestream.mach * c.freestream.mach;
    Vec<Dim> integral = Vec<Dim>::Zero();
    for (std::size_t f = 0; f < s.facet_count(); ++f) {
        const auto id = static_cast<vtkIdType>(f);
        const auto cell = static_cast<std::int64_t>(source->GetTuple1(id));
        ASSERT_GE(cell, 0) << f;
        const auto i = static_cast<std::size_t>(cell);
        EXPECT_TRUE(has_wall[i]) << f;
        EXPECT_EQ(pressure->GetTuple1(id), p_wall[i]) << f;
        EXPECT_NEAR(cp->GetTuple1(id), (p_wall[i] - free.p) / q_inf, 1e-12) << f;
        Vec<Dim> centre = Vec<Dim>::Zero();
        for (std::int32_t v : s.facets[f]) centre += s.vertices[static_cast<std::size_t>(v)];
        centre /= Dim;
        const Box<Dim> box = grid.cell_box(grid.keys().decode(mesh.morton[i], mesh.level[i]));
        const double h = (box.hi - box.lo).maxCoeff();
        for (int a = 0; a < Dim; ++a) {
            EXPECT_LE(box.lo[a] - 1e-9 * h, centre[a]) << f;
            EXPECT_LE(centre[a], box.hi[a] + 1e-9 * h) << f;
        }
        EXPECT_LE(std::abs(pressure->GetTuple1(id) - (free.p + gradient * centre[0])),
                  gradient * h * std::sqrt(double{Dim}))
            << f;
        // Facet area vector, out of the body (into the fluid).
        const Vec<Dim> e = s.vertices[static_cast<std::size_t>(s.facets[f][1])] -
                           s.vertices[static_cast<std::size_t>(s.facets[f][0])];
        Vec<Dim> area;
        if constexpr (Dim == 3)
            area = 0.5 * e.cross(Vec3(s.vertices[static_cast<std::size_t>(s.facets[f][2])] -
                                      s.vertices[static_cast<std::size_t>(s.facets[f][0])]));
        else
            area = Vec2(e.y(), -e.x());
        integral += pressure->GetTuple1(id) * area;
    }
    // Normals out of the body: the integral of p n over its surface is grad p V. (The cut
    // cells' centroids lie off the wall, on the fluid side: a bias of a few per cent.)
    const double body = enclosed_volume(s);
    EXPECT_NEAR(integral[0], gradient * body, 0.1 * gradient * body);
    for (int a = 1; a < Dim; ++a) EXPECT_NEAR(integral[a], 0.0, 0.05 * gradient * body) << a;
}

TEST(VtkSolution, FacetsTakeTheirCellsWallPressure2D) {
    expect_facets_take_their_cells_pressure<2>();
}
TEST(VtkSolution, FacetsTakeTheirCellsWallPressure3D) {
    expect_facets_take_their_cells_pressure<3>();
}

/// A square body whose sides lie in grid lines: the centroids of its lower and left sides
/// belong, by the half-open rule, to leaves inside the body (removed), so those facets must
/// find the wall cells beside them; every facet must take a cell with wall pieces whose closed
/// box holds its centroid.
TEST(VtkSolution, FacetsInAGridLineFindTheirWallCells) {
    const Case c = body_case<2>("square");
    Surface<2> square;
    const Vec2 corners[] = {Vec2(-0.5, -0.5), Vec2(0.5, -0.5), Vec2(0.5, 0.5), Vec2(-0.5, 0.5)};
    constexpr int per_side = 3; // counter-clockwise: normals out of the body
    for (int side = 0; side < 4; ++side)
        for (int k = 0; k < per_side; ++k)
            square.vertices.push_back(corners[side] + (corners[(side + 1) % 4] - corners[side]) *
                                                          (static_cast<double>(k) / per_side));
    const auto n = static_cast<std::int32_t>(square.vertices.size());
    for (std::int32_t v = 0; v < n; ++v) {
        square.facets.push_back({v, (v + 1) % n});
        square.facet_component.push_back(0);
    }
    square.components = {{1, "square"}};
    MeshSummary summary;
    const CartesianMesh<2> mesh = build_cut_cell_mesh<2>(c, square, MeshOptions{1, {}, 0}, summary);
    const auto levels = make_flow_levels(mesh, 1);
    const std::vector<std::int64_t> facet_cell = facet_cells(mesh, levels[0]);
    const Surface<2>& s = mesh.wetted_surface;
    ASSERT_EQ(facet_cell.size(), s.facet_count());
    const Grid<2> grid = grid_of(mesh);
    std::vector<bool> has_wall(mesh.cell_count(), false);
    for (std::int32_t cell : mesh.wall_cell) has_wall[static_cast<std::size_t>(cell)] = true;
    std::size_t beside = 0; // facets whose own leaf (half-open rule) has no wall piece
    for (std::size_t f = 0; f < s.facet_count(); ++f) {
        const Vec2 a = s.vertices[static_cast<std::size_t>(s.facets[f][0])];
        const Vec2 b = s.vertices[static_cast<std::size_t>(s.facets[f][1])];
        const Vec2 centre = 0.5 * (a + b);
        const auto [first, last] = cells_at(grid, mesh, centre);
        bool leaf_has_wall = false;
        for (std::size_t k = first; k < last; ++k) leaf_has_wall = leaf_has_wall || has_wall[k];
        beside += !leaf_has_wall;
        ASSERT_GE(facet_cell[f], 0) << f;
        const auto i = static_cast<std::size_t>(facet_cell[f]);
        EXPECT_TRUE(has_wall[i]) << f;
        const Box<2> box = grid.cell_box(grid.keys().decode(mesh.morton[i], mesh.level[i]));
        EXPECT_TRUE((box.lo.array() <= centre.array()).all() &&
                    (centre.array() <= box.hi.array()).all())
            << f << " at " << centre.transpose();
    }
    EXPECT_GT(beside, 0u) << "the wedge's base must lie in the grid line x = 1";
}

/// vtk_every = 2 over 4 cycles: numbered snapshots at cycles 2 and 4 listed in order, the final
/// files written but not listed twice, and the solution identical to a run writing nothing.
TEST(VtkSolution, SnapshotSeriesOfASteadyRun) {
    const Case c = body_case<2>("series", "[output]\nvtk_every = 2\n");
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    const auto dir = test::scratch_dir("vtk_series");
    SteadyOptions run;
    run.output_folder = dir;
    run.max_cycles = 4;
    std::vector<Conserved<2>> with_output, without_output;
    solve_steady<2>(c, mesh, run, &with_output);
    SteadyOptions quiet;
    quiet.max_cycles = 4;
    solve_steady<2>(c, mesh, quiet, &without_output);
    EXPECT_EQ(with_output, without_output) << "writing snapshots must not change the solve";

    test::FpeTrapsOff traps;
    EXPECT_EQ(pvd_files(dir / "solution.pvd"),
              (std::vector<std::string>{"solution_000002.vtu", "solution_000004.vtu"}));
    EXPECT_EQ(pvd_files(dir / "surface.pvd"),
              (std::vector<std::string>{"surface_000002.vtp", "surface_000004.vtp"}));
    for (const char* name : {"solution_000002.vtu", "solution_000004.vtu", "solution.vtu"})
        EXPECT_EQ(read_vtu(dir / name)->GetNumberOfCells(),
                  static_cast<vtkIdType>(mesh.cell_count()))
            << name;
    for (const char* name : {"surface_000002.vtp", "surface.vtp"})
        EXPECT_EQ(read_vtp(dir / name)->GetNumberOfCells(),
                  static_cast<vtkIdType>(mesh.wetted_surface.facet_count()))
            << name;
    // The flow has started: the cycle-4 snapshot is no longer the freestream.
    const auto last = read_vtu(dir / "solution_000004.vtu");
    double largest = 0.0;
    for (vtkIdType i = 0; i < last->GetNumberOfCells(); ++i)
        largest = std::max(largest, std::abs(last->GetCellData()->GetArray("cp")->GetTuple1(i)));
    EXPECT_GT(largest, 1e-3);
}

/// The (timestep, file) entries of a .pvd, read with VTK's XML parser.
std::vector<std::pair<double, std::string>> pvd_entries(const std::filesystem::path& path) {
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(path.c_str());
    EXPECT_EQ(parser->Parse(), 1) << path;
    std::vector<std::pair<double, std::string>> entries;
    vtkXMLDataElement* root = parser->GetRootElement();
    if (!root) return entries;
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!collection) return entries;
    for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
        vtkXMLDataElement* set = collection->GetNestedElement(k);
        double t = 0.0;
        set->GetScalarAttribute("timestep", t);
        entries.emplace_back(t, set->GetAttribute("file"));
    }
    return entries;
}

TEST(VtkSolution, DualTimeSeriesAtPhysicalTimesInTheInertialFrame) {
    // The circle case's box pitching 20 deg about (0.3, 0.2): snapshots every 3 of 9 steps.
    const std::string name = "dual-series";
    const Case c = solver_case("vtk_" + name, R"(
[case]
name = "dual-series"
dimension = 2
[geometry]
max_level = 5
[[geometry.part]]
shape = "circle"
radius = 0.3
segments = 96
[domain]
lo = [-1.0, -1.0]
hi = [1.0, 1.0]
root_cells = [1, 1]
base_level = 3
[freestream]
mach = 0.6
alpha_deg = 10.0
temperature_k = 288.15
[reference]
length = 1.0
length_m = 1.0
moment_centre = [0.0, 0.0]
[motion.pitching]
amplitude_deg = 20.0
reduced_frequency = 0.5
pitch_point = [0.3, 0.2]
[time]
mode = "unsteady"
steps_per_cycle = 36
steps = 9
inner_cycles = 5
[output]
vtk_every = 3
)");
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    const auto dir = test::scratch_dir("vtk_dual_series");
    UnsteadyOptions<2> run;
    run.output_folder = dir;
    solve_unsteady<2>(c, mesh, run, nullptr);

    test::FpeTrapsOff traps;
    const auto entries = pvd_entries(dir / "solution.pvd");
    ASSERT_EQ(entries.size(), 3u); // steps 3, 6 and 9 (the final snapshot is step 9's)
    const double dt_s = c.time.dt_s.value();
    const PitchingMotion& pitch = c.motion.pitching->motion;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const double t = 3.0 * static_cast<double>(k + 1) * dt_s;
        EXPECT_NEAR(entries[k].first, t, 1e-12 * t) << entries[k].second;
        const auto grid = read_vtu(dir / entries[k].second);
        ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(mesh.cell_count()));
        EXPECT_EQ(grid->GetCell(0)->GetCellType(), VTK_QUAD); // placed cells are quads
        // The box's corner (1, 1) where the pitching has put it: nose up turns the plane
        // clockwise about the pitch point.
        const double a = pitch.alpha_deg(t) * std::numbers::pi / 180.0;
        const double x = 0.3 + std::cos(a) * 0.7 + std::sin(a) * 0.8;
        const double y = 0.2 - std::sin(a) * 0.7 + std::cos(a) * 0.8;
        double nearest = 1e9;
        for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
            double p[3];
            grid->GetPoint(i, p);
            nearest = std::min(nearest, std::hypot(p[0] - x, p[1] - y));
        }
        EXPECT_LT(nearest, 1e-12) << entries[k].second;
    }
}

TEST(VtkSolution, VolumeAndSurfaceSwitchOff) {
    const Case c = body_case<2>("switches", "[output]\nvtk_volume = false\n");
    const CartesianMesh<2> mesh = mesh_of<2>(c);
    const auto dir = test::scratch_dir("vtk_switches");
    SteadyOptions run;
    run.output_folder = dir;
    run.max_cycles = 1;
    solve_steady<2>(c, mesh, run);
    EXPECT_FALSE(std::filesystem::exists(dir / "solution.vtu"));
    EXPECT_FALSE(std::filesystem::exists(dir / "solution.pvd"));
    EXPECT_TRUE(std::filesystem::exists(dir / "surface.vtp"));
}

TEST(PvdSeries, AResumedRunKeepsTheEarlierSnapshots) {
    const auto dir = test::scratch_dir("vtk_pvd_resume");
    for (const char* name : {"solution_000010.vtu", "solution_000002.vtu", "solution_000030.vtu",
                             "solution_x.vtu", "solution.vtu", "surface_000002.vtp"})
        std::ofstream(dir / name) << "x";
    PvdSeries series(dir / "solution.pvd");
    series.adopt_existing("solution", ".vtu", 20);
    series.add(20, "solution_000020.vtu");
    EXPECT_EQ(pvd_files(dir / "solution.pvd"),
              (std::vector<std::string>{"solution_000002.vtu", "solution_000010.vtu",
                                        "solution_000020.vtu"}));
    EXPECT_TRUE(series.has(10));
    EXPECT_FALSE(series.has(30));
}

} // namespace
} // namespace cartwheel
