// Step meshes stored as differences from a base mesh (common/mesh/mesh_difference.hpp): the
// assembled mesh is the step mesh array by array and has its content id; files round-trip and
// refuse a missing or changed base and truncation; and the size of a difference of RM-1 with
// its canards turned, against the full mesh (the issue's target: under 5% for a 1-deg step).
// Figures go to build/validation/test_mesh_difference.csv.
#include "common/mesh/mesh_difference.hpp"

#include "common/io/container.hpp"
#include "common/mesh/mesh_content_id.hpp"
#include "mesher/build_mesh.hpp"
#include "mesher/case_geometry.hpp"

#include "tests/support/input_error.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/mesher/mesh_case.hpp"

#include <bit>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace cartwheel;
using ::testing::HasSubstr;

namespace {

namespace fs = std::filesystem;

test::ValidationTable& table() {
    static test::ValidationTable t("test_mesh_difference");
    return t;
}

template <int Dim> CartesianMesh<Dim> build(const Case& c, std::int64_t step = 0) {
    const CaseSurface<Dim> surface = assemble_case_surface<Dim>(c, 0);
    MeshSummary summary;
    CartesianMesh<Dim> m = build_cut_cell_mesh<Dim>(c, surface.surface, MeshOptions{}, summary);
    m.case_name = c.info.name;
    m.step = step;
    m.time_s = 1e-3 * static_cast<double>(step);
    return m;
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// Every array of `a` and `b` bitwise equal (gtest failures name the first that differs).
template <int Dim> void expect_identical(const CartesianMesh<Dim>& a, const CartesianMesh<Dim>& b) {
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
    EXPECT_EQ(a.root_cells, b.root_cells);
    EXPECT_TRUE(same_bits(a.morton, b.morton));
    EXPECT_TRUE(same_bits(a.level, b.level));
    EXPECT_TRUE(same_bits(a.region, b.region));
    EXPECT_TRUE(same_bits(a.flags, b.flags));
    EXPECT_TRUE(same_bits(a.volume, b.volume));
    EXPECT_TRUE(same_bits(a.centroid, b.centroid));
    EXPECT_TRUE(same_bits(a.face_cells, b.face_cells));
    EXPECT_TRUE(same_bits(a.face_axis, b.face_axis));
    EXPECT_TRUE(same_bits(a.face_area, b.face_area));
    EXPECT_TRUE(same_bits(a.face_centroid, b.face_centroid));
    EXPECT_TRUE(same_bits(a.wall_cell, b.wall_cell));
    EXPECT_TRUE(same_bits(a.wall_component, b.wall_component));
    EXPECT_TRUE(same_bits(a.wall_area, b.wall_area));
    EXPECT_TRUE(same_bits(a.wall_centroid, b.wall_centroid));
    ASSERT_EQ(a.components.size(), b.components.size());
    for (std::size_t i = 0; i < a.components.size(); ++i) {
        EXPECT_EQ(a.components[i].tag, b.components[i].tag);
        EXPECT_EQ(a.components[i].name, b.components[i].name);
    }
    ASSERT_EQ(a.wetted_surface.vertices.size(), b.wetted_surface.vertices.size());
    for (std::size_t i = 0; i < a.wetted_surface.vertices.size(); ++i)
        ASSERT_EQ(std::memcmp(a.wetted_surface.vertices[i].data(),
                              b.wetted_surface.vertices[i].data(), Dim * sizeof(double)),
                  0)
            << "surface vertex " << i;
    EXPECT_TRUE(same_bits(a.wetted_surface.facets, b.wetted_surface.facets));
    EXPECT_TRUE(same_bits(a.wetted_surface.facet_component, b.wetted_surface.facet_component));
    EXPECT_EQ(a.wetted_surface.components.size(), b.wetted_surface.components.size());
    ASSERT_EQ(a.parent.size(), b.parent.size());
    for (std::size_t k = 0; k < a.parent.size(); ++k) {
        EXPECT_TRUE(same_bits(a.parent[k], b.parent[k])) << "multigrid level " << k + 1;
        EXPECT_TRUE(same_bits(a.coarse_volume[k], b.coarse_volume[k]))
            << "multigrid level " << k + 1;
    }
    EXPECT_EQ(a.case_name, b.case_name);
    EXPECT_EQ(a.step, b.step);
    EXPECT_TRUE(std::memcmp(&a.time_s, &b.time_s, sizeof(double)) == 0);
}

/// A big fixed sphere and a small one beside it at x offset `dx` (the moving component).
Case two_spheres(const std::string& name, double dx) {
    return test::mesh_case_3d(name, 5,
                              fmt::format(R"(
[[geometry.part]]
shape = "sphere"
name = "body"
radius = 0.6
subdivisions = 3
[[geometry.part]]
shape = "sphere"
name = "mover"
radius = 0.3
subdivisions = 3
centre = [{}, 0.11, 0.07]
[geometry.component.mover]
max_level = 6
)",
                                          1.0 + dx));
}

/// A fixed circle and a small moving one in 2D.
Case two_circles(const std::string& name, double dx) {
    return test::mesh_case(name, fmt::format(R"(
[case]
name = "{}"
dimension = 2
[geometry]
max_level = 7
[[geometry.part]]
shape = "circle"
name = "body"
radius = 0.6
[[geometry.part]]
shape = "circle"
name = "mover"
radius = 0.25
centre = [{}, 0.13]
[domain]
lo = [-4.0, -4.0]
hi = [4.0, 4.0]
root_cells = [1, 1]
[freestream]
mach = 0.5
[reference]
length = 1.0
moment_centre = [0.0, 0.0]
)",
                                             name, 1.1 + dx));
}

