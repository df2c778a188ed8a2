#include "mesher/agglomerate.hpp"

#include <gtest/gtest.h>

using namespace cartwheel;

TEST(Agglomerate, SiblingsJoinAndCoarseVolumesAreSums) {
    // Four cells in a row; cells 0-1 and 2-3 are siblings.
    const std::vector<std::uint64_t> key = {10, 10, 11, 11};
    const std::vector<std::array<std::int32_t, 2>> faces = {{0, 1}, {1, 2}, {2, 3}, {0, -1}};
    const Agglomeration a = agglomerate(key, faces);
    EXPECT_EQ(a.coarse_count, 2);
    EXPECT_EQ(a.parent, (std::vector<std::int32_t>{0, 0, 1, 1}));
    const std::vector<double> volume = {0.25, 0.5, 1.0, 0.125};
    EXPECT_EQ(sum_to_coarse(a, volume), (std::vector<double>{0.75, 1.125}));
}

TEST(Agglomerate, SplitSiblingsStayApart) {
    // Siblings 0, 1, 2 share a parent, but a thin plate separates 2 from 0 and 1: no face
    // joins them, so the coarse level keeps two cells there.
    const std::vector<std::uint64_t> key = {7, 7, 7, 8};
    const std::vector<std::array<std::int32_t, 2>> faces = {{0, 1}, {2, 3}};
    const Agglomeration a = agglomerate(key, faces);
    EXPECT_EQ(a.coarse_count, 3);
    EXPECT_EQ(a.parent[0], a.parent[1]);
    EXPECT_NE(a.parent[1], a.parent[2]);
    EXPECT_NE(a.parent[2], a.parent[3]);
}

TEST(Agglomerate, CoarseNumberingFollowsFineOrder) {
    const std::vector<std::uint64_t> key = {5, 3, 5, 3};
    const std::vector<std::array<std::int32_t, 2>> faces = {{0, 2}, {1, 3}};
    const Agglomeration a = agglomerate(key, faces);
    EXPECT_EQ(a.parent, (std::vector<std::int32_t>{0, 1, 0, 1}));
    EXPECT_THROW(agglomerate(key, std::vector<std::array<std::int32_t, 2>>{{0, 9}}),
                 std::invalid_argument);
}
