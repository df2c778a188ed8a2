#include "common/mesh/cartesian_mesh.hpp"

#include "tests/support/input_error.hpp"
#include "tests/support/test_paths.hpp"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace cartwheel;
using ::testing::HasSubstr;

namespace {

/// Two level-0 cells side by side on [0,2]x[0,1]; the right one is cut by the wall from (1, 1)
/// to (2, 0), the solid above it: fluid volume 1/2, centroid (4/3, 1/3). One coarse level
/// joins both cells. (Faces as the mesher would list them; the right cell's upper and right
/// faces have no fluid and are not stored.)
CartesianMesh<2> two_cells() {
    CartesianMesh<2> m;
    m.lo = {0.0, 0.0};
    m.hi = {2.0, 1.0};
    m.root_cells = {2, 1};
    m.morton = {0, 1};
    m.level = {0, 0};
    m.region = {0, 0};
    m.flags = {0, cell_cut};
    m.volume = {1.0, 0.5};
    m.centroid = {{{0.5, 0.5}}, {{4.0 / 3.0, 1.0 / 3.0}}};
    m.face_cells = {{0, 1}, {0, -1}, {0, -3}, {0, -4}, {1, -3}};
    m.face_axis = {0, 0, 1, 1, 1};
    m.face_area = {1.0, 1.0, 1.0, 1.0, 1.0};
    m.face_centroid = {{{1.0, 0.5}}, {{0.0, 0.5}}, {{0.5, 0.0}}, {{0.5, 1.0}}, {{1.5, 0.0}}};
    m.wall_cell = {1};
    m.wall_component = {0};
    m.wall_area = {{{1.0, 1.0}}};
    m.wall_centroid = {{{1.5, 0.5}}};
    m.components = {{1, "wedge"}};
    m.parent = {{0, 0}};
    m.coarse_volume = {{1.5}};
    m.case_name = "two-cells";
    m.step = 3;
    m.time_s = 0.25;
    return m;
}

} // namespace

TEST(CartesianMesh, RoundTrip) {
    const auto path = test::scratch_dir("mesh_roundtrip") / "m.cwm";
    const CartesianMesh<2> m = two_cells();
    ASSERT_EQ(check_mesh(m), "");
    write_mesh(path, m);
    const CartesianMesh<2> back = read_mesh<2>(path);
    EXPECT_EQ(back.volume, m.volume);
    EXPECT_EQ(back.centroid, m.centroid);
    EXPECT_EQ(back.face_cells, m.face_cells);
    EXPECT_EQ(back.wall_area, m.wall_area);
    EXPECT_EQ(back.components[0].name, "wedge");
    EXPECT_EQ(back.parent, m.parent);
    EXPECT_EQ(back.case_name, "two-cells");
    EXPECT_EQ(back.step, 3);
    EXPECT_EQ(back.time_s, 0.25);
    EXPECT_EQ(back.root_cells, m.root_cells);
}

TEST(CartesianMesh, ChecksCatchInconsistencies) {
    CartesianMesh<2> m = two_cells();
    m.volume[1] = -0.5;
    EXPECT_THAT(check_mesh(m), HasSubstr("not positive"));
    m = two_cells();
    m.face_cells[2][1] = 7;
    EXPECT_THAT(check_mesh(m), HasSubstr("face 2"));
    m = two_cells();
    m.coarse_volume[0][0] = 1.4;
    EXPECT_THAT(check_mesh(m), HasSubstr("not the sum of its children"));
    m = two_cells();
    m.wall_component[0] = 3;
    EXPECT_THAT(check_mesh(m), HasSubstr("wall piece 0"));
    EXPECT_THROW(write_mesh(test::scratch_dir("mesh_bad") / "m.cwm", m), std::invalid_argument);
}

TEST(CartesianMesh, ReaderRefusesWrongDimensionAndCorruption) {
    const auto dir = test::scratch_dir("mesh_refuse");
    write_mesh(dir / "m.cwm", two_cells());
    EXPECT_THAT(test::input_error_of([&] { (void)read_mesh<3>(dir / "m.cwm"); }),
                HasSubstr("is 2D where 3D was expected"));
    {
        std::fstream f(dir / "m.cwm", std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(-3, std::ios::end); // inside the last payload
        f.put('\x42');
    }
    EXPECT_THAT(test::input_error_of([&] { (void)read_mesh<2>(dir / "m.cwm"); }),
                HasSubstr("checksum mismatch"));
}
