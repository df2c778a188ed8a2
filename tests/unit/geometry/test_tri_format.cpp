// Cart3D .tri readers and writers: real files from other tools, hand-written files, bad input,
// round trips through every encoding.
#include "common/core/error.hpp"
#include "common/geometry/surface_io.hpp"
#include "common/geometry/tri_format.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/unit/geometry/test_shapes.hpp"

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using ::testing::HasSubstr;

std::filesystem::path data(const std::string& name) {
    return test::test_data_dir() / "geometry" / name;
}
std::filesystem::path cart3d(const std::string& name) {
    return test::shared_dir() / "data" / "cart3d" / name;
}

std::vector<std::int32_t> tags_of(const Triangulation& s) {
    std::vector<std::int32_t> tags;
    for (const auto& c : s.components) tags.push_back(c.tag);
    return tags;
}

// --- real Cart3D files (README of shared/data/cart3d) ------------------------------------

TEST(TriRealFiles, BulletAscii) {
    const Triangulation s = read_surface(cart3d("bullet.tri"));
    EXPECT_EQ(s.vertex_count(), 2447u);
    EXPECT_EQ(s.facet_count(), 4890u);
    EXPECT_EQ(tags_of(s), (std::vector<std::int32_t>{1, 2, 3}));
    EXPECT_EQ(s.components[1].name, "component_2");
    EXPECT_NEAR(enclosed_volume(s), 24.0406, 0.5e-4); // stated to 6 digits
}

TEST(TriRealFiles, BulletWithFiveComponents) {
    const Triangulation s = read_surface(cart3d("bullet-components.tri"));
    EXPECT_EQ(s.vertex_count(), 612u);
    EXPECT_EQ(s.facet_count(), 1216u);
    EXPECT_EQ(s.components.size(), 5u);
    EXPECT_NEAR(enclosed_volume(s), 25.5531, 0.5e-4);
}

TEST(TriRealFiles, EllipsoidLittleEndianR4) {
    EXPECT_EQ(detect_surface_format(cart3d("ellipsoid-binary-le.lr4.tri")),
              SurfaceFormat::tri_binary);
    const Triangulation s = read_surface(cart3d("ellipsoid-binary-le.lr4.tri"));
    EXPECT_EQ(s.vertex_count(), 242u);
    EXPECT_EQ(s.facet_count(), 480u);
    ASSERT_EQ(s.components.size(), 1u);
    EXPECT_EQ(s.components[0].tag, 7);
    EXPECT_EQ(s.components[0].name, "component_7");
    EXPECT_NEAR(enclosed_volume(s), 1.99816, 0.5e-5);
}

// --- hand-written files -------------------------------------------------------------------

void expect_unit_cube(const Triangulation& s) {
    EXPECT_EQ(s.vertex_count(), 8u);
    ASSERT_EQ(s.facet_count(), 12u);
    EXPECT_DOUBLE_EQ(enclosed_volume(s), 1.0);
    EXPECT_EQ(s.facets[0], (Triangulation::Facet{0, 2, 1})); // 1-based "1 3 2" in the file
}

TEST(TriHandWritten, AsciiWithComponentsSignsAndFortranExponents) {
    EXPECT_EQ(detect_surface_format(data("cube.tri")), SurfaceFormat::tri_ascii);
    const Triangulation s = read_surface(data("cube.tri"));
    expect_unit_cube(s);
    EXPECT_EQ(s.vertices[2], Vec3(1, 1, 0)); // "1.0D+00 1.0d0 0."
    EXPECT_EQ(tags_of(s), (std::vector<std::int32_t>{3, 7}));
    EXPECT_EQ(s.components[0].name, "component_3");
    EXPECT_EQ(s.facet_component[3], 0);
    EXPECT_EQ(s.facet_component[4], 1);
}

TEST(TriHandWritten, NoComponentSectionMeansTagOne) {
    const Triangulation s = read_surface(data("cube_no_components.tri"));
    expect_unit_cube(s);
    ASSERT_EQ(s.components.size(), 1u);
    EXPECT_EQ(s.components[0].tag, 1);
    EXPECT_EQ(s.components[0].name, "component_1");
}

TEST(TriHandWritten, TriqScalarsAreSkipped) {
    const Triangulation s = read_surface(data("cube.triq"));
    expect_unit_cube(s);
    EXPECT_EQ(tags_of(s), (std::vector<std::int32_t>{3, 7}));
}

