// The premeshed pipeline at full size (label slow): RM-1 with dither schedule 1 at 1 deg of
// roll per step (cases/rm1-dither, the quickstart's resolution, about 1M cells), one
// revolution meshed and remapped by make -j2. Asserted: every mesh and operator whole, every
// operator of the revolution (the wrap-around pair included) conserves every total to
// round-off with the default swept-cell treatment and refuses its meshes swapped, and every
// mesh but the base is stored as a difference. Reported: the pipeline summary (bytes per step,
// build time per operator), the wall time, the largest difference as a share of the base. The
// coarse case (rm1-dither-coarse) runs the same checks in test_pipeline, in CI. About 20
// minutes on 2 cores.
#include "common/mesh/mesh_difference.hpp"
#include "tests/cli/pipeline_harness.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace cartwheel;
using namespace cartwheel::test;

TEST(PipelineRevolution, Rm1Schedule1OneDegreeStepsConserveOverAFullRevolution) {
    const fs::path dir = copy_case("rm1-dither", "pipeline_revolution_rm1");
    const auto t0 = std::chrono::steady_clock::now();
    const Shell r = sh(make_in(dir, "-j2 out/summary.txt"));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(r.status, 0) << r.out;
    const fs::path plan = dir / "out/steps.mk";
    EXPECT_EQ(make_words(plan, "PLAN_STEPS"), std::vector<std::string>{"360"});
    const std::vector<fs::path> meshes = expect_products_whole<3>(dir);

    // Storage: the base whole, every other mesh as its difference from it.
    const fs::path base = plan_mesh(dir, make_words(plan, "PLAN_BASE").at(0));
    double largest = 0.0;
    for (const fs::path& p : meshes) {
        if (p == base) continue;
        EXPECT_TRUE(is_mesh_difference(p)) << p;
        largest = std::max(largest, double(fs::file_size(p)) / double(fs::file_size(base)));
    }

    const PlanConservation c = check_plan_conservation<3>(dir);
    EXPECT_EQ(c.operators, make_words(plan, "PLAN_OPERATORS").size());
    EXPECT_EQ(c.refused_swapped, c.operators);
    EXPECT_LT(c.worst, 1e-12) << "at " << c.worst_operator;

    std::cout << slurp(dir / "out/summary.txt");
    std::cout << fmt::format("make -j2: {:.0f} s; {} meshes, {} operators; largest relative "
                             "defect of a total {:.2e} ({}); largest difference {:.1f}% of the "
                             "base\n",
                             seconds, meshes.size(), c.operators, c.worst, c.worst_operator,
                             100 * largest);
}
