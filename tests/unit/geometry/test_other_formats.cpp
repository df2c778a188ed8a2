// STL, OFF, OBJ, PLY readers and writers, and the format dispatch.
#include "common/core/error.hpp"
#include "common/geometry/polygon_soup_formats.hpp"
#include "common/geometry/stl_format.hpp"
#include "common/geometry/surface_io.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/unit/geometry/test_shapes.hpp"

#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using ::testing::HasSubstr;

std::filesystem::path data(const std::string& name) {
    return test::test_data_dir() / "geometry" / name;
}

void expect_unit_cube(const Triangulation& s) {
    EXPECT_EQ(s.vertex_count(), 8u); // welded (STL) or shared (others)
    EXPECT_EQ(s.facet_count(), 12u);
    EXPECT_DOUBLE_EQ(enclosed_volume(s), 1.0);
}

TEST(StlRead, AsciiSolidsBecomeComponents) {
    EXPECT_EQ(detect_surface_format(data("cube_ascii.stl")), SurfaceFormat::stl_ascii);
    const Triangulation s = read_surface(data("cube_ascii.stl"));
    expect_unit_cube(s);
    ASSERT_EQ(s.components.size(), 2u);
    EXPECT_EQ(s.components[0].name, "caps");
    EXPECT_EQ(s.components[1].name, "sides");
    EXPECT_EQ(s.components[1].tag, 2);
    EXPECT_EQ(std::count(s.facet_component.begin(), s.facet_component.end(), 1), 8);
}

TEST(StlRead, BinaryWithSolidHeaderIsDetectedBySize) {
    EXPECT_EQ(detect_surface_format(data("cube_binary.stl")), SurfaceFormat::stl_binary);
    const Triangulation s = read_surface(data("cube_binary.stl"));
    expect_unit_cube(s);
    ASSERT_EQ(s.components.size(), 1u);
    EXPECT_EQ(s.components[0].name, "cube_binary");
}

TEST(StlRead, WeldingIsExactOnly) {
    // Two triangles sharing an edge, one copy of a point written with a different spelling,
    // and a point 1e-12 away that must stay separate.
    const std::string text = "solid s\n"
                             "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                             "vertex 0 1 0\nendloop\nendfacet\n"
                             "facet normal 0 0 1\nouter loop\nvertex 1.0e0 0 -0\nvertex 1 1 0\n"
                             "vertex 0 1.000000000001 0\nendloop\nendfacet\nendsolid s\n";
    const Triangulation s = read_stl_ascii(text, "t.stl", "t");
    EXPECT_EQ(s.vertex_count(), 5u);
    EXPECT_EQ(s.facets[1][0], s.facets[0][1]);
}

TEST(StlBadInput, QuadFacetNamesFacetAndLine) {
    const std::string m = test::input_error_of([] { read_surface(data("bad_quad_facet.stl")); });
    EXPECT_THAT(m, HasSubstr("bad_quad_facet.stl: line"));
    EXPECT_THAT(m, HasSubstr("facet 2 has 4 vertices; STL facets are triangles"));
}