/// make, apply, compare; file round trip through read_step_mesh. Returns the difference.
template <int Dim> MeshDifference<Dim> round_trip(const std::string& name,
                                                  const CartesianMesh<Dim>& base,
                                                  const CartesianMesh<Dim>& step) {
    const fs::path dir = test::scratch_dir(name);
    const std::uint64_t base_id = write_mesh(dir / "base.cwm", base);
    const std::uint64_t step_id = write_mesh(dir / "step.cwm", step);
    EXPECT_EQ(mesh_content_id(base), base_id);
    EXPECT_EQ(mesh_content_id(step), step_id);

    const MeshDifference<Dim> d = make_difference(base, step);
    EXPECT_EQ(d.step_content_id, step_id);
    const CartesianMesh<Dim> assembled = apply_difference(base, d);
    expect_identical(assembled, step);
    EXPECT_EQ(check_mesh(assembled), "");
    EXPECT_EQ(mesh_content_id(assembled), step_id);

    EXPECT_EQ(write_mesh_difference(dir / "step.cwd", d, dir / "base.cwm", base_id), step_id);
    EXPECT_EQ(step_mesh_dimension(dir / "step.cwd"), Dim);
    EXPECT_TRUE(is_mesh_difference(dir / "step.cwd"));
    EXPECT_EQ(read_step_mesh_content_id(dir / "step.cwd"), step_id);
    const StepMesh<Dim> back = read_step_mesh<Dim>(dir / "step.cwd");
    EXPECT_EQ(back.content_id, step_id);
    expect_identical(back.mesh, step);
    return d;
}

} // namespace

TEST(MeshDifference, MovedSphereAssemblesTheStepMesh) {
    const CartesianMesh<3> base = build<3>(two_spheres("diff_spheres_0", 0.0));
    const CartesianMesh<3> step = build<3>(two_spheres("diff_spheres_1", 0.01), 1); // 0.32 cell
    ASSERT_NE(base.cell_count(), 0u);
    const MeshDifference<3> d = round_trip("diff_spheres", base, step);
    EXPECT_GT(d.literal_rows(), 0u);
    const fs::path dir = test::binary_dir() / "test-scratch/diff_spheres";
    const double ratio = static_cast<double>(fs::file_size(dir / "step.cwd")) /
                         static_cast<double>(fs::file_size(dir / "step.cwm"));
    std::cout << fmt::format("two spheres, mover +0.01: {} cells, difference {} of the full file, "
                             "{} literal rows, {} runs\n",
                             step.cell_count(), ratio, d.literal_rows(), d.run_count());
    // The mover is about a tenth of the surface: the difference must be well below the mesh.
    EXPECT_LT(ratio, 0.5);
}

