// Cell keys: Morton interleaving against a bit-by-bit reference, code/decode round trips,
// parent/child relations, curve order, neighbours at the boundary, the bit budget.
#include "common/mesh/cell_key.hpp"
#include "common/mesh/grid.hpp"
#include "tests/support/input_error.hpp"

#include <algorithm>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace cartwheel;
using cartwheel::test::input_error_of;
using ::testing::HasSubstr;

namespace {

template <int Dim> std::uint64_t slow_interleave(const std::array<std::uint32_t, Dim>& x) {
    std::uint64_t code = 0;
    for (int k = 0; k < morton_bits_per_axis<Dim>; ++k)
        for (int a = 0; a < Dim; ++a)
            code |= static_cast<std::uint64_t>((x[static_cast<std::size_t>(a)] >> k) & 1u)
                    << (Dim * k + a);
    return code;
}

template <int Dim> void check_interleave() {
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 20000; ++trial) {
        std::array<std::uint32_t, Dim> x{};
        for (auto& c : x)
            c = static_cast<std::uint32_t>(rng() &
                                           ((std::uint64_t{1} << morton_bits_per_axis<Dim>)-1));
        const std::uint64_t code = morton_interleave<Dim>(x);
        ASSERT_EQ(code, slow_interleave<Dim>(x));
        ASSERT_EQ(morton_deinterleave<Dim>(code), x);
    }
}

/// Random valid keys of a key space.
template <int Dim> CellKey<Dim> random_key(const KeySpace<Dim>& keys, std::mt19937_64& rng) {
    CellKey<Dim> k;
    k.level = static_cast<int>(rng() % static_cast<std::uint64_t>(keys.max_level() + 1));
    for (int a = 0; a < Dim; ++a)
        k.coords[static_cast<std::size_t>(a)] =
            static_cast<std::uint32_t>(rng() % keys.cells_along(a, k.level));
    return k;
}

template <int Dim> void check_keys(const std::array<int, Dim>& roots) {
    const KeySpace<Dim> keys(roots);
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 20000; ++trial) {
        const CellKey<Dim> k = random_key(keys, rng);
        ASSERT_TRUE(keys.valid(k));
        const std::uint64_t code = keys.code(k);
        ASSERT_EQ(keys.decode(code, k.level), k);
        ASSERT_EQ(code & keys.span_mask(k.level), 0u);
        if (k.level < keys.max_level()) {
            for (int c = 0; c < (1 << Dim); ++c) {
                const CellKey<Dim> child = k.child(c);
                ASSERT_EQ(child.parent(), k);
                ASSERT_EQ(child.child_index(), c);
                ASSERT_TRUE(k.contains(child));
                ASSERT_FALSE(child.contains(k));
                // Children occupy consecutive quarters (eighths) of the parent's code span.
                ASSERT_EQ(keys.code(child),
                          code + static_cast<std::uint64_t>(c) * (keys.span_mask(child.level) + 1));
            }
        }
        if (k.level > 0) {
            ASSERT_EQ(k.ancestor(0), k.ancestor(k.level - 1).ancestor(0));
        }
    }
}

} // namespace

TEST(CellKey, InterleaveMatchesBitByBitReference) {
    check_interleave<2>();
    check_interleave<3>();
}

TEST(CellKey, CodeDecodeParentChildRoundTrips) {
    check_keys<2>({3, 5});
    check_keys<3>({2, 1, 1});
    check_keys<3>({7, 3, 4});
    check_keys<2>({1, 1}); // 32 bits per axis: shifts of 32 on level 0
}

TEST(CellKey, SortingByCodeAndLevelIsDepthFirstOrder) {
    // Depth-first enumeration of a full 3-level tree below 2 x 1 x 1 root cells: the order of
    // the sort must be exactly the pre-order walk (parent, then children 0..7 recursively).
    const KeySpace<3> keys({2, 1, 1});
    std::vector<CellKey<3>> preorder;
    auto walk = [&](auto&& self, const CellKey<3>& k) -> void {
        preorder.push_back(k);
        if (k.level < 3)
            for (int c = 0; c < 8; ++c) self(self, k.child(c));
    };
    walk(walk, CellKey<3>{{0, 0, 0}, 0});
    walk(walk, CellKey<3>{{1, 0, 0}, 0});
    std::vector<CellKey<3>> sorted = preorder;
    std::mt19937_64 rng(3);
    std::shuffle(sorted.begin(), sorted.end(), rng);
    std::sort(sorted.begin(), sorted.end(), [&](const auto& a, const auto& b) {
        return std::pair(keys.code(a), a.level) < std::pair(keys.code(b), b.level);
    });
    EXPECT_EQ(sorted, preorder);
}