TEST(StlBadInput, TruncatedBinary) {
    const std::string m =
        test::input_error_of([] { read_surface(data("bad_truncated_binary.stl")); });
    EXPECT_THAT(m, HasSubstr("bad_truncated_binary.stl"));
    EXPECT_THAT(m, HasSubstr("does not match the 684 bytes its header declares"));
    // Read as binary on purpose: the triangle that is cut off is named.
    std::ifstream in(data("bad_truncated_binary.stl"), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(test::input_error_of([&] { read_stl_binary(bytes, "b.stl", "b"); }),
                HasSubstr("b.stl: binary STL is truncated: 12 triangles need 684 bytes, the file "
                          "has 454 (triangle 8 is incomplete)"));
}

TEST(StlBadInput, AsciiSyntax) {
    EXPECT_THAT(test::input_error_of([] {
                    read_stl_ascii("solid a\nfacet normal 0 0 1\nouter lop\n", "a.stl", "a");
                }),
                HasSubstr("a.stl: line 3: expected 'loop', found 'lop'"));
    EXPECT_THAT(test::input_error_of([] { read_stl_ascii("solid a\n", "a.stl", "a"); }),
                HasSubstr("file ends inside solid 'a'"));
}

/// Same number of vertices and facets, and every facet corner at the same point (cast through
/// `Real` first): STL does not keep the vertex order.
template <class Real = double>
void expect_same_triangles(const Triangulation& a, const Triangulation& b) {
    ASSERT_EQ(a.vertex_count(), b.vertex_count());
    ASSERT_EQ(a.facet_count(), b.facet_count());
    for (std::size_t t = 0; t < a.facet_count(); ++t)
        for (int k = 0; k < 3; ++k)
            ASSERT_EQ(a.vertices[a.facets[t][k]],
                      b.vertices[b.facets[t][k]].template cast<Real>().template cast<double>())
                << "triangle " << t + 1;
}

TEST(StlRoundTrip, AsciiKeepsComponentsAndBitsBinaryKeepsFloats) {
    Triangulation s = test::make_icosphere(2, 1.0, Vec3(0.1, 0.2, 0.3), "ball");
    s.append(test::make_cube(Vec3(3, 0, 0), 1.0, "box", 2));
    const auto dir = test::scratch_dir("stl_round_trip");
    write_surface(dir / "a.stl", s);
    const Triangulation a = read_surface(dir / "a.stl");
    expect_same_triangles(a, s);
    EXPECT_EQ(a.facet_component, s.facet_component);
    ASSERT_EQ(a.components.size(), 2u);
    EXPECT_EQ(a.components[1].name, "box");

    SurfaceWriteOptions binary;
    binary.stl = StlEncoding::binary;
    write_surface(dir / "b.stl", s, binary);
    EXPECT_EQ(detect_surface_format(dir / "b.stl"), SurfaceFormat::stl_binary);
    const Triangulation b = read_surface(dir / "b.stl");
    expect_same_triangles<float>(b, s);
    EXPECT_EQ(b.components.size(), 1u);
}

TEST(PolygonSoup, HandWrittenCubes) {
    for (const char* name : {"cube.off", "cube.obj", "cube.ply"}) {
        SCOPED_TRACE(name);
        const Triangulation s = read_surface(data(name));
        expect_unit_cube(s);
        EXPECT_EQ(s.facets[0], (Triangulation::Facet{0, 2, 1}));
        ASSERT_EQ(s.components.size(), 1u);
        EXPECT_EQ(s.components[0].name, "cube");
    }
}

TEST(PolygonSoup, QuadsAreRejectedByNumber) {
    EXPECT_THAT(test::input_error_of([] { read_surface(data("bad_quads.off")); }),
                HasSubstr("bad_quads.off: polygon 1 has 4 vertices; only triangles are accepted"));
}

TEST(PolygonSoup, UnreadableFileAndIndexRange) {
    const auto dir = test::scratch_dir("soup_bad");
    {
        std::ofstream(dir / "garbage.off") << "this is not an OFF file\n";
        std::ofstream(dir / "range.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
        std::ofstream(dir / "range.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 8\n";
        std::ofstream(dir / "range.ply")
            << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
    }
    EXPECT_THAT(test::input_error_of([&] { read_surface(dir / "garbage.off"); }),
                HasSubstr("garbage.off: not a readable off file"));
    // Out-of-range indices: CGAL's OFF and OBJ readers refuse the file themselves; after its
    // PLY reader, our own check names the polygon.
    for (const char* name : {"range.off", "range.obj"})
        EXPECT_THAT(test::input_error_of([&] { read_surface(dir / name); }),
                    HasSubstr(std::string(name) + ": not a readable"));
    EXPECT_THAT(test::input_error_of([&] { read_surface(dir / "range.ply"); }),
                HasSubstr("range.ply: polygon 1: vertex index 7 (0-based) is out of range: the "
                          "file has 3 vertices"));
}

TEST(PolygonSoup, RoundTripsAreExact) {
    const Triangulation s = test::make_icosphere(2, 1.0, Vec3(0.1, 0.2, 0.3));
    const auto dir = test::scratch_dir("soup_round_trip");
    for (const char* name : {"s.off", "s.obj", "s.ply"}) {
        SCOPED_TRACE(name);
        write_surface(dir / name, s);
        const Triangulation back = read_surface(dir / name);
        EXPECT_EQ(back.vertices, s.vertices);
        EXPECT_EQ(back.facets, s.facets);
    }
    // No temporary file is left beside the outputs.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                            std::filesystem::directory_iterator()),
              3);
}

TEST(SurfaceIo, DispatchErrors) {
    const auto dir = test::scratch_dir("surface_io_dispatch");
    std::ofstream(dir / "x.dat") << "hello\n";
    EXPECT_THAT(test::input_error_of([&] { read_surface(dir / "x.dat"); }),
                HasSubstr("x.dat: unknown surface format"));
    EXPECT_THAT(test::input_error_of([&] { read_surface(dir / "missing.tri"); }),
                HasSubstr("missing.tri: cannot open for reading"));
    EXPECT_THAT(test::input_error_of([&] { write_surface(dir / "x.vtk", test::make_cube()); }),
                HasSubstr("cannot write a surface with extension '.vtk'"));
    // Content detection without a known extension.
    std::filesystem::copy_file(data("cube.b8.tri"), dir / "cube.surface");
    EXPECT_EQ(read_surface(dir / "cube.surface").facet_count(), 12u);
}

} // namespace
} // namespace cartwheel
