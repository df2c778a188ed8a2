// The mesher end to end on geometries whose surface union needs the rounding repair
// (mesher/surface/rounding_repair.hpp): issue 23's uncanted "x"-tail missile meshes, its
// volume identity holds to 1e-12 and every control volume closes.
#include "common/mesh/cartesian_mesh.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/unit/mesher/mesh_invariants.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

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

Outcome run_mesher(const std::string& args, const fs::path& dir) {
    const fs::path err = dir / "stderr.txt";
    const std::string command =
        test::program("mesher").string() + " " + args + " >/dev/null 2>" + err.string();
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