TEST(TriHandWritten, BinaryVariantsDetectedFromMarkers) {
    for (const char* name : {"cube.lr8.tri", "cube.b4.tri", "cube.b8.tri"}) {
        SCOPED_TRACE(name);
        EXPECT_EQ(detect_surface_format(data(name)), SurfaceFormat::tri_binary);
        const Triangulation s = read_surface(data(name));
        expect_unit_cube(s);
        EXPECT_EQ(tags_of(s), (std::vector<std::int32_t>{3, 7}));
    }
}

// --- bad files: each names the file and what is wrong --------------------------------------

TEST(TriBadInput, VertexIndexZeroNamesTriangle) {
    const std::string m = test::input_error_of([] { read_surface(data("bad_index_zero.tri")); });
    EXPECT_THAT(m, HasSubstr("bad_index_zero.tri"));
    EXPECT_THAT(m, HasSubstr("triangle 5: vertex index 0 is out of range 1..8"));
}

TEST(TriBadInput, VertexIndexAboveCountNamesTriangle) {
    const std::string m = test::input_error_of([] { read_surface(data("bad_index_high.tri")); });
    EXPECT_THAT(m, HasSubstr("triangle 12: vertex index 9 is out of range 1..8"));
}

TEST(TriBadInput, TruncatedTriangles) {
    const std::string m = test::input_error_of([] { read_surface(data("bad_truncated.tri")); });
    EXPECT_THAT(m, HasSubstr("bad_truncated.tri: line"));
    EXPECT_THAT(m, HasSubstr("file ends where a vertex index of triangle 12 was expected"));
}

TEST(TriBadInput, BadNumberNamesLineAndVertex) {
    const std::string m = test::input_error_of([] { read_surface(data("bad_number.tri")); });
    EXPECT_THAT(m,
                HasSubstr("bad_number.tri: line 4: expected coordinate of vertex 3, found 'one'"));
}

TEST(TriBadInput, ShortComponentSection) {
    const std::string m =
        test::input_error_of([] { read_surface(data("bad_components_short.tri")); });
    EXPECT_THAT(m, HasSubstr("component tag of triangle 11"));
}

TEST(TriBadInput, AsciiHeaderAndTrailingGarbage) {
    EXPECT_THAT(test::input_error_of([] { read_tri_ascii("-3 1\n", "x.tri"); }),
                HasSubstr("x.tri: line 1: the vertex count -3 is out of range"));
    EXPECT_THAT(test::input_error_of([] { read_tri_ascii("3 1 0 5\n", "x.tri"); }),
                HasSubstr("more than three integers"));
    EXPECT_THAT(test::input_error_of(
                    [] { read_tri_ascii("3 1\n0 0 0\n1 0 0\n0 1 0\n1 2 3\n4\nextra\n", "x.tri"); }),
                HasSubstr("x.tri: line 7: unexpected 'extra'"));
    EXPECT_THAT(test::input_error_of(
                    [] { read_tri_ascii("3 1 2\n0 0 0\n1 0 0\n0 1 0\n1 2 3\n", "x.triq"); }),
                HasSubstr("declares 2 scalars per vertex"));
}

/// A binary .tri built byte by byte here (not by our writer): one triangle.
struct BinaryTri {
    bool big = false;
    std::string bytes;
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i)
            bytes.push_back(static_cast<char>((v >> (big ? 8 * (3 - i) : 8 * i)) & 0xff));
    }
    void f32(float x) {
        std::uint32_t v;
        std::memcpy(&v, &x, 4);
        u32(v);
    }
    void record(std::uint32_t size, const std::function<void()>& body) {
        u32(size);
        body();
        u32(size);
    }
    static BinaryTri triangle(bool big_endian, std::int32_t third_index = 3) {
        BinaryTri t;
        t.big = big_endian;
        t.record(8, [&] {
            t.u32(3);
            t.u32(1);
        });
        t.record(36, [&] {
            for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) t.f32(x);
        });
        t.record(12, [&] {
            t.u32(1);
            t.u32(2);
            t.u32(static_cast<std::uint32_t>(third_index));
        });
        return t;
    }
};

