// The premeshed pipeline end to end (cases/pipeline.mk driven by make, build/bin/mesher and
// remap): on a copy of a coarse case under the build folder, a first make builds everything,
// a rerun does nothing, touching the case file rebuilds what depends on it, and a make killed
// (SIGKILL to its process group) mid-run and rerun finishes with every file whole. The remap
// rules run with a stand-in script (make REMAP=...) while remap is not built; the test with
// the real remap is skipped, saying so, while it exits 3.
#include "common/casefile/case.hpp"
#include "common/core/error.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "common/mesh/mesh_difference.hpp"
#include "remap/operator/remap_operator.hpp"
#include "tests/cli/pipeline_harness.hpp"
#include "tests/support/test_paths.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace cartwheel;
using namespace cartwheel::test;
using ::testing::HasSubstr;

namespace {

/// A stand-in for remap (same command line; writes its output atomically, logs figures).
fs::path write_stand_in_remap(const fs::path& dir) {
    const fs::path script = dir / "stand_in_remap.sh";
    std::ofstream(script) << R"(#!/bin/sh
# remap [--threads N] MESH_N MESH_N1 -o OP, for testing the make rules only
set -e
out=""; inputs=""
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) shift 2 ;;
    --paper-swept-cells) shift ;;
    -o) out=$2; shift 2 ;;
    *) [ -f "$1" ] || { echo "stand-in remap: $1: no such mesh" >&2; exit 1; }; inputs="$inputs $1"; shift ;;
  esac
done
tmp="$(dirname "$out")/.$(basename "$out").tmp$$"
sleep 0.05
echo "stand-in operator:$inputs" > "$tmp"
mv "$tmp" "$out"
echo "stand-in remap: 12 non-zeros, 3 swept cells"
)";
    fs::permissions(script, fs::perms::owner_all, fs::perm_options::add);
    return script;
}

fs::file_time_type mtime(const fs::path& p) { return fs::last_write_time(p); }

} // namespace

TEST(Pipeline, CoarseRm1BuildsRerunsRebuildsAndSurvivesAKill) {
    const fs::path dir = copy_case("rm1-dither-coarse", "pipeline_rm1_coarse");
    const std::string remap = "REMAP=" + write_stand_in_remap(dir.parent_path()).string();

    // 1. The first run builds everything and prints its progress and summary.
    const Shell first = sh(make_in(dir, "-j2 out/summary.txt " + remap));
    ASSERT_EQ(first.status, 0) << first.out;
    const std::size_t meshes = make_words(dir / "out/steps.mk", "PLAN_MESHES").size();
    const std::size_t operators = make_words(dir / "out/steps.mk", "PLAN_OPERATORS").size();
    ASSERT_GT(meshes, 2u);
    ASSERT_GT(operators, 2u);
    EXPECT_THAT(first.out, HasSubstr(fmt::format("[{}/{}] meshes", meshes, meshes)));
    EXPECT_THAT(first.out, HasSubstr(fmt::format("[{}/{}] operators", operators, operators)));
    EXPECT_THAT(first.out, HasSubstr(fmt::format("unique meshes       {}", meshes)));
    EXPECT_THAT(first.out, HasSubstr("operator non-zeros  " + std::to_string(12 * operators)));
    EXPECT_THAT(first.out, HasSubstr("bytes per step"));
    EXPECT_THAT(first.out, HasSubstr("swept cells / step"));
    const std::vector<fs::path> files = expect_products_whole<3>(dir);

    // 2. A rerun with nothing changed does nothing.
    EXPECT_EQ(sh(make_in(dir, "-q out/summary.txt " + remap)).status, 0);
    EXPECT_THAT(sh(make_in(dir, "out/summary.txt " + remap)).out, HasSubstr("is up to date"));

    // 3. Touching the case file rebuilds the plan, every mesh and every operator.
    fs::last_write_time(dir / "case.toml", fs::file_time_type::clock::now());
    const auto touched = mtime(dir / "case.toml");
    EXPECT_NE(sh(make_in(dir, "-q out/summary.txt " + remap)).status, 0);
    const Shell again = sh(make_in(dir, "-j2 out/summary.txt " + remap));
    ASSERT_EQ(again.status, 0) << again.out;
    for (const fs::path& p : files) EXPECT_GT(mtime(p), touched) << p;
    for (const std::string& k : make_words(dir / "out/steps.mk", "PLAN_OPERATORS"))
        EXPECT_GT(mtime(dir / "out/operators" / (k + ".cwo")), touched) << k;
    EXPECT_EQ(sh(make_in(dir, "-q out/summary.txt " + remap)).status, 0);

    // 4. Kill make and its children mid-run, then rerun: every file whole, nothing left to do.
    fs::last_write_time(dir / "case.toml", fs::file_time_type::clock::now());
    const auto restarted = mtime(dir / "case.toml");
    const pid_t group = start_group(make_in(dir, "-j2 out/summary.txt " + remap));
    std::size_t rebuilt = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
        rebuilt = 0;
        for (const fs::path& p : files) {
            std::error_code ec;
            const auto t = fs::last_write_time(p, ec);
            rebuilt += (!ec && t > restarted) ? 1 : 0;
        }
        if (rebuilt >= 1) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(::kill(-group, SIGKILL), 0);
    int status = 0;
    ::waitpid(group, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status)) << "make finished before it was killed";
    EXPECT_GE(rebuilt, 1u);
    EXPECT_LT(rebuilt, files.size()) << "the kill came after the last mesh";
    // What the killed run left: the meshes are old or new, never partial.
    for (const fs::path& p : files)
        if (fs::exists(p)) {
            EXPECT_NO_THROW(read_step_mesh<3>(p)) << p;
        }
    const Shell rerun = sh(make_in(dir, "-j2 out/summary.txt " + remap));
    ASSERT_EQ(rerun.status, 0) << rerun.out;
    expect_products_whole<3>(dir);
    for (const fs::path& p : files) EXPECT_GT(mtime(p), restarted) << p;
    EXPECT_EQ(sh(make_in(dir, "-q out/summary.txt " + remap)).status, 0);
}

