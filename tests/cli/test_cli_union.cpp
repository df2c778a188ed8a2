// The mesher end to end on geometries whose surface union needs the rounding repair
// (mesher/surface/rounding_repair.hpp): issue 23's uncanted "x"-tail missile meshes, its
// volume identity holds to 1e-12 and every control volume closes; so do parts that touch along
// an edge or stand on a face.
#include "common/mesh/cartesian_mesh.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/unit/mesher/mesh_invariants.hpp"

#include <array>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace cartwheel;
using ::testing::HasSubstr;

namespace {

struct Outcome {
    int status = -1;
    std::string err;
};

/// The mesher with `args`, in the environment `env` ("NAME=value ...", prefixed to the command).
Outcome run_mesher(const std::string& args, const fs::path& dir, const std::string& env = "") {
    const fs::path err = dir / "stderr.txt";
    std::string command;
    if (!env.empty()) command.append("env ").append(env).append(" ");
    command.append(test::program("mesher").string()).append(" ").append(args);
    command.append(" >/dev/null 2>").append(err.string());
    const int raw = std::system(command.c_str());
    Outcome r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(err);
    std::stringstream s;
    s << in.rdbuf();
    r.err = s.str();
    fs::remove(err);
    return r;
}

/// Writes the box [lo, hi] as an ASCII Cart3D file (12 triangles, outward, one component).
void write_box_tri(const fs::path& path, const std::array<double, 3>& lo,
                   const std::array<double, 3>& hi) {
    std::ofstream out(path);
    out.precision(17);
    out << "8 12\n";
    for (int c = 0; c < 8; ++c)
        out << (c & 1 ? hi[0] : lo[0]) << " " << (c & 2 ? hi[1] : lo[1]) << " "
            << (c & 4 ? hi[2] : lo[2]) << "\n";
    const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads)
        out << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << "\n"
            << q[0] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
    for (int f = 0; f < 12; ++f) out << "1\n";
}

/// A case in `dir` of three Cart3D boxes: b touches a along part of an edge, c stands on a's
/// top face (issue 23); returns its path.
fs::path write_touching_case(const fs::path& dir) {
    write_box_tri(dir / "a.tri", {0, 0, 0}, {1, 1, 1});
    write_box_tri(dir / "b.tri", {1, 1, 0.25}, {2, 2, 0.75});
    write_box_tri(dir / "c.tri", {0.25, 0.25, 1}, {0.5, 0.75, 1.5});
    std::ofstream(dir / "case.toml") << R"([case]
name = "touching-boxes"
dimension = 3
[geometry]
max_level = 6
[[geometry.part]]
file = "a.tri"
names = ["a"]
[[geometry.part]]
file = "b.tri"
names = ["b"]
[[geometry.part]]
file = "c.tri"
names = ["c"]
[domain]
lo = [-2.0, -2.0, -2.0]
hi = [4.0, 4.0, 4.0]
root_cells = [1, 1, 1]
[freestream]
mach = 0.5
[reference]
length = 1.0
area = 1.0
moment_centre = [0.0, 0.0, 0.0]
)";
    return dir / "case.toml";
}

} // namespace

TEST(CliUnion, UncantedXTailMissileMeshesAndItsCellsClose) {
    const fs::path dir = test::scratch_dir("cli_union_x_tails");
    const fs::path mesh = dir / "m.cwm";
    const Outcome r = run_mesher((test::test_data_dir() / "cli/missile_x_tails.toml").string() +
                                     " -o " + mesh.string(),
                                 dir);
    ASSERT_EQ(r.status, 0) << r.err;
    // The repair acted and said so.
    EXPECT_THAT(r.err, HasSubstr("snapped onto a neighbour"));
    // fluid + body = box to 1e-12 relative.
    std::smatch match;
    const std::regex balance("relative error (-?[0-9.e+-]+)");
    ASSERT_TRUE(std::regex_search(r.err, match, balance)) << r.err;
    EXPECT_LT(std::abs(std::stod(match[1].str())), 1e-12) << match[0];
    const CartesianMesh<3> m = read_mesh<3>(mesh);
    EXPECT_GT(m.wall_count(), 1000u);
    EXPECT_LT(test::worst_closure(m), 1e-12);
}