TEST(MeshDifference, LiteralGeometryOfUncutRowsIsStoredAsZeroResiduals) {
    // The literal rows of uncut cells and of faces between uncut cells hold the XOR of their
    // geometry with their boxes' (common/mesh/geometry_residuals.hpp): all zero bits. A cut
    // cell's centroid shares its box centre's leading bits.
    const CartesianMesh<3> base = build<3>(two_spheres("diff_residual_0", 0.0));
    const CartesianMesh<3> step = build<3>(two_spheres("diff_residual_1", 0.01), 1);
    const MeshDifference<3> d = make_difference(base, step);
    const CartesianMesh<3>& lit = d.literal;
    auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
    std::size_t uncut = 0, cut = 0, cut_sharing_exponents = 0;
    for (std::size_t i = 0; i < lit.cell_count(); ++i) {
        if (lit.flags[i] != 0) {
            ++cut;
            bool shared = true; // sign and exponent equal to the box centre's: top 12 bits 0
            for (double x : lit.centroid[i]) shared = shared && bits(x) < std::uint64_t{1} << 52;
            cut_sharing_exponents += shared;
            continue;
        }
        ++uncut;
        EXPECT_EQ(bits(lit.volume[i]), 0u) << i;
        for (double x : lit.centroid[i]) EXPECT_EQ(bits(x), 0u) << i;
    }
    std::size_t whole_faces = 0;
    for (std::size_t f = 0; f < lit.face_count(); ++f) {
        const auto [owner, neighbour] = lit.face_cells[f];
        if (step.flags[static_cast<std::size_t>(owner)] != 0 ||
            (neighbour >= 0 && step.flags[static_cast<std::size_t>(neighbour)] != 0))
            continue;
        ++whole_faces;
        EXPECT_EQ(bits(lit.face_area[f]), 0u) << f;
        for (double x : lit.face_centroid[f]) EXPECT_EQ(bits(x), 0u) << f;
    }
    EXPECT_GT(uncut, 100u);
    EXPECT_GT(cut, 100u);
    EXPECT_GT(cut_sharing_exponents, cut * 3 / 4) << cut;
    EXPECT_GT(whole_faces, 100u);
    // Decoded, the assembled mesh is the step's.
    expect_identical(apply_difference(base, d), step);
}

TEST(MeshDifference, MovedCircleAssemblesTheStepMesh2D) {
    const CartesianMesh<2> base = build<2>(two_circles("diff_circles_0", 0.0));
    const CartesianMesh<2> step = build<2>(two_circles("diff_circles_1", 0.013), 4);
    round_trip("diff_circles", base, step);
    // The other way round and a step with no shared cells (another domain) work too.
    round_trip("diff_circles_back", step, base);
}

TEST(MeshDifference, UnrelatedMeshesStillRoundTrip) {
    const CartesianMesh<3> a = build<3>(two_spheres("diff_unrelated_a", 0.0));
    Case other = test::mesh_case_3d("diff_unrelated_b", 4,
                                    "[[geometry.part]]\nshape = \"sphere\"\nradius = 0.45\n"
                                    "subdivisions = 2",
                                    {"[-1.5, -1.5, -1.5]", "[2.5, 1.5, 1.5]", "[4, 3, 3]"});
    const CartesianMesh<3> b = build<3>(other);
    round_trip("diff_unrelated", a, b);
}

TEST(MeshDifference, OneReaderReadsTheSharedBaseOnce) {
    // Two steps of one base through one StepMeshReader (as remap reads its pair): the same
    // meshes as read_step_mesh; a base rewritten in between is noticed, not reused.
    const CartesianMesh<2> base = build<2>(two_circles("diff_reader_0", 0.0));
    const CartesianMesh<2> one = build<2>(two_circles("diff_reader_1", 0.013), 1);
    const CartesianMesh<2> two = build<2>(two_circles("diff_reader_2", 0.026), 2);
    const fs::path dir = test::scratch_dir("diff_reader");
    const std::uint64_t base_id = write_mesh(dir / "base.cwm", base);
    write_mesh_difference(dir / "one.cwd", make_difference(base, one), dir / "base.cwm", base_id);
    write_mesh_difference(dir / "two.cwd", make_difference(base, two), dir / "base.cwm", base_id);
    StepMeshReader<2> reader;
    expect_identical(reader.read(dir / "one.cwd").mesh, one);
    expect_identical(reader.read(dir / "two.cwd").mesh, two);
    expect_identical(reader.read(dir / "base.cwm").mesh, base); // a full mesh reads as ever
    write_mesh(dir / "base.cwm", one);
    EXPECT_THAT(test::input_error_of([&] { reader.read(dir / "two.cwd"); }),
                HasSubstr("has changed"));
}