TEST(Pipeline, ThreadsTimesJobsStayWithinTheCores) {
    const fs::path dir = copy_case("rm1-dither-coarse", "pipeline_threads");
    ASSERT_EQ(sh(make_in(dir, "plan")).status, 0);
    // The --threads of the mesher commands `make -n meshes ARGS` would run: those of the meshes
    // stored as differences (--base), which run side by side, and that of the base, which
    // runs alone; each must be one value.
    struct Threads {
        std::string differences, base;
    };
    const auto threads_of = [&](const std::string& args) {
        const Shell r = sh(make_in(dir, "-n meshes " + args));
        EXPECT_EQ(r.status, 0) << r.out;
        std::set<std::string> differences, base;
        std::istringstream lines(r.out);
        for (std::string line; std::getline(lines, line);) {
            const std::size_t at = line.find("--threads ");
            if (at == std::string::npos) continue;
            const std::string t = line.substr(at + 10, line.find(' ', at + 10) - at - 10);
            (line.find("--base") != std::string::npos ? differences : base).insert(t);
        }
        EXPECT_LE(differences.size(), 1u) << r.out;
        EXPECT_EQ(base.size(), 1u) << r.out;
        Threads t;
        if (!differences.empty()) t.differences = *differences.begin();
        if (!base.empty()) t.base = *base.begin();
        return t;
    };
    // Side by side, jobs x threads stays within the cores.
    EXPECT_EQ(threads_of("CORES=8").differences, "8");
    EXPECT_EQ(threads_of("-j1 CORES=8").differences, "8");
    EXPECT_EQ(threads_of("-j2 CORES=8").differences, "4");
    EXPECT_EQ(threads_of("-j3 CORES=8").differences, "2");
    EXPECT_EQ(threads_of("-j2 CORES=2").differences, "1");
    EXPECT_EQ(threads_of("-j4 CORES=2").differences, "1");
    EXPECT_EQ(threads_of("-j CORES=8").differences, "1");
    EXPECT_EQ(threads_of("-j2 CORES=8 THREADS=3").differences, "3");
    // The base, built before anything else can start, has every core (or THREADS).
    EXPECT_EQ(threads_of("-j2 CORES=8").base, "8");
    EXPECT_EQ(threads_of("-j CORES=8").base, "8");
    EXPECT_EQ(threads_of("-j2 CORES=8 THREADS=3").base, "3");
    // Stored whole, every mesh is independent of the base: all run side by side.
    EXPECT_EQ(threads_of("-j2 CORES=8 DIFFERENCES=no").base, "4");
}

