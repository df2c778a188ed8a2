#include "common/mesh/cartesian_mesh.hpp"

#include "common/io/container.hpp"
#include "common/mesh/grid.hpp"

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
    // The wetted surface: the wall segment, oriented into the fluid (normal (-1, -1) / sqrt 2).
    m.wetted_surface.vertices = {Vec2(1.0, 1.0), Vec2(2.0, 0.0)};
    m.wetted_surface.facets = {{0, 1}};
    m.wetted_surface.facet_component = {0};
    m.wetted_surface.components = m.components;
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
    EXPECT_EQ(back.wetted_surface.vertices, m.wetted_surface.vertices);
    EXPECT_EQ(back.wetted_surface.facets, m.wetted_surface.facets);
    EXPECT_EQ(back.wetted_surface.facet_component, m.wetted_surface.facet_component);
    ASSERT_EQ(back.wetted_surface.components.size(), 1u);
    EXPECT_EQ(back.wetted_surface.components[0].name, "wedge");
}

TEST(CartesianMesh, FilesWithoutTheSurfaceSectionsStillRead) {
    // A mesh as written before the wetted surface was stored: every other section.
    const CartesianMesh<2> m = two_cells();
    const auto path = test::scratch_dir("mesh_old") / "m.cwm";
    ContainerWriter w(ContainerKind::mesh, 2);
    w.set_metadata("case", m.case_name);
    w.set_metadata("step", "3");
    w.set_metadata("time_s", "0.25");
    const std::array<Coords<2>, 2> box{m.lo, m.hi};
    w.add_array("grid.box", std::span<const Coords<2>>(box));
    w.add_array("grid.root_cells", std::span<const std::int32_t>(m.root_cells));
    w.add_array("cell.morton", m.morton);
    w.add_array("cell.level", m.level);
    w.add_array("cell.region", m.region);
    w.add_array("cell.flags", m.flags);
    w.add_array("cell.volume", m.volume);
    w.add_array("cell.centroid", m.centroid);
    w.add_array("face.cells", m.face_cells);
    w.add_array("face.axis", m.face_axis);
    w.add_array("face.area", m.face_area);
    w.add_array("face.centroid", m.face_centroid);
    w.add_array("wall.cell", m.wall_cell);
    w.add_array("wall.component", m.wall_component);
    w.add_array("wall.area", m.wall_area);
    w.add_array("wall.centroid", m.wall_centroid);
    const std::vector<std::int32_t> tags{1};
    const std::string names = "wedge\n";
    w.add_array("component.tag", tags);
    w.add_bytes("component.names", std::as_bytes(std::span(names.data(), names.size())));
    w.add_array("mg.1.parent", m.parent[0]);
    w.add_array("mg.1.volume", m.coarse_volume[0]);
    w.write(path);

    const CartesianMesh<2> back = read_mesh<2>(path);
    EXPECT_EQ(back.volume, m.volume);
    EXPECT_EQ(back.wall_area, m.wall_area);
    EXPECT_EQ(back.parent, m.parent);
    EXPECT_EQ(back.wetted_surface.facet_count(), 0u);
    EXPECT_EQ(back.wetted_surface.vertex_count(), 0u);
    EXPECT_EQ(back.wetted_surface.components.size(), 1u); // the mesh's components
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
    m.wetted_surface.facets[0][1] = 2;
    EXPECT_THAT(check_mesh(m), HasSubstr("wetted surface facet 0 names vertex 2"));
    m = two_cells();
    m.wetted_surface.facet_component[0] = 1;
    EXPECT_THAT(check_mesh(m), HasSubstr("wetted surface facet 0 has an invalid component"));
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

TEST(CartesianMesh, PointsFindTheirControlVolumes) {
    CartesianMesh<2> m = two_cells();
    // Four root cells along x, the last two removed (solid): codes 0 and 1 stay.
    m.hi = {4.0, 1.0};
    m.root_cells = {4, 1};
    const Grid<2> grid = grid_of(m);
    m.morton = {grid.keys().code({{0, 0}, 0}), grid.keys().code({{1, 0}, 0})};
    using Range = std::pair<std::size_t, std::size_t>;
    EXPECT_EQ(cells_at(grid, m, Vec2(0.5, 0.5)), Range(0, 1));
    EXPECT_EQ(cells_at(grid, m, Vec2(1.5, 0.2)), Range(1, 2));
    EXPECT_EQ(cells_at(grid, m, Vec2(1.0, 0.5)), Range(1, 2)); // half-open: the upper side
    EXPECT_EQ(cells_at(grid, m, Vec2(0.0, 0.0)), Range(0, 1));
    EXPECT_EQ(cells_at(grid, m, Vec2(2.5, 0.5)), Range(0, 0));  // a removed leaf
    EXPECT_EQ(cells_at(grid, m, Vec2(-0.1, 0.5)), Range(0, 0)); // outside the box

    // Two regions of one split leaf, after a refined leaf: a region range.
    CartesianMesh<2> split;
    split.lo = {0.0, 0.0};
    split.hi = {1.0, 1.0};
    split.root_cells = {1, 1};
    const KeySpace<2>& keys = grid_of(split).keys();
    for (int child = 0; child < 4; ++child) {
        const CellKey<2> key = CellKey<2>{}.child(child);
        const int regions = child == 3 ? 2 : 1;
        for (int r = 0; r < regions; ++r) {
            split.morton.push_back(keys.code(key));
            split.level.push_back(1);
        }
    }
    EXPECT_EQ(cells_at(grid_of(split), split, Vec2(0.75, 0.75)), Range(3, 5));
    EXPECT_EQ(cells_at(grid_of(split), split, Vec2(0.75, 0.25)), Range(1, 2));
    EXPECT_EQ(cells_at(grid_of(split), split, Vec2(1.0, 1.0)), Range(3, 5)); // the hi corner
}
