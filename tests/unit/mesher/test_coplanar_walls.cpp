// Coplanar wall pieces of a cut cell merged into one (mesher/coplanar_walls): what merges, what
// stays apart, and that the merged piece keeps the area vector and first moment exactly.
#include "mesher/coplanar_walls.hpp"

#include <gtest/gtest.h>

using namespace cartwheel;

namespace {

StoredWall<3> piece(Vec<3> area_vector, Vec<3> centroid, std::int32_t component = 0,
                    std::int32_t region = 0) {
    return {area_vector, centroid, component, region};
}

std::vector<StoredWall<3>> merged(const std::vector<StoredWall<3>>& walls, double h = 0.25) {
    std::vector<StoredWall<3>> out;
    merge_coplanar_walls<3>(walls, h, out);
    return out;
}

} // namespace

TEST(CoplanarWalls, PiecesOfOnePlaneBecomeOneWithSummedAreaAndWeightedCentroid) {
    // Two triangles of the plane z = 0.1 facing -z, areas 0.02 and 0.06, and a third piece
    // of the plane x = 0.3 facing +x.
    const std::vector<StoredWall<3>> walls = {
        piece({0.0, 0.0, -0.02}, {0.05, 0.05, 0.1}),
        piece({0.1, 0.0, 0.0}, {0.3, 0.1, 0.05}),
        piece({0.0, 0.0, -0.06}, {0.15, 0.2, 0.1}),
    };
    const auto out = merged(walls);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].area_vector, Vec<3>(0.0, 0.0, -0.08));
    EXPECT_NEAR((out[0].centroid - Vec<3>(0.125, 0.1625, 0.1)).norm(), 0.0, 1e-15);
    EXPECT_EQ(out[1].area_vector, walls[1].area_vector); // alone: untouched
    EXPECT_EQ(out[1].centroid, walls[1].centroid);
    // Closure and the first moment of the surface are what the pieces had.
    Vec<3> area_in = Vec<3>::Zero(), area_out = Vec<3>::Zero();
    Vec<3> moment_in = Vec<3>::Zero(), moment_out = Vec<3>::Zero();
    for (const auto& w : walls) {
        area_in += w.area_vector;
        moment_in += w.area_vector.norm() * w.centroid;
    }
    for (const auto& w : out) {
        area_out += w.area_vector;
        moment_out += w.area_vector.norm() * w.centroid;
    }
    EXPECT_NEAR((area_in - area_out).norm(), 0.0, 1e-17);
    EXPECT_NEAR((moment_in - moment_out).norm(), 0.0, 1e-16);
}

TEST(CoplanarWalls, ParallelPlanesOppositeFacesOtherOwnersStayApart) {
    const Vec<3> down(0.0, 0.0, -0.01);
    const auto out = merged({
        piece(down, {0.1, 0.1, 0.1}),
        piece(down, {0.1, 0.1, 0.1 + 1e-6}),        // a parallel plane 1e-6 away
        piece(-down, {0.1, 0.1, 0.1}),              // the other face of a thin plate
        piece(down, {0.2, 0.1, 0.1}, 1),            // another component
        piece(down, {0.2, 0.1, 0.1}, 0, 1),         // another region of a split cell
        piece({1e-6, 0.0, -0.01}, {0.2, 0.2, 0.1}), // tilted by 1e-4 rad
        piece(Vec<3>::Zero(), {0.1, 0.1, 0.1}),     // no area: dropped
    });
    EXPECT_EQ(out.size(), 6u);
}

TEST(CoplanarWalls, RoundingOfOneFlatFaceStillMerges) {
    // The facets of a rotated flat face agree on their plane to rounding only.
    const Vec<3> n = Vec<3>(0.3, -0.4, 0.866).normalized();
    const Vec<3> p(0.1, 0.2, 0.3);
    const Vec<3> along = n.cross(Vec<3>::UnitX()).normalized();
    std::vector<StoredWall<3>> walls;
    for (int k = 0; k < 4; ++k) {
        const Vec<3> tilt = n + Vec<3>(1e-15 * k, -2e-15 * k, 0.0);
        walls.push_back(piece(0.01 * (k + 1) * tilt, p + 0.05 * k * along));
    }
    EXPECT_EQ(merged(walls).size(), 1u);
}
