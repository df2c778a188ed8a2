// The premeshed pipeline run to its end: `make -C cases/rm1-dither-coarse -j2` plans, meshes,
// remaps and solves (cases/pipeline.mk step 5) RM-1 with canards on dither schedule 1, three
// revolutions of 36 steps; then the solver's one-line errors on bad premeshed input, each with
// the restart of the last finished step kept.
#include "tests/cli/pipeline_harness.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/support/validation_table.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace cartwheel;
using namespace cartwheel::test;
using ::testing::HasSubstr;

namespace {

test::ValidationTable& table() {
    static test::ValidationTable rows("test_pipeline_solve");
    return rows;
}

/// Rows of a CSV file as numbers (the header dropped), and its header.
struct Csv {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    std::size_t column(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        EXPECT_NE(it, header.end()) << name;
        return static_cast<std::size_t>(it - header.begin());
    }
};

Csv read_csv(const fs::path& path) {
    Csv csv;
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line)) return csv;
    std::stringstream h(line);
    for (std::string field; std::getline(h, field, ',');) csv.header.push_back(field);
    while (std::getline(in, line)) {
        std::stringstream r(line);
        std::vector<double> row;
        for (std::string field; std::getline(r, field, ',');) row.push_back(std::stod(field));
        csv.rows.push_back(row);
    }
    return csv;
}

std::string solver() { return program("solver").string(); }

} // namespace

TEST(PipelineSolve, CoarseRm1DitherRunsPlanMeshesOperatorsAndSolveToTheEnd) {
    const fs::path dir = copy_case("rm1-dither-coarse", "pipeline_solve_rm1");
    const Shell run = sh(make_in(dir, "-j2"));
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_THAT(run.out, HasSubstr("solve summary"));
    const fs::path solve = dir / "out/solve";

    // forces.csv: one row per step of the three revolutions, with the DESIGN.md columns.
    const Csv forces = read_csv(solve / "forces.csv");
    ASSERT_EQ(forces.rows.size(), 108u);
    for (const char* name :
         {"step", "time", "phi_deg", "delta_deg", "CA", "CN", "CY", "Cl", "Cm", "Cn", "rolling_CN"})
        forces.column(name);
    EXPECT_DOUBLE_EQ(forces.rows.back()[forces.column("phi_deg")], 1080.0);

    // Every remap kept the totals to round-off (the conservative operators, the mixing of
    // extreme states); the steps that changed mesh are those the plan says.
    const Csv steps = read_csv(solve / "steps.csv");
    ASSERT_EQ(steps.rows.size(), 108u);
    double worst = 0.0;
    std::size_t remaps = 0;
    for (const auto& row : steps.rows) {
        worst = std::max(worst, row[steps.column("remap_defect")]);
        remaps += row[steps.column("remap_s")] > 0.0 ? 1 : 0;
    }
    const auto pairs = make_words(dir / "out/steps.mk", "PLAN_PAIR_OPERATOR");
    const auto changes = static_cast<std::size_t>(
        std::count_if(pairs.begin(), pairs.end(), [](const auto& w) { return w != "identity"; }));
    EXPECT_EQ(remaps, 3 * changes);
    EXPECT_TRUE(table().record("rm1-dither-coarse",
                               "largest relative change of a total across a "
                               "remap (3 revolutions)",
                               0.0, worst, 1e-13))
        << worst;

    // averages.csv: the last revolution's means, and whether the run was periodic.
    const Csv averages = read_csv(solve / "averages.csv");
    ASSERT_EQ(averages.rows.size(), 1u);
    EXPECT_EQ(averages.rows[0][averages.column("period_steps")], 36.0);
    EXPECT_EQ(averages.rows[0][averages.column("last_step")], 108.0);
    table().record("rm1-dither-coarse", "largest change of a coefficient, revolution 2 -> 3", 0.0,
                   averages.rows[0][averages.column("largest_change")], 1e9);
    table().record("rm1-dither-coarse", "revolution-averaged CN", 0.0,
                   averages.rows[0][averages.column("CN")], 1e9);

    // The .pvd series: one entry per snapshot (every 12 steps, and the final one), at the
    // physical times of the steps, each file present.
    const std::string pvd = slurp(solve / "solution.pvd");
    const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    std::vector<std::pair<double, std::string>> entries;
    for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry);
         it != std::sregex_iterator(); ++it)
        entries.emplace_back(std::stod((*it)[1]), (*it)[2]);
    ASSERT_EQ(entries.size(), 9u) << pvd; // steps 12, 24, ..., 108 (the final one is step 108)
    const double dt_s = 1.0 / (8.75 * 36.0);
    for (std::size_t k = 0; k < entries.size(); ++k) {
        EXPECT_NEAR(entries[k].first, 12.0 * static_cast<double>(k + 1) * dt_s, 1e-12);
        EXPECT_GT(fs::file_size(solve / entries[k].second), 1000u) << entries[k].second;
    }

    // A rerun has nothing to do.
    EXPECT_THAT(sh(make_in(dir, "")).out, HasSubstr("Nothing to be done"));

    // Bad input, each one line naming the fault, and the finished run's restart kept.
    const fs::path restart = solve / "restart.cwr";
    const auto restart_size = fs::file_size(restart);
    auto solve_again = [&](const std::string& case_file) {
        return sh(fmt::format("cd {} && {} {} --plan out/steps.mk -o out/bad", dir.string(),
                              solver(), case_file));
    };
    // An operator between other meshes: the first operator overwritten by the second.
    const auto operators = make_words(dir / "out/steps.mk", "PLAN_OPERATORS");
    ASSERT_GE(operators.size(), 2u);
    const fs::path first_op = dir / "out/operators" / (operators[0] + ".cwo");
    const fs::path saved = dir / "out/saved.cwo";
    fs::copy_file(first_op, saved);
    fs::copy_file(dir / "out/operators" / (operators[1] + ".cwo"), first_op,
                  fs::copy_options::overwrite_existing);
    Shell wrong = solve_again("case.toml");
    EXPECT_NE(wrong.status, 0);
    EXPECT_THAT(wrong.out, HasSubstr(first_op.filename().string()));
    EXPECT_TRUE(fs::exists(dir / "out/bad/restart.cwr")) << wrong.out;
    // A truncated operator.
    fs::copy_file(saved, first_op, fs::copy_options::overwrite_existing);
    fs::resize_file(first_op, fs::file_size(saved) / 2);
    Shell truncated = solve_again("case.toml");
    EXPECT_NE(truncated.status, 0);
    EXPECT_THAT(truncated.out, HasSubstr(first_op.filename().string()));
    fs::copy_file(saved, first_op, fs::copy_options::overwrite_existing);
    // A missing operator.
    fs::remove(first_op);
    Shell missing = solve_again("case.toml");
    EXPECT_NE(missing.status, 0);
    EXPECT_THAT(missing.out, HasSubstr(first_op.filename().string()));
    fs::copy_file(saved, first_op);
    // A case whose time step is not the plan's.
    std::string text = slurp(dir / "case.toml");
    text = std::regex_replace(text, std::regex("steps_per_revolution = 36"),
                              "steps_per_revolution = 72");
    std::ofstream(dir / "case-72.toml") << text;
    Shell other_step = solve_again("case-72.toml");
    EXPECT_NE(other_step.status, 0);
    EXPECT_THAT(other_step.out, HasSubstr("time step"));
    // The finished run's restart is untouched by all of it.
    EXPECT_EQ(fs::file_size(restart), restart_size);
}
