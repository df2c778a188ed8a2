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

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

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

// `make solve` stopped mid-run and run again goes on from the last restart to the forces of
// the uninterrupted run, bitwise (same threads): once stopped by SIGTERM (the solver ends the
// step under way and writes its restart and tables), once killed outright (SIGKILL, a crash:
// the last `restart_every` restart is all there is). AGARD CT5 with the airfoil pitching
// through the fixed mesh, one cycle of 72 premeshed steps, a restart every 8 steps.
TEST(PipelineSolve, AgardCt5SolveStoppedOrKilledResumesToTheUninterruptedForces) {
    const fs::path dir = copy_case("agard-ct5", "pipeline_solve_resume");
    std::string text = slurp(dir / "case.toml");
    const std::string cycles =
        std::regex_replace(text, std::regex("\noscillations = 3 "), "\noscillations = 1 ");
    ASSERT_NE(cycles, text) << "no 'oscillations = 3' in cases/agard-ct5/case.toml";
    ASSERT_EQ(text.substr(text.rfind('[')).rfind("[output]", 0), 0u)
        << "[output] is not the case file's last table";
    std::ofstream(dir / "case.toml") << cycles << "restart_every = 8\n";
    const fs::path solve = dir / "out/solve";

    // The uninterrupted run, and its tables.
    const Shell whole = sh(make_in(dir, "-j2"));
    ASSERT_EQ(whole.status, 0) << whole.out;
    const std::string forces = slurp(solve / "forces.csv");
    const std::string history = slurp(solve / "history.csv");
    const Csv steps = read_csv(solve / "steps.csv");
    ASSERT_EQ(read_csv(solve / "forces.csv").rows.size(), 72u);

    // rows_of(file): the data rows a table holds (0 if it is not there yet).
    auto rows_of = [](const fs::path& p) {
        std::ifstream in(p);
        std::size_t n = 0;
        for (std::string line; std::getline(in, line);) ++n;
        return n > 0 ? n - 1 : 0;
    };
    // stop_after(signal, rows): starts `make solve`, waits until steps.csv (flushed with every
    // restart) holds at least `rows` steps, sends `signal` to make and its children, and waits
    // for all of them to end. Fails if the run ended first.
    auto stop_after = [&](int signal, std::size_t rows) {
        const pid_t group = start_group(make_in(dir, "solve"));
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
        while (rows_of(solve / "steps.csv") < rows && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        EXPECT_EQ(::kill(-group, signal), 0);
        EXPECT_TRUE(wait_until_group_gone(group, 120));
        EXPECT_FALSE(fs::exists(dir / "out/solve.txt")) << "the solve ended before the signal";
    };

    // 1. SIGTERM after the first restart: the step under way ends and its restart is written.
    fs::remove_all(solve);
    fs::remove(dir / "out/solve.txt");
    stop_after(SIGTERM, 8);
    ASSERT_TRUE(fs::exists(solve / "restart.cwr"));
    const std::size_t stopped_at = rows_of(solve / "forces.csv");
    EXPECT_GE(stopped_at, 8u);
    EXPECT_LT(stopped_at, 72u);
    EXPECT_THAT(slurp(dir / "out/logs/solve.log"), HasSubstr("stop requested after step"));

    // 2. Resumed, then killed outright once it has written a later restart.
    const std::size_t next_restart = (stopped_at / 8 + 2) * 8;
    ASSERT_LT(next_restart, 72u);
    stop_after(SIGKILL, next_restart);
    const std::size_t killed_with = rows_of(solve / "forces.csv");
    EXPECT_GE(killed_with, next_restart); // the tables on disk, as flushed with that restart

    // 3. The rerun resumes from that restart and finishes the cycle.
    const Shell rest = sh(make_in(dir, "solve"));
    ASSERT_EQ(rest.status, 0) << rest.out;
    EXPECT_THAT(rest.out, HasSubstr("solve: resuming from"));
    EXPECT_EQ(slurp(solve / "forces.csv"), forces);
    EXPECT_EQ(slurp(solve / "history.csv"), history);
    // steps.csv: the same but for the wall-time columns.
    const Csv resumed = read_csv(solve / "steps.csv");
    ASSERT_EQ(resumed.header, steps.header);
    ASSERT_EQ(resumed.rows.size(), steps.rows.size());
    for (std::size_t r = 0; r < steps.rows.size(); ++r) {
        for (std::size_t k = 0; k < steps.header.size(); ++k) {
            if (steps.header[k] == "wall_s" || steps.header[k] == "remap_s") continue;
            EXPECT_EQ(resumed.rows[r][k], steps.rows[r][k])
                << "step " << r + 1 << ", " << steps.header[k];
        }
    }
    std::cout << "AGARD CT5 relative, 72 steps: stopped by SIGTERM after step " << stopped_at
              << ", killed after step " << killed_with << ", resumed to the same forces.csv\n";
}