TEST(MeshDifference, IdenticalMeshesGiveAnEmptyDifference) {
    const CartesianMesh<3> base = build<3>(two_spheres("diff_same", 0.0));
    CartesianMesh<3> step = base;
    step.step = 7; // provenance may differ: it is stored whole
    step.time_s = 0.125;
    const MeshDifference<3> d = round_trip("diff_same", base, step);
    EXPECT_EQ(d.literal_rows(), 0u);
    EXPECT_EQ(d.cells, (std::vector<CopyRun>{{static_cast<std::uint32_t>(base.cell_count()), 0}}));
    const fs::path dir = test::binary_dir() / "test-scratch/diff_same";
    const auto bytes = fs::file_size(dir / "step.cwd");
    std::cout << fmt::format("identical meshes: difference {} bytes, mesh {} bytes\n", bytes,
                             fs::file_size(dir / "step.cwm"));
    // The header, the section table and the grid, provenance and components: a few kB.
    EXPECT_LT(bytes, 8192u);
    table().record("identical meshes", "difference file bytes (< 8192)", 0.0,
                   static_cast<double>(bytes), 8192.0);
}

TEST(MeshDifference, RefusesMissingOrChangedBaseAndTruncation) {
    const CartesianMesh<2> base = build<2>(two_circles("diff_refuse_0", 0.0));
    const CartesianMesh<2> step = build<2>(two_circles("diff_refuse_1", 0.02), 1);
    const fs::path dir = test::scratch_dir("diff_refuse");
    const std::uint64_t base_id = write_mesh(dir / "base.cwm", base);
    const MeshDifference<2> d = make_difference(base, step);
    write_mesh_difference(dir / "step.cwd", d, dir / "base.cwm", base_id);

    // The folder moves: the base is found beside the difference.
    const fs::path moved = test::scratch_dir("diff_refuse_moved");
    fs::copy_file(dir / "base.cwm", moved / "base.cwm");
    fs::copy_file(dir / "step.cwd", moved / "step.cwd");
    EXPECT_EQ(read_step_mesh<2>(moved / "step.cwd").content_id, mesh_content_id(step));

    // A full mesh reads through the same call, with its own id.
    const StepMesh<2> full = read_step_mesh<2>(dir / "base.cwm");
    EXPECT_EQ(full.content_id, base_id);
    EXPECT_FALSE(is_mesh_difference(dir / "base.cwm"));
    EXPECT_EQ(read_step_mesh_content_id(dir / "base.cwm"), base_id);
    expect_identical(full.mesh, base);

    // Wrong dimension, wrong kind.
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<3>(dir / "step.cwd"); }),
                HasSubstr("is 2D where 3D"));
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<3>(dir / "base.cwm"); }),
                HasSubstr("is 2D where 3D"));
    {
        ContainerWriter w(ContainerKind::remap_operator, 2);
        const std::vector<double> x{1.0};
        w.add_array("x", x);
        w.write(dir / "operator.cwo");
    }
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<2>(dir / "operator.cwo"); }),
                HasSubstr("holds a remap operator where a mesh was expected"));
    EXPECT_THAT(test::input_error_of([&] { step_mesh_dimension(dir / "operator.cwo"); }),
                HasSubstr("where a mesh was expected"));

    // The base changed (remeshed at another position): refused, naming both files.
    write_mesh(moved / "base.cwm", step);
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<2>(moved / "step.cwd"); }),
                HasSubstr("has changed"));

    // The base is missing.
    fs::remove(moved / "base.cwm");
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<2>(moved / "step.cwd"); }),
                HasSubstr("is missing"));

    // Truncated difference.
    const auto size = fs::file_size(dir / "step.cwd");
    fs::copy_file(dir / "step.cwd", dir / "cut.cwd");
    fs::resize_file(dir / "cut.cwd", size - 100);
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<2>(dir / "cut.cwd"); }),
                HasSubstr("truncated"));
    fs::resize_file(dir / "cut.cwd", 40);
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<2>(dir / "cut.cwd"); }),
                HasSubstr("truncated"));

    // A difference of another encoding (an older cartwheel's): refused, asking for a rebuild.
    {
        ContainerWriter w(ContainerKind::mesh_difference, 2);
        w.write(dir / "old.cwd");
    }
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<2>(dir / "old.cwd"); }),
                HasSubstr("another encoding"));

    // Missing file.
    EXPECT_THAT(test::input_error_of([&] { read_step_mesh<2>(dir / "absent.cwd"); }),
                HasSubstr("cannot open"));

    // In memory: a base of another shape is refused.
    EXPECT_THROW(apply_difference(step, d), std::invalid_argument);
}