TEST(Pipeline, Schedule1PlanCountsTheDistinctDeflections) {
    // The full-size case: 1 deg of roll per step, one revolution planned.
    const fs::path dir = test::scratch_dir("pipeline_schedule1");
    const fs::path file = source_dir() / "cases/rm1-dither/case.toml";
    const Shell r = sh(test::program("mesher").string() + " -q plan " + file.string() + " -o " +
                       (dir / "steps.mk").string());
    ASSERT_EQ(r.status, 0) << r.out;
    // Independently, from the motion library: the distinct delta(t_n) over one revolution,
    // values within position_tolerance_deg (1e-9 deg) of the previous one counted once.
    const Case c = load_case(file);
    std::vector<double> deflections;
    for (int n = 0; n < 360; ++n)
        deflections.push_back(c.motion.canards->motion.deflection_deg(n * *c.time.dt_s));
    std::sort(deflections.begin(), deflections.end());
    std::vector<double> distinct{deflections.front()};
    for (double d : deflections)
        if (d - distinct.back() > 1e-9) distinct.push_back(d);
    EXPECT_EQ(distinct.size(), 22u);
    EXPECT_EQ(make_words(dir / "steps.mk", "PLAN_STEPS"), std::vector<std::string>{"360"});
    EXPECT_EQ(make_words(dir / "steps.mk", "PLAN_PERIODIC"), std::vector<std::string>{"yes"});
    EXPECT_EQ(make_words(dir / "steps.mk", "PLAN_UNIQUE_MESHES"),
              std::vector<std::string>{std::to_string(distinct.size())});
    EXPECT_EQ(make_words(dir / "steps.mk", "PLAN_STEP_MESH").size(), 360u);
    EXPECT_EQ(make_words(dir / "steps.mk", "PLAN_PAIR_OPERATOR").size(), 360u); // wrap included
    EXPECT_THAT(slurp(dir / "plan.txt"),
                HasSubstr(fmt::format("unique meshes  {}\n", distinct.size())));
}

TEST(Pipeline, AgardCt5MeshesAndRemapsOnePeriod) {
    const fs::path dir = copy_case("agard-ct5", "pipeline_agard_ct5");
    const Shell r = sh(make_in(dir, "-j2 out/summary.txt"));
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(make_words(dir / "out/steps.mk", "PLAN_STEPS"), std::vector<std::string>{"72"});
    EXPECT_EQ(make_words(dir / "out/steps.mk", "PLAN_PERIODIC"), std::vector<std::string>{"yes"});
    const std::vector<fs::path> meshes = expect_products_whole<2>(dir);
    EXPECT_EQ(meshes.size(), 37u); // the up and down strokes share their angles' meshes
    // The airfoil moves through the fixed mesh: the quarter-period mesh differs from step 0's.
    // (stored whole or as differences from the base, DIFFERENCES: read either way)
    const CartesianMesh<2> a = read_step_mesh<2>(meshes.front()).mesh;
    const CartesianMesh<2> b = read_step_mesh<2>(dir / "out/meshes/step_0018.cwm").mesh;
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_NE(a.volume, b.volume);
    EXPECT_EQ(b.step, 18);
    // The same checks as RM-1's: every operator of the period (the wrap-around one included)
    // conserves every total to round-off and refuses the meshes swapped.
    const PlanConservation c = check_plan_conservation<2>(dir);
    EXPECT_EQ(c.operators, make_words(dir / "out/steps.mk", "PLAN_OPERATORS").size());
    EXPECT_GE(c.operators, 36u);
    EXPECT_EQ(c.refused_swapped, c.operators);
    EXPECT_LT(c.worst, 1e-12) << "at " << c.worst_operator;

    // With the method paper's swept-cell approximation the operators are rebuilt (only they)
    // and the summary reports their conservation defect, which is not round-off.
    const auto mesh_time = mtime(meshes.front());
    const Shell paper = sh(make_in(dir, "-j2 out/summary.txt SWEPT=paper"));
    ASSERT_EQ(paper.status, 0) << paper.out;
    EXPECT_EQ(mtime(meshes.front()), mesh_time);
    EXPECT_THAT(paper.out, HasSubstr("(paper swept cells)"));
    const PlanConservation p = check_plan_conservation<2>(dir);
    EXPECT_GT(p.worst, 1e-12) << "the paper's approximation conserved to round-off";
    EXPECT_LT(p.worst, 1e-3);
    std::cout << "AGARD CT5, " << c.operators << " operators: largest relative defect of a total "
              << c.worst << " (conservative), " << p.worst << " at " << p.worst_operator
              << " (paper)\n";
}

