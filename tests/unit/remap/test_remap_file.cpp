// The operator file: round trip, refusal for swapped or other meshes (one-line InputError),
// truncated and foreign files; the identity stored without a matrix; and the `remap`
// executable end to end.
#include "common/io/container.hpp"
#include "remap/operator/remap_operator.hpp"
#include "remap/weights/build_operator.hpp"
#include "tests/support/input_error.hpp"
#include "tests/unit/remap/remap_cases.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <sys/wait.h>

namespace cartwheel {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct WrittenPair {
    fs::path dir, from, to;
    std::uint64_t from_id = 0, to_id = 0;
};

WrittenPair write_pair(const std::string& name) {
    const auto& p = test::naca_pair();
    WrittenPair w;
    w.dir = test::scratch_dir(name);
    w.from = w.dir / "a.cwm";
    w.to = w.dir / "b.cwm";
    w.from_id = write_mesh(w.from, p.from);
    w.to_id = write_mesh(w.to, p.to);
    return w;
}

TEST(RemapFile, RoundTripAndRefusals) {
    const WrittenPair w = write_pair("remap_file");
    RemapOperator op = build_remap_operator(test::naca_pair().from, test::naca_pair().to).op;
    op.from_id = w.from_id;
    op.to_id = w.to_id;
    const fs::path file = w.dir / "op.cwo";
    write_remap_operator(file, op);

    const RemapOperator back = read_remap_operator(file, w.from_id, w.to_id);
    EXPECT_FALSE(back.identity);
    EXPECT_EQ(back.dimension, 2);
    EXPECT_EQ(back.from_cells, op.from_cells);
    EXPECT_EQ(back.to_cells, op.to_cells);
    EXPECT_EQ(back.row_start, op.row_start);
    EXPECT_EQ(back.column, op.column);
    EXPECT_EQ(back.weight, op.weight);
    EXPECT_EQ(back.swept, SweptCellTreatment::conservative);

    const std::string swapped =
        test::input_error_of([&] { (void)read_remap_operator(file, w.to_id, w.from_id); });
    EXPECT_THAT(swapped, HasSubstr("other way round"));
    EXPECT_THAT(swapped, HasSubstr(file.string()));
    const std::string other =
        test::input_error_of([&] { (void)read_remap_operator(file, w.from_id, w.from_id); });
    EXPECT_THAT(other, HasSubstr("other meshes"));

    // A mesh is no operator; a truncated operator is refused.
    const std::string kind =
        test::input_error_of([&] { (void)read_remap_operator(w.from, w.from_id, w.to_id); });
    EXPECT_FALSE(kind.empty());
    const fs::path cut = w.dir / "cut.cwo";
    fs::copy_file(file, cut);
    fs::resize_file(cut, fs::file_size(cut) - 100);
    const std::string truncated =
        test::input_error_of([&] { (void)read_remap_operator(cut, w.from_id, w.to_id); });
    EXPECT_THAT(truncated, HasSubstr("truncated"));

    // The per-cell state form (the solver's Conserved<2>) gives the flat form's values.
    const std::vector<double> flat = remap_test_field(test::naca_pair().from);
    std::vector<Eigen::Matrix<double, 4, 1>> states(op.from_cells);
    for (std::size_t i = 0; i < states.size(); ++i)
        for (int v = 0; v < 4; ++v) states[i][v] = flat[i * 4 + static_cast<std::size_t>(v)];
    std::vector<double> flat_out(op.to_cells * 4);
    apply_remap(op, flat, 4, flat_out);
    const auto state_out = apply_remap(back, states);
    ASSERT_EQ(state_out.size(), op.to_cells);
    for (std::size_t j = 0; j < state_out.size(); ++j)
        for (int v = 0; v < 4; ++v)
            EXPECT_EQ(state_out[j][v], flat_out[j * 4 + static_cast<std::size_t>(v)]);

    // apply_remap() checks sizes.
    std::vector<double> q(op.from_cells * 4 + 1), out(op.to_cells * 4);
    EXPECT_THROW(apply_remap(op, q, 4, out), std::invalid_argument);
}

TEST(RemapFile, UnitRowsAreStoredAsRuns) {
    // Rows 0-2 unit weights on consecutive columns (one run), row 3 a unit weight after a
    // column jump (a second run), row 4 one entry of weight 0.5, row 5 empty, row 6 two
    // entries, rows 7-8 unit weights continuing row 3's columns but not its rows (a third run).
    RemapOperator op;
    op.dimension = 2;
    op.from_cells = 20;
    op.to_cells = 9;
    op.row_start = {0, 1, 2, 3, 4, 5, 5, 7, 8, 9};
    op.column = {4, 5, 6, 10, 11, 2, 3, 12, 13};
    op.weight = {1, 1, 1, 1, 0.5, 0.25, 0.75, 1, 1};
    const fs::path dir = test::scratch_dir("remap_runs");
    write_remap_operator(dir / "op.cwo", op);
    const RemapOperator back = read_remap_operator(dir / "op.cwo", 0, 0);
    EXPECT_EQ(back.row_start, op.row_start);
    EXPECT_EQ(back.column, op.column);
    EXPECT_EQ(back.weight, op.weight);
    const ContainerReader r(dir / "op.cwo", ContainerKind::remap_operator);
    EXPECT_EQ(r.array<std::int64_t>("unit.runs"),
              (std::vector<std::int64_t>{0, 4, 3, 3, 10, 1, 7, 12, 2}));
    EXPECT_EQ(r.array<std::int32_t>("rest.row"), (std::vector<std::int32_t>{4, 5, 6}));
    EXPECT_EQ(r.array<std::uint32_t>("rest.count"), (std::vector<std::uint32_t>{1, 0, 2}));

    // A real pair: the runs make the file several times smaller than the CSR arrays.
    const auto& p = test::naca_pair();
    const RemapOperator naca = build_remap_operator(p.from, p.to).op;
    write_remap_operator(dir / "naca.cwo", naca);
    const std::size_t csr_bytes =
        naca.row_start.size() * 8 + naca.column.size() * 4 + naca.weight.size() * 8;
    EXPECT_LT(fs::file_size(dir / "naca.cwo"), csr_bytes / 2)
        << "stored " << fs::file_size(dir / "naca.cwo") << " bytes, CSR " << csr_bytes;
    EXPECT_EQ(read_remap_operator(dir / "naca.cwo", 0, 0).weight, naca.weight);
}

TEST(RemapFile, IdentityStoresNoMatrix) {
    const WrittenPair w = write_pair("remap_identity");
    RemapOperator op = build_remap_operator(test::naca_pair().from, test::naca_pair().from).op;
    ASSERT_TRUE(op.identity);
    op.from_id = op.to_id = w.from_id;
    const fs::path file = w.dir / "id.cwo";
    write_remap_operator(file, op);
    const ContainerReader r(file, ContainerKind::remap_operator);
    EXPECT_EQ(r.metadata("identity"), "yes");
    EXPECT_FALSE(r.has("unit.runs"));
    EXPECT_FALSE(r.has("rest.weight"));
    const RemapOperator back = read_remap_operator(file, w.from_id, w.from_id);
    EXPECT_TRUE(back.identity);
    EXPECT_EQ(back.to_cells, test::naca_pair().from.cell_count());
}

struct Outcome {
    int status = -1;
    std::string err;
};

Outcome run_remap_program(const std::string& args, const fs::path& dir) {
    const fs::path err = dir / "stderr.txt";
    const std::string command = test::program("remap").string() + " " + args + " >" +
                                (dir / "stdout.txt").string() + " 2>" + err.string();
    const int raw = std::system(command.c_str());
    Outcome r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(err);
    std::stringstream s;
    s << in.rdbuf();
    r.err = s.str();
    return r;
}

TEST(RemapCli, WritesTheOperatorFile) {
    const WrittenPair w = write_pair("remap_cli");
    const fs::path op = w.dir / "op.cwo";
    const Outcome ok = run_remap_program(
        w.from.string() + " " + w.to.string() + " -o " + op.string() + " --threads 1", w.dir);
    ASSERT_EQ(ok.status, 0) << ok.err;
    const RemapOperator back = read_remap_operator(op, w.from_id, w.to_id);
    EXPECT_FALSE(back.identity);
    EXPECT_EQ(back.to_cells, test::naca_pair().to.cell_count());

    const fs::path paper = w.dir / "paper.cwo";
    const Outcome p = run_remap_program(w.from.string() + " " + w.to.string() + " -o " +
                                            paper.string() + " --paper-swept-cells",
                                        w.dir);
    ASSERT_EQ(p.status, 0) << p.err;
    EXPECT_EQ(read_remap_operator(paper, w.from_id, w.to_id).swept, SweptCellTreatment::paper);

    const fs::path same = w.dir / "same.cwo";
    ASSERT_EQ(
        run_remap_program(w.from.string() + " " + w.from.string() + " -o " + same.string(), w.dir)
            .status,
        0);
    EXPECT_TRUE(read_remap_operator(same, w.from_id, w.from_id).identity);

    // Meshes of different domains: one line, status 1, no file.
    CartesianMesh<2> moved = test::naca_pair().to;
    moved.hi[1] += 1.0;
    write_mesh(w.dir / "c.cwm", moved);
    const fs::path refused = w.dir / "refused.cwo";
    const Outcome bad = run_remap_program(
        w.from.string() + " " + (w.dir / "c.cwm").string() + " -o " + refused.string(), w.dir);
    EXPECT_EQ(bad.status, 1) << bad.err;
    EXPECT_THAT(bad.err, HasSubstr("remap: error: "));
    EXPECT_THAT(bad.err, HasSubstr("different domains"));
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
    EXPECT_FALSE(fs::exists(refused));
}

} // namespace
} // namespace cartwheel