namespace {

// RM-1 with the canards turned about their hinge line (the recipe's deflection), body cells of
// 1/4 D and canards of 1/8 D (test_build_mesh's CI resolution): difference file vs full file.
void rm1_steps(const std::vector<double>& deflections, test::ValidationTable& figures) {
    auto rm1 = [](const std::string& name, double deflection) {
        return test::mesh_case_3d(name, 8,
                                  fmt::format(R"(
[[geometry.part]]
shape = "missile"
canards = {{ deflection = {} }}
[geometry.component.canard_left]
max_level = 9
[geometry.component.canard_right]
max_level = 9
)",
                                              deflection),
                                  {"[-22.0, -16.0, -16.0]", "[42.0, 16.0, 16.0]", "[2, 1, 1]"});
    };
    const CartesianMesh<3> base = build<3>(rm1("diff_rm1_base", 0.0));
    const fs::path dir = test::scratch_dir("diff_rm1");
    const std::uint64_t base_id = write_mesh(dir / "base.cwm", base);
    for (double deflection : deflections) {
        SCOPED_TRACE(deflection);
        const CartesianMesh<3> step = build<3>(rm1("diff_rm1_step", deflection), 1);
        const fs::path full = dir / fmt::format("step_{}.cwm", deflection);
        const fs::path diff = dir / fmt::format("step_{}.cwd", deflection);
        const std::uint64_t step_id = write_mesh(full, step);
        using clock = std::chrono::steady_clock;
        const auto t0 = clock::now();
        const MeshDifference<3> d = make_difference(base, step);
        const auto t1 = clock::now();
        const CartesianMesh<3> assembled = apply_difference(base, d);
        const auto t2 = clock::now();
        expect_identical(assembled, step);
        EXPECT_EQ(mesh_content_id(assembled), step_id);
        write_mesh_difference(diff, d, dir / "base.cwm", base_id);
        EXPECT_EQ(read_step_mesh<3>(diff).content_id, step_id);

        const double full_bytes = static_cast<double>(fs::file_size(full));
        const double diff_bytes = static_cast<double>(fs::file_size(diff));
        const double ratio = diff_bytes / full_bytes;
        std::cout << fmt::format(
            "RM-1 canards 0 -> {} deg: {} cells, full {:.0f} bytes, difference {:.0f} bytes "
            "({:.2f}%), {} literal rows, {} runs; make {:.3f} s, apply {:.3f} s\n",
            deflection, step.cell_count(), full_bytes, diff_bytes, 100 * ratio, d.literal_rows(),
            d.run_count(), std::chrono::duration<double>(t1 - t0).count(),
            std::chrono::duration<double>(t2 - t1).count());
        const std::string case_name =
            fmt::format("RM-1 body 1/4 D, canards 1/8 D, 0 -> {} deg", deflection);
        const double changed_cells =
            static_cast<double>(d.literal.cell_count()) / static_cast<double>(step.cell_count());
        figures.record(case_name, "literal cells / cells (reported)", 0.0, changed_cells, 1.0);
        // The issue's target: under 5% of the full file for a 1-deg step. Every wall piece of
        // a turned canard changes (8% of all wall pieces at this resolution) and the octree is
        // refined anew within a cell or two of the canards, so the literal rows alone are 6%
        // of the full file; packing them (deflate) brings the file to about 3%.
        if (deflection == 1.0)
            EXPECT_TRUE(figures.record(case_name, "difference / full mesh bytes (< 0.05)", 0.0,
                                       ratio, 0.05));
        else
            figures.record(case_name, "difference / full mesh bytes (reported)", 0.0, ratio, 1.0);
    }
}

} // namespace

TEST(MeshDifference, Rm1OneDegreeCanardStep) { rm1_steps({1.0}, table()); }

// The larger deflections, behind the `slow` label (test_mesh_difference_slow).
TEST(MeshDifferenceSlow, DISABLED_Rm1LargerCanardDeflections) {
    test::ValidationTable slow("test_mesh_difference_slow");
    rm1_steps({7.3, 15.0}, slow);
}