TEST(Pipeline, CoarseRm1StoresStepsAsDifferencesFromTheBase) {
    const fs::path dir = copy_case("rm1-dither-coarse", "pipeline_differences");
    const Shell r = sh(make_in(dir, "-j2 meshes DIFFERENCES=yes"));
    ASSERT_EQ(r.status, 0) << r.out;
    const std::string base = make_words(dir / "out/steps.mk", "PLAN_BASE").at(0);
    const fs::path base_file = dir / "out/meshes" / (base + ".cwm");
    EXPECT_FALSE(is_mesh_difference(base_file));
    std::size_t differences = 0;
    for (const fs::path& p : expect_products_whole<3>(dir, false)) {
        if (p == base_file) continue;
        EXPECT_TRUE(is_mesh_difference(p)) << p;
        EXPECT_LT(fs::file_size(p), fs::file_size(base_file) / 2) << p;
        ++differences;
    }
    EXPECT_GT(differences, 2u);
    // A difference holds the very mesh the mesher writes whole: same content id.
    const std::string other = make_words(dir / "out/steps.mk", "PLAN_MESHES").at(1);
    const std::string step = make_words(dir / "out/steps.mk", "PLAN_MESH_STEP." + other).at(0);
    const Shell whole =
        sh(test::program("mesher").string() + " -q --threads 2 " + (dir / "case.toml").string() +
           " --step " + step + " -o " + (dir / "whole.cwm").string());
    ASSERT_EQ(whole.status, 0) << whole.out;
    EXPECT_EQ(read_step_mesh_content_id(dir / "out/meshes" / (other + ".cwm")),
              read_step_mesh_content_id(dir / "whole.cwm"));
}

TEST(Pipeline, RealRemapBuildsEveryOperator) {
    const fs::path dir = copy_case("rm1-dither-coarse", "pipeline_real_remap");
    ASSERT_EQ(sh(make_in(dir, "plan")).status, 0);
    // Probe remap on the first operator's two meshes (built alone) before the whole pipeline.
    const std::string op = make_words(dir / "out/steps.mk", "PLAN_OPERATORS").at(0);
    const fs::path from =
        dir / "out/meshes" /
        (make_words(dir / "out/steps.mk", "PLAN_OPERATOR_FROM." + op).at(0) + ".cwm");
    const fs::path to = dir / "out/meshes" /
                        (make_words(dir / "out/steps.mk", "PLAN_OPERATOR_TO." + op).at(0) + ".cwm");
    ASSERT_EQ(sh(make_in(dir, "-j2 " + fs::relative(from, dir).string() + " " +
                                  fs::relative(to, dir).string()))
                  .status,
              0);
    const Shell probe = sh(test::program("remap").string() + " -q " + from.string() + " " +
                           to.string() + " -o " + (dir / "probe.cwo").string());
    if (probe.status == 3)
        GTEST_SKIP() << "remap is not built yet (it exits 3: " << probe.out << ")";
    ASSERT_EQ(probe.status, 0) << probe.out;
    const Shell all = sh(make_in(dir, "-j2 out/summary.txt"));
    ASSERT_EQ(all.status, 0) << all.out;
    expect_products_whole<3>(dir);
    EXPECT_EQ(sh(make_in(dir, "-q out/summary.txt")).status, 0);

    // Every operator of the revolution, the wrap-around pair included, keeps the totals of a
    // non-uniform state to round-off (default, conservative swept-cell treatment), and is
    // refused for the meshes the other way round.
    const PlanConservation c = check_plan_conservation<3>(dir);
    EXPECT_GT(c.operators, 2u);
    EXPECT_EQ(c.refused_swapped, c.operators);
    EXPECT_LT(c.worst, 1e-12) << "largest relative defect of a total over " << c.operators
                              << " operators, at " << c.worst_operator;
    // The summary reports the same from remap's own logs, and the build time per operator.
    const std::string summary = slurp(dir / "out/summary.txt");
    EXPECT_THAT(summary, HasSubstr("operator build      mean"));
    EXPECT_THAT(summary, HasSubstr(fmt::format("over {} operators (conservative swept cells)",
                                               c.operators)));
    EXPECT_THAT(summary, HasSubstr("differences         "));
}
