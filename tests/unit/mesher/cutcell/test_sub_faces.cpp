// Sub-faces shared with finer neighbours: the pieces of every sub-face add up to the coarse
// region's aperture, carry the right coarse owner (also where no trace touches the sub-face)
// and match the finer neighbour's own face pieces.
#include "tests/unit/mesher/cutcell/cutcell_test_support.hpp"

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

/// Checks face `face` (upper x side) of `box` split into n^(Dim-1) sub-faces.
template <int Dim>
void check_sub_faces(const Surface<Dim>& s, const Bounds<Dim>& box, int n, const char* name) {
    const auto facets = test::all_facets(s);
    const CutCell<Dim> coarse = compute_cut_cell<Dim>(box, s, facets, false);
    ASSERT_EQ(coarse.regions.size(), 2u) << name;
    const int face = 1; // x = hi
    const double h = (box.hi[1] - box.lo[1]) / n;
    std::vector<double> area(coarse.regions.size(), 0.0);
    double worst_match = 0.0;
    int subs = 1;
    for (int j = 1; j < Dim; ++j) subs *= n;
    for (int id = 0; id < subs; ++id) {
        Bounds<Dim> sub;
        sub.lo[0] = sub.hi[0] = box.hi[0];
        int rest = id;
        for (int j = 1; j < Dim; ++j) {
            sub.lo[j] = box.lo[j] + h * (rest % n);
            sub.hi[j] = sub.lo[j] + h;
            rest /= n;
        }
        std::vector<FacePiece<Dim>> pieces;
        face_fluid_pieces<Dim>(box, face, sub, s, facets, coarse, pieces);
        for (const auto& p : pieces) {
            ASSERT_GE(p.region, 0) << name;
            area[p.region] += p.area;
            // A piece lies on the side of the body where its owner's centroid is.
            if (p.key < 0) {
                const bool low = p.centroid[Dim - 1] < 0.5;
                const bool owner_low = coarse.regions[p.region].centroid[Dim - 1] < 0.5;
                EXPECT_EQ(low, owner_low) << name << " sub-face " << id;
            }
        }
        // The finer neighbour across the face sees the same pieces on its face 0.
        Bounds<Dim> fine = sub;
        fine.hi[0] = sub.lo[0] + h;
        const CutCell<Dim> neighbour = compute_cut_cell<Dim>(fine, s, facets, false);
        double fine_area = 0.0, sub_area = 0.0;
        for (const auto& q : neighbour.face_pieces)
            if (q.face == 0) {
                fine_area += q.area;
                bool found = false;
                for (const auto& p : pieces)
                    if (p.key == q.key) {
                        found = true;
                        worst_match = std::max(worst_match, std::abs(p.area - q.area));
                    }
                EXPECT_TRUE(found) << name << " sub-face " << id;
            }
        for (const auto& p : pieces) sub_area += p.area;
        EXPECT_NEAR(fine_area, sub_area, 1e-15) << name;
    }
    double worst = 0.0;
    for (std::size_t r = 0; r < area.size(); ++r)
        worst = std::max(worst, std::abs(area[r] - coarse.regions[r].faces[face].aperture));
    auto& t = test::cutcell_table();
    EXPECT_TRUE(t.record(name, "sub_face_aperture_sum_error", 0.0, worst, 1e-14));
    EXPECT_TRUE(t.record(name, "sub_face_vs_fine_neighbour_area", 0.0, worst_match, 1e-15));
}

TEST(SubFaces, DoubleWedgeSplitCellSubFaces3d) {
    // Double wedge through the cell (two regions) crossing the x = 1 face.
    Triangulation w;
    const Vec2 xz[4] = {Vec2(-1.5, 0.5), Vec2(0.5, 0.45), Vec2(2.5, 0.5), Vec2(0.5, 0.55)};
    for (const double y : {-3.0, 3.0})
        for (const Vec2& p : xz) w.vertices.emplace_back(p[0], y, p[1]);
    for (std::int32_t i = 0; i < 4; ++i) {
        const std::int32_t j = (i + 1) % 4;
        w.facets.push_back({i, j, 4 + j});
        w.facets.push_back({i, 4 + j, 4 + i});
    }
    w.facets.push_back({0, 2, 1});
    w.facets.push_back({0, 3, 2});
    w.facets.push_back({4, 5, 6});
    w.facets.push_back({4, 6, 7});
    test::set_single_component(w);
    if (enclosed_volume(w) < 0.0)
        for (auto& f : w.facets) std::swap(f[1], f[2]);
    check_sub_faces<3>(w, Bounds<3>{Vec3(0, 0, 0), Vec3(1, 1, 1)}, 4, "sub_faces_double_wedge_3d");
}

TEST(SubFaces, ThinStripSplitCellSubFaces2d) {
    const Polyline strip =
        test::polygon({Vec2(-1, 0.48), Vec2(3, 0.49), Vec2(3, 0.52), Vec2(-1, 0.5)});
    check_sub_faces<2>(strip, Bounds<2>{Vec2(0, 0), Vec2(1, 1)}, 4, "sub_faces_strip_2d");
}

} // namespace
} // namespace cartwheel