// By hand, on meshes the mesher wrote (e.g. the quickstart at ~1M cells):
//   CARTWHEEL_DIFF_BASE=base.cwm CARTWHEEL_DIFF_STEP=step.cwm
//     build-diff/tests/test_mesh_difference --gtest_also_run_disabled_tests
//     --gtest_filter='*MeasureFiles*'     (one command line)
// writes step.cwm's difference beside it (step.cwm.cwd) and prints sizes and timings.
namespace {

void measure_files(const fs::path& base_path, const fs::path& step_path) {
    using clock = std::chrono::steady_clock;
    auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    const StepMesh<3> base = read_step_mesh<3>(base_path);
    const StepMesh<3> step = read_step_mesh<3>(step_path);
    const auto t0 = clock::now();
    const MeshDifference<3> d = make_difference(base.mesh, step.mesh);
    const auto t1 = clock::now();
    const CartesianMesh<3> assembled = apply_difference(base.mesh, d);
    const auto t2 = clock::now();
    const std::uint64_t assembled_id = mesh_content_id(assembled);
    const auto t3 = clock::now();
    EXPECT_EQ(assembled_id, step.content_id);
    expect_identical(assembled, step.mesh);
    const fs::path diff_path = step_path.string() + ".cwd";
    write_mesh_difference(diff_path, d, base_path, base.content_id);
    const auto t4 = clock::now();
    const StepMesh<3> back = read_step_mesh<3>(diff_path);
    const auto t5 = clock::now();
    EXPECT_EQ(back.content_id, step.content_id);
    std::cout << fmt::format(
        "{} cells, {} faces: full {} bytes, difference {} bytes ({:.3f}%), {} literal rows, "
        "{} runs\nmake_difference {:.3f} s (content id included), apply_difference {:.3f} s, "
        "content id {:.3f} s, write difference {:.3f} s, read_step_mesh (base + difference) "
        "{:.3f} s\n",
        step.mesh.cell_count(), step.mesh.face_count(), fs::file_size(step_path),
        fs::file_size(diff_path),
        100.0 * static_cast<double>(fs::file_size(diff_path)) /
            static_cast<double>(fs::file_size(step_path)),
        d.literal_rows(), d.run_count(), seconds(t0, t1), seconds(t1, t2), seconds(t2, t3),
        seconds(t3, t4), seconds(t4, t5));
}

} // namespace

TEST(MeshDifference, DISABLED_MeasureFiles) {
    const char* base_env = std::getenv("CARTWHEEL_DIFF_BASE");
    const char* step_env = std::getenv("CARTWHEEL_DIFF_STEP");
    if (!base_env || !step_env) GTEST_SKIP() << "set CARTWHEEL_DIFF_BASE and CARTWHEEL_DIFF_STEP";
    measure_files(base_env, step_env);
}

// By hand at a larger size, building the meshes in memory from two case files (e.g. the
// quickstart with canards = { deflection = 0 } and { deflection = 1 }):
//   CARTWHEEL_DIFF_BASE_CASE=d0/case.toml CARTWHEEL_DIFF_STEP_CASE=d1/case.toml
//     build-diff/tests/test_mesh_difference --gtest_also_run_disabled_tests
//     --gtest_filter='*MeasureCases*'     (one command line)
// writes base.cwm beside the base case, step.cwm and step.cwd beside the step case, and
// prints sizes and timings (then DISABLED_MeasureFiles can be run on the written files).
TEST(MeshDifference, DISABLED_MeasureCases) {
    const char* base_env = std::getenv("CARTWHEEL_DIFF_BASE_CASE");
    const char* step_env = std::getenv("CARTWHEEL_DIFF_STEP_CASE");
    if (!base_env || !step_env)
        GTEST_SKIP() << "set CARTWHEEL_DIFF_BASE_CASE and CARTWHEEL_DIFF_STEP_CASE";
    const fs::path base_case = base_env, step_case = step_env;
    const fs::path base_path = base_case.parent_path() / "base.cwm";
    if (!fs::exists(base_path)) write_mesh(base_path, build<3>(load_case(base_case)));
    const CartesianMesh<3> step = build<3>(load_case(step_case), 1);
    write_mesh(step_case.parent_path() / "step.cwm", step);
    measure_files(base_path, step_case.parent_path() / "step.cwm");
}