TEST(TriBadInput, BinaryTruncationMarkersAndIndices) {
    const BinaryTri good = BinaryTri::triangle(true);
    EXPECT_EQ(read_tri_binary(good.bytes, "t.b4").facet_count(), 1u);

    const std::string truncated = good.bytes.substr(0, good.bytes.size() - 6);
    EXPECT_THAT(test::input_error_of([&] { read_tri_binary(truncated, "t.b4"); }),
                HasSubstr("t.b4: file is truncated: record 3 (triangles) declares 12 bytes"));

    std::string bad_marker = good.bytes;
    bad_marker[16 + 4 + 36 + 3] = 7; // vertex record's trailing marker, big-endian low byte
    EXPECT_THAT(test::input_error_of([&] { read_tri_binary(bad_marker, "t.b4"); }),
                HasSubstr("record 2 (vertices): trailing marker 7 does not match the leading "
                          "marker 36"));

    const BinaryTri zero = BinaryTri::triangle(false, 0);
    EXPECT_THAT(test::input_error_of([&] { read_tri_binary(zero.bytes, "t.lr4"); }),
                HasSubstr("t.lr4: triangle 1: vertex index 0 is out of range 1..3"));
    const BinaryTri high = BinaryTri::triangle(false, 4);
    EXPECT_THAT(test::input_error_of([&] { read_tri_binary(high.bytes, "t.lr4"); }),
                HasSubstr("triangle 1: vertex index 4 is out of range 1..3"));

    BinaryTri wrong_size;
    wrong_size.record(8, [&] {
        wrong_size.u32(3);
        wrong_size.u32(1);
    });
    wrong_size.record(20, [&] {
        for (int i = 0; i < 5; ++i) wrong_size.f32(0.f);
    });
    EXPECT_THAT(test::input_error_of([&] { read_tri_binary(wrong_size.bytes, "w.tri"); }),
                HasSubstr("record 2 (vertices) has 20 bytes; 3 vertices need 36 (4-byte reals) "
                          "or 72"));

    std::string trailing = good.bytes + "xyz";
    EXPECT_THAT(test::input_error_of([&] { read_tri_binary(trailing, "t.b4"); }),
                HasSubstr("file ends where record 4 (component tags) should begin"));
}

// --- round trips through every writer -------------------------------------------------------

TEST(TriRoundTrip, EveryEncoding) {
    Triangulation s = read_surface(cart3d("bullet.tri"));
    const auto dir = test::scratch_dir("tri_round_trip");
    const std::pair<TriEncoding, const char*> encodings[] = {
        {TriEncoding::ascii, "b.tri"},
        {TriEncoding::little_endian_r4, "b.lr4.tri"},
        {TriEncoding::little_endian_r8, "b.lr8.tri"},
        {TriEncoding::big_endian_r4, "b.b4.tri"},
        {TriEncoding::big_endian_r8, "b.b8.tri"}};
    for (const auto& [encoding, name] : encodings) {
        SCOPED_TRACE(name);
        write_tri(dir / name, s, TriWriteOptions{encoding});
        const Triangulation back = read_surface(dir / name);
        ASSERT_EQ(back.vertex_count(), s.vertex_count());
        EXPECT_EQ(back.facets, s.facets);
        EXPECT_EQ(back.facet_component, s.facet_component);
        EXPECT_EQ(tags_of(back), tags_of(s));
        const bool single =
            encoding == TriEncoding::little_endian_r4 || encoding == TriEncoding::big_endian_r4;
        for (std::size_t i = 0; i < s.vertex_count(); ++i)
            if (single)
                ASSERT_EQ(back.vertices[i], s.vertices[i].cast<float>().cast<double>()) << i;
            else
                ASSERT_EQ(back.vertices[i], s.vertices[i]) << i; // exact
    }
}

TEST(TriRoundTrip, WriterRefusesSharedTags) {
    Triangulation s = test::make_cube(Vec3::Zero(), 1.0, "a", 1);
    s.append(test::make_cube(Vec3(3, 0, 0), 1.0, "b", 1));
    const auto dir = test::scratch_dir("tri_shared_tags");
    EXPECT_THAT(test::input_error_of([&] { write_tri(dir / "x.tri", s); }),
                HasSubstr("components 'a' and 'b' share tag 1"));
    EXPECT_FALSE(std::filesystem::exists(dir / "x.tri"));
}

TEST(TriRoundTrip, R4WriterRefusesOverflowAndLeavesNoFile) {
    Triangulation s = test::make_cube();
    s.vertices[3].x() = 1e300;
    const auto dir = test::scratch_dir("tri_overflow");
    EXPECT_THAT(test::input_error_of([&] {
                    write_tri(dir / "x.tri", s, TriWriteOptions{TriEncoding::big_endian_r4});
                }),
                HasSubstr("vertex 4: coordinate 1e+300 does not fit a 4-byte real"));
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

} // namespace
} // namespace cartwheel
