// The remap weights on meshes of two steps (a pitched NACA 0012, a moved sphere): the identity
// for identical meshes, weight 1 and exact volume weights away from the moving boundary,
// exactly V^n/V^{n+1} for cells cut at both steps, conservation to round-off with the default
// swept-cell treatment, and the defect of the paper's approximation.
#include "remap/weights/build_operator.hpp"
#include "tests/support/validation_table.hpp"
#include "tests/unit/remap/remap_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cartwheel {
namespace {

test::ValidationTable& table() {
    static test::ValidationTable t("test_remap");
    return t;
}

double worst(const std::vector<double>& d) {
    double w = 0.0;
    for (double x : d) w = std::max(w, std::abs(x));
    return w;
}

template <int Dim> void expect_identity_for_identical_meshes(const test::StepPair<Dim>& p) {
    const RemapBuild b = build_remap_operator(p.from, p.from);
    EXPECT_TRUE(b.op.identity);
    EXPECT_TRUE(b.op.row_start.empty());
    EXPECT_EQ(b.op.nonzeros(), 0u);
    const std::vector<double> q = remap_test_field(p.from);
    std::vector<double> out(q.size());
    apply_remap(b.op, q, Dim + 2, out);
    EXPECT_EQ(out, q);
    EXPECT_EQ(worst(b.summary.field_defect), 0.0);
}

/// Checks the rules row by row; returns the number of rows checked per rule.
template <int Dim> void expect_exact_rules(const test::StepPair<Dim>& p, const RemapBuild& b) {
    const RemapOperator& op = b.op;
    ASSERT_FALSE(op.identity);
    const double c = 1.7;
    const std::vector<double> constant(p.from.cell_count(), c);
    std::vector<double> qhat(p.to.cell_count());
    apply_remap(op, constant, 1, qhat);
    std::size_t exact_rows = 0, cut_both = 0, constant_rows = 0;
    for (std::size_t j = 0; j < p.to.cell_count(); ++j) {
        const std::uint8_t rule = b.row_rule[j];
        if (rule & row_swept_neighbour) continue; // changed by the swept-cell treatment
        const auto first = static_cast<std::size_t>(op.row_start[j]);
        const auto last = static_cast<std::size_t>(op.row_start[j + 1]);
        switch (rule) {
        case row_unchanged: {
            ASSERT_EQ(last - first, 1u) << "row " << j;
            const auto i = static_cast<std::size_t>(op.column[first]);
            EXPECT_EQ(p.from.morton[i], p.to.morton[j]);
            EXPECT_EQ(p.from.level[i], p.to.level[j]);
            EXPECT_EQ(op.weight[first], 1.0) << "row " << j;
            ++exact_rows;
            break;
        }
        case row_refined:
            ASSERT_EQ(last - first, 1u) << "row " << j;
            EXPECT_EQ(op.weight[first], 1.0) << "row " << j;
            EXPECT_LT(p.from.level[static_cast<std::size_t>(op.column[first])], p.to.level[j]);
            ++exact_rows;
            break;
        case row_coarsened: {
            double v = 0.0;
            for (std::size_t k = first; k < last; ++k) {
                const auto i = static_cast<std::size_t>(op.column[k]);
                EXPECT_EQ(op.weight[k], p.from.volume[i] / p.to.volume[j]);
                v += p.from.volume[i];
            }
            EXPECT_NEAR(v, p.to.volume[j], 1e-14 * p.to.volume[j]);
            ++exact_rows;
            break;
        }
        case row_cut_both: {
            ASSERT_EQ(last - first, 1u) << "row " << j;
            const auto i = static_cast<std::size_t>(op.column[first]);
            EXPECT_EQ(p.from.morton[i], p.to.morton[j]);
            EXPECT_NE(p.from.flags[i] & cell_cut, 0);
            EXPECT_NE(p.to.flags[j] & cell_cut, 0);
            // bit for bit: one division
            EXPECT_EQ(op.weight[first], p.from.volume[i] / p.to.volume[j]) << "row " << j;
            ++cut_both;
            break;
        }
        default:
            break;
        }
        if (rule == row_unchanged || rule == row_refined || rule == row_coarsened) {
            EXPECT_NEAR(qhat[j], c, 4e-15 * c) << "row " << j;
            ++constant_rows;
        }
    }
    EXPECT_GT(exact_rows, p.to.cell_count() / 2);
    EXPECT_GT(cut_both, 0u);
    EXPECT_EQ(constant_rows, exact_rows);
}

template <int Dim> void check_pair(const test::StepPair<Dim>& p, bool swept_cells = true) {
    expect_identity_for_identical_meshes(p);

    const RemapBuild b = build_remap_operator(p.from, p.to);
    log_remap_summary(b.summary);
    const RemapSummary& s = b.summary;
    expect_exact_rules(p, b);
    // The motion sweeps some cells and changes the refinement near the body.
    if (swept_cells) {
        EXPECT_GT(s.vanishing + s.rows[row_appearing], 0u);
    }
    EXPECT_EQ(s.stranded, 0u);
    // Every weight positive: a positive density or energy stays positive.
    EXPECT_GT(s.min_weight, 0.0);
    EXPECT_GT(s.min_row_sum, 0.0);

    auto& t = table();
    const std::string name = p.name + " (" + std::to_string(s.from_cells) + " -> " +
                             std::to_string(s.to_cells) + " cells)";
    EXPECT_TRUE(t.record(name, "conservative: worst relative defect, uniform freestream", 0.0,
                         worst(s.uniform_defect), 1e-13));
    EXPECT_TRUE(t.record(name, "conservative: worst relative defect, test field", 0.0,
                         worst(s.field_defect), 1e-13));
    EXPECT_TRUE(
        t.record(name, "conservative: worst column sum - 1", 0.0, s.max_column_defect, 1e-12));
    // Every variable, independently (the check's own test field, then another one).
    std::vector<double> field = remap_test_field(p.from);
    for (double& x : field) x = x * x - 0.3;
    const std::vector<double> other =
        conservation_defect(b.op, p.from.volume, p.to.volume, field, Dim + 2);
    EXPECT_TRUE(t.record(name, "conservative: worst relative defect, signed field", 0.0,
                         worst(other), 1e-13));
    t.record(name, "rows unchanged (weight 1)", 0.0, double(s.rows[row_unchanged]), 1e30);
    t.record(name, "rows volume-weighted exact (refined + coarsened)", 0.0,
             double(s.rows[row_refined] + s.rows[row_coarsened]), 1e30);
    t.record(name, "rows by fluid volume", 0.0, double(s.rows[row_fluid_volume]), 1e30);
    t.record(name, "rows cut at both (V^n/V^n+1)", 0.0, double(s.rows[row_cut_both]), 1e30);
    t.record(name, "vanishing cells", 0.0, double(s.vanishing), 1e30);
    t.record(name, "appearing cells", 0.0, double(s.rows[row_appearing]), 1e30);
    t.record(name, "rows changed by the swept cells", 0.0, double(s.swept_neighbours), 1e30);
    t.record(name, "non-zeros per row", 1.0, double(s.nonzeros) / double(s.to_cells), 1e30);
    t.record(name, "build s", 0.0, s.seconds, 1e30);
    t.record(name, "smallest weight (conservative)", 0.0, s.min_weight, 1e30);
    t.record(name, "largest weight, V^n/V^n+1 of a shrinking cut cell", 0.0, s.max_weight, 1e30);
    t.record(name, "rows with Qhat/Q of a constant outside [0.1, 10]", 0.0,
             double(s.strong_volume_change), 1e30);

    RemapOptions paper;
    paper.swept = SweptCellTreatment::paper;
    const RemapBuild bp = build_remap_operator(p.from, p.to, paper);
    log_remap_summary(bp.summary);
    // Same rows away from swept cells; the defect is reported and is not round-off.
    EXPECT_EQ(bp.summary.rows[row_cut_both] + bp.summary.rows[row_unchanged] > 0, true);
    t.record(name, "paper option: worst relative defect, uniform freestream", 0.0,
             worst(bp.summary.uniform_defect), 1e30);
    t.record(name, "paper option: worst relative defect, test field", 0.0,
             worst(bp.summary.field_defect), 1e30);
    if (bp.summary.vanishing + bp.summary.rows[row_appearing] > 0) {
        EXPECT_GT(worst(bp.summary.uniform_defect), 1e-10);
        EXPECT_GT(worst(bp.summary.field_defect), 1e-10);
    }
}

TEST(RemapWeights, PitchedAirfoil2D) { check_pair(test::naca_pair()); }

TEST(RemapWeights, MovedSphere3D) { check_pair(test::sphere_pair()); }

// The real use: canards turned about their hinge line (thin trailing edges: split cells).
TEST(RemapWeights, Rm1CanardsCoarse3D) { check_pair(test::rm1_pair(), false); }

TEST(RemapWeights, RefusesMeshesOfDifferentDomains) {
    const auto& p = test::naca_pair();
    CartesianMesh<2> other = p.to;
    other.hi[0] += 1.0;
    EXPECT_THROW((void)build_remap_operator(p.from, other), InputError);
}

} // namespace
} // namespace cartwheel