// The union's output does not depend on where the heap puts things (CGAL's corefinement breaks
// ties by address; mesher/surface/union_3d.cpp puts its output in a canonical order) nor on the
// thread count: the mesh files are the same bytes under four glibc heap layouts and with 1 or 2
// threads, for the "x"-tail missile (3D), an airfoil with an overlapping flap at 30 deg (2D,
// CGAL's Polygon_set_2) and boxes touching along an edge (the exact construction of a union
// that is not a manifold).
TEST(CliUnion, UnionMeshesAreTheSameBytesUnderAnyHeapLayoutOrThreadCount) {
    const fs::path dir = test::scratch_dir("cli_union_heap_layouts");
    const fs::path flap = dir / "flap.toml";
    std::ofstream(flap) << R"([case]
name = "flap_heap_layouts"
dimension = 2
[geometry]
max_level = 9
[[geometry.part]]
shape = "naca4"
name = "main"
digits = "2412"
pitch = 5.0
pitch_axis = 1.0
points_per_side = 129
[[geometry.part]]
shape = "naca4"
name = "flap"
digits = "0012"
chord = 0.3
leading_edge = [0.9, -0.01]
pitch = 30.0
pitch_axis = 0.0
points_per_side = 129
[domain]
lo = [-4.0, -4.0]
hi = [4.0, 4.0]
root_cells = [1, 1]
[freestream]
mach = 0.5
[reference]
length = 1.0
moment_centre = [0.0, 0.0]
)";
    // (GLIBC_TUNABLES, threads): the default heap on 1 and 2 threads, three other layouts on 1.
    const std::vector<std::pair<std::string, std::string>> runs = {
        {"", "1"},
        {"", "2"},
        {"glibc.malloc.mmap_threshold=4096", "1"},
        {"glibc.malloc.top_pad=1048576:glibc.malloc.perturb=85", "1"},
        {"glibc.malloc.arena_max=1:glibc.malloc.tcache_count=0", "1"}};
    auto bytes = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const fs::path touching = write_touching_case(test::scratch_dir("cli_union_heap_touching"));
    for (const fs::path& c : {flap, test::test_data_dir() / "cli/missile_x_tails.toml", touching}) {
        SCOPED_TRACE(c.filename().string());
        std::string first;
        std::size_t k = 0;
        for (const auto& [layout, threads] : runs) {
            std::string mesh = (dir / "m").string();
            mesh += std::to_string(k++);
            mesh += ".cwm";
            std::string args = c.string();
            args += " -q --threads ";
            args += threads;
            args += " -o ";
            args += mesh;
            std::string env = "GLIBC_TUNABLES=";
            env += layout;
            const Outcome r = run_mesher(args, dir, env);
            ASSERT_EQ(r.status, 0) << layout << ": " << r.err;
            const std::string b = bytes(mesh);
            ASSERT_GT(b.size(), 1000u);
            if (first.empty())
                first = b;
            else
                EXPECT_TRUE(b == first)
                    << "heap layout '" << layout << "', " << threads << " threads: another mesh";
        }
    }
}

// Issue 23: two parts (Cart3D files) that touch along an edge, and a third standing on a face
// of the first, mesh with no user intervention (they used to be refused: "the union is not a
// manifold surface ... move them apart or make them overlap"); the log says how the contact
// was handled, the volume identity holds to 1e-12 and every control volume closes.
TEST(CliUnion, PartsTouchingAlongAnEdgeAndOnAFaceMesh) {
    const fs::path dir = test::scratch_dir("cli_union_touching");
    const fs::path c = write_touching_case(dir);
    const fs::path mesh = dir / "m.cwm";
    const Outcome r = run_mesher(c.string() + " -o " + mesh.string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr("shells touch along an edge or at a point"));
    std::smatch match;
    const std::regex balance("relative error (-?[0-9.e+-]+)");
    ASSERT_TRUE(std::regex_search(r.err, match, balance)) << r.err;
    EXPECT_LT(std::abs(std::stod(match[1].str())), 1e-12) << match[0];
    const CartesianMesh<3> m = read_mesh<3>(mesh);
    EXPECT_GT(m.wall_count(), 100u);
    EXPECT_LT(test::worst_closure(m), 1e-12);
}