TEST(CellKey, NeighboursStopAtTheDomainBoundary) {
    const KeySpace<3> keys({3, 1, 2});
    const CellKey<3> corner{{0, 0, 0}, 1};
    EXPECT_FALSE(keys.face_neighbour(corner, 0));
    EXPECT_FALSE(keys.face_neighbour(corner, 2));
    ASSERT_TRUE(keys.face_neighbour(corner, 1));
    EXPECT_EQ(*keys.face_neighbour(corner, 1), (CellKey<3>{{1, 0, 0}, 1}));
    const CellKey<3> top{{5, 1, 3}, 1};
    ASSERT_TRUE(keys.valid(top));
    EXPECT_FALSE(keys.face_neighbour(top, 1)); // x = 6 = 3 * 2^1 is outside
    EXPECT_FALSE(keys.face_neighbour(top, 3));
    EXPECT_FALSE(keys.face_neighbour(top, 5));
    EXPECT_FALSE(keys.valid(CellKey<3>{{6, 0, 0}, 1}));
    EXPECT_FALSE(keys.offset_neighbour(top, {1, 0, 0}));
    EXPECT_TRUE(keys.offset_neighbour(top, {-1, -1, -1}));
}

TEST(CellKey, BitBudgetIsAnInputErrorNamingTheDomain) {
    const KeySpace<3> one({1, 1, 1});
    EXPECT_EQ(one.max_level(), 21);
    EXPECT_NO_THROW(one.check_level(21, "x"));
    const KeySpace<3> two({2, 1, 1});
    EXPECT_EQ(two.max_level(), 20);
    const std::string message = input_error_of([&] { two.check_level(21, "refine[0]"); });
    EXPECT_THAT(message, HasSubstr("domain: root_cells [2, 1, 1]"));
    EXPECT_THAT(message, HasSubstr("refine[0] asks for level 21"));
    EXPECT_EQ(KeySpace<3>({4096, 1, 1}).max_level(), 9);
    EXPECT_EQ(KeySpace<2>({4096, 3}).max_level(), 20);
}

TEST(Grid, BoxesShareLinesAcrossLevelsAndPointsFindTheirCell) {
    const Grid<3> grid(Vec3(-0.3, 0.1, -7.0), Vec3(1.9, 0.7, 3.3), {3, 1, 2});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 5000; ++trial) {
        const int level = static_cast<int>(rng() % 12);
        Vec3 p;
        for (int a = 0; a < 3; ++a) p[a] = grid.lo()[a] + u(rng) * (grid.hi()[a] - grid.lo()[a]);
        const auto key = grid.key_at(p, level);
        ASSERT_TRUE(key);
        const Box<3> box = grid.cell_box(*key);
        for (int a = 0; a < 3; ++a) {
            ASSERT_LE(box.lo[a], p[a]);
            ASSERT_LT(p[a], box.hi[a]);
        }
        if (level > 0) {
            const Box<3> parent = grid.cell_box(key->parent());
            const Box<3> child = grid.cell_box(key->parent().child(0));
            EXPECT_EQ(parent.lo, child.lo); // bit for bit
        }
    }
    // Corners: the root box's upper corner belongs to the last cell; outside is nothing.
    const auto last = grid.key_at(grid.hi(), 4);
    ASSERT_TRUE(last);
    EXPECT_EQ(grid.cell_box(*last).hi, grid.hi());
    EXPECT_FALSE(grid.key_at(Vec3(2.0, 0.5, 0.0), 0));
    // A grid line is the same at every level.
    EXPECT_EQ(grid.grid_line(0, 3, 2), grid.grid_line(0, 12, 4));
}
