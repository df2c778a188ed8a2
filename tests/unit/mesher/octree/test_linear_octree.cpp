// The linear octree: lookups, face neighbours against brute-force adjacency (balanced and
// unbalanced random trees), symmetry, and 2:1 balance of random trees.
#include "mesher/octree/balance.hpp"
#include "mesher/octree/linear_octree.hpp"
#include "octree_test_support.hpp"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

using namespace cartwheel;
using cartwheel::test::int_box;
using cartwheel::test::IntBox;
using cartwheel::test::shared_face;

namespace {

/// A random complete tree: each cell splits with a probability falling with its level.
template <int Dim>
LinearOctree<Dim> random_tree(const KeySpace<Dim>& keys, int depth, double p, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<CellKey<Dim>> leaves;
    auto grow = [&](auto&& self, const CellKey<Dim>& k) -> void {
        if (k.level < depth && u(rng) < p * (k.level < 2 ? 1.5 : 1.0)) {
            for (int c = 0; c < (1 << Dim); ++c) self(self, k.child(c));
        } else {
            leaves.push_back(k);
        }
    };
    for (const CellKey<Dim>& root : LinearOctree<Dim>::uniform(keys, 0)) grow(grow, root);
    return LinearOctree<Dim>::from_keys(keys, std::move(leaves));
}

/// Every face adjacency found by brute force is reported by face_neighbours, and nothing else.
template <int Dim> void expect_neighbours_match_brute_force(const LinearOctree<Dim>& tree) {
    const std::size_t n = tree.size();
    std::vector<IntBox<Dim>> boxes(n);
    for (std::size_t i = 0; i < n; ++i) boxes[i] = int_box(tree.keys(), tree.key(i));
    std::vector<std::vector<std::vector<std::size_t>>> expected(
        n, std::vector<std::vector<std::size_t>>(2 * Dim));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (i != j)
                if (const int f = shared_face(boxes[i], boxes[j]); f >= 0)
                    expected[i][static_cast<std::size_t>(f)].push_back(j);
    std::vector<std::size_t> found;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (int f = 0; f < 2 * Dim; ++f) {
            tree.face_neighbours(i, f, found);
            ASSERT_EQ(found, expected[i][static_cast<std::size_t>(f)])
                << "leaf " << i << " face " << f;
            pairs += found.size();
            // Symmetry: i is among the neighbours of each of them across the opposite face.
            std::vector<std::size_t> back;
            for (std::size_t j : found) {
                tree.face_neighbours(j, f ^ 1, back);
                ASSERT_NE(std::find(back.begin(), back.end(), i), back.end());
            }
        }
    EXPECT_GT(pairs, n); // a real test: plenty of adjacencies
}

template <int Dim> bool brute_force_balanced(const LinearOctree<Dim>& tree) {
    std::vector<IntBox<Dim>> boxes(tree.size());
    for (std::size_t i = 0; i < tree.size(); ++i) boxes[i] = int_box(tree.keys(), tree.key(i));
    for (std::size_t i = 0; i < tree.size(); ++i)
        for (std::size_t j = i + 1; j < tree.size(); ++j)
            if (shared_face(boxes[i], boxes[j]) >= 0 && std::abs(tree.level(i) - tree.level(j)) > 1)
                return false;
    return true;
}

template <int Dim> void check_balance(const std::array<int, Dim>& roots, int depth, unsigned seed) {
    const KeySpace<Dim> keys(roots);
    const LinearOctree<Dim> original = random_tree(keys, depth, 0.45, seed);
    ASSERT_EQ(original.check(true), "");
    ASSERT_FALSE(brute_force_balanced(original)) << "the random tree should need balancing";
    EXPECT_FALSE(is_face_balanced(original));
    expect_neighbours_match_brute_force(original); // unbalanced: many finer neighbours

    LinearOctree<Dim> balanced = original;
    const auto origin = balance_faces(balanced);
    ASSERT_EQ(balanced.check(true), "");
    ASSERT_EQ(origin.size(), balanced.size());
    EXPECT_GT(balanced.size(), original.size());
    EXPECT_TRUE(brute_force_balanced(balanced));
    EXPECT_TRUE(is_face_balanced(balanced));
    // Balance only refines: each new leaf lies in the original leaf it names.
    for (std::size_t i = 0; i < balanced.size(); ++i)
        ASSERT_TRUE(original.key(origin[i]).contains(balanced.key(i)));
    // Coarsest: undoing any split (merging a full set of siblings) breaks the balance. Checked
    // on the leaves the balance created.
    for (std::size_t i = 0; i < balanced.size(); ++i) {
        const CellKey<Dim> k = balanced.key(i);
        if (k.child_index() != 0 || original.key(origin[i]).level == k.level) continue;
        // Siblings all leaves? Then merging them must unbalance the tree.
        const auto [first, last] = balanced.range_inside(k.parent());
        if (last - first != (1u << Dim)) continue;
        std::vector<CellKey<Dim>> merged;
        for (std::size_t j = 0; j < balanced.size(); ++j)
            if (j < first || j >= last) merged.push_back(balanced.key(j));
        merged.push_back(k.parent());
        ASSERT_FALSE(brute_force_balanced(LinearOctree<Dim>::from_keys(keys, merged)))
            << "leaf " << i << " was split without need";
        break; // one is enough: the brute-force check is quadratic
    }
    expect_neighbours_match_brute_force(balanced);
    // Balancing a balanced tree changes nothing.
    LinearOctree<Dim> again = balanced;
    balance_faces(again);
    EXPECT_EQ(again.size(), balanced.size());
}

} // namespace

TEST(LinearOctree, FindLocateAndRanges) {
    const KeySpace<3> keys({3, 1, 2});
    const LinearOctree<3> tree = random_tree(keys, 5, 0.5, 1);
    ASSERT_EQ(tree.check(true), "");
    std::size_t i = 0;
    for (const CellKey<3> k : tree) {
        ASSERT_EQ(tree.find(k), i);
        ASSERT_EQ(tree.locate(tree.code(i)), i);
        for (std::size_t hint : {std::size_t{0}, i / 2, tree.size() - 1})
            ASSERT_EQ(tree.locate_from(hint, tree.code(i)), i);
        if (k.level < keys.max_level()) {
            ASSERT_EQ(tree.find(k.child(7)), i); // a finer key inside the leaf
            const auto [first, last] = tree.range_inside(k.child(3));
            ASSERT_EQ(first, last);
        }
        if (k.level > 0) {
            const auto [first, last] = tree.range_inside(k.parent());
            ASSERT_LE(first, i);
            ASSERT_GT(last, i);
            ASSERT_EQ(tree.find(k.parent()), LinearOctree<3>::npos); // refined
        }
        ++i;
    }
    EXPECT_EQ(i, tree.size());
    EXPECT_LE(tree.memory_bytes(), 9 * tree.size() + 64);
    // Points: the leaf whose box holds them.
    const Grid<3> grid(Vec3(0, 0, 0), Vec3(3, 1, 2), {3, 1, 2});
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial) {
        const Vec3 p(3 * u(rng), u(rng), 2 * u(rng));
        const std::size_t leaf = tree.leaf_at(grid, p);
        ASSERT_NE(leaf, LinearOctree<3>::npos);
        const Box<3> box = grid.cell_box(tree.key(leaf));
        ASSERT_TRUE((box.lo.array() <= p.array()).all() && (p.array() <= box.hi.array()).all());
    }
    EXPECT_EQ(tree.leaf_at(grid, Vec3(3.5, 0.5, 0.5)), LinearOctree<3>::npos);
}

TEST(LinearOctree, FaceNeighboursAndBalance2d) { check_balance<2>({3, 2}, 7, 17); }

TEST(LinearOctree, FaceNeighboursAndBalance3d) { check_balance<3>({3, 1, 2}, 4, 23); }

TEST(LinearOctree, CheckRejectsOverlapAndHoles) {
    const KeySpace<2> keys({1, 1});
    std::vector<CellKey<2>> leaves{{{0, 0}, 1}, {{1, 0}, 1}, {{0, 1}, 1}};
    EXPECT_NE(LinearOctree<2>::from_keys(keys, leaves).check(true), ""); // a quarter missing
    EXPECT_EQ(LinearOctree<2>::from_keys(keys, leaves).check(false), "");
    leaves.push_back({{0, 0}, 2}); // inside the first
    EXPECT_THROW(LinearOctree<2>::from_keys(keys, leaves), std::logic_error);
}
