#include "common/core/error.hpp"
#include "common/io/container.hpp"

#include "tests/support/input_error.hpp"
#include "tests/support/test_paths.hpp"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace cartwheel;
using ::testing::HasSubstr;

namespace {

std::filesystem::path write_sample(const std::filesystem::path& dir) {
    ContainerWriter w(ContainerKind::mesh, 3);
    static const std::vector<double> volumes = {1.0, 0.5, 0.25};
    static const std::vector<std::int64_t> keys = {7, 8, 9, 10};
    w.add_array("volume", volumes);
    w.add_array("keys", keys);
    w.set_metadata("program", "test");
    w.write(dir / "sample.cwm");
    return dir / "sample.cwm";
}

void patch_byte(const std::filesystem::path& p, std::streamoff at, char value) {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(at);
    f.put(value);
}

} // namespace

TEST(Container, RoundTrip) {
    auto dir = test::scratch_dir("container_roundtrip");
    auto path = write_sample(dir);
    ContainerReader r(path, ContainerKind::mesh, 3);
    EXPECT_EQ(r.dimension(), 3);
    EXPECT_EQ(r.array<double>("volume"), (std::vector<double>{1.0, 0.5, 0.25}));
    EXPECT_EQ(r.array<std::int64_t>("keys"), (std::vector<std::int64_t>{7, 8, 9, 10}));
    EXPECT_EQ(r.metadata("program"), "test");
    EXPECT_NO_THROW(r.verify_all());
    // Only the final file is left: no temporary beside it.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST(Container, ContentIdFollowsContents) {
    auto dir = test::scratch_dir("container_id");
    ContainerWriter a(ContainerKind::mesh, 2);
    std::vector<double> x = {1, 2, 3};
    a.add_array("x", x);
    const auto id_a = a.write(dir / "a");
    x[2] = 4;
    ContainerWriter b(ContainerKind::mesh, 2);
    b.add_array("x", x);
    const auto id_b = b.write(dir / "b");
    EXPECT_NE(id_a, id_b);
    EXPECT_EQ(ContainerReader(dir / "a", ContainerKind::mesh).content_id(), id_a);
}

TEST(Container, RefusesWrongKindDimensionAndElementSize) {
    auto path = write_sample(test::scratch_dir("container_kind"));
    EXPECT_THAT(test::input_error_of([&] { ContainerReader(path, ContainerKind::remap_operator); }),
                HasSubstr("holds a mesh where a remap operator was expected"));
    EXPECT_THAT(test::input_error_of([&] { ContainerReader(path, ContainerKind::mesh, 2); }),
                HasSubstr("is 3D where 2D was expected"));
    ContainerReader r(path, ContainerKind::mesh);
    EXPECT_THAT(test::input_error_of([&] { r.array<float>("volume"); }),
                HasSubstr("8-byte elements"));
    EXPECT_THAT(test::input_error_of([&] { r.bytes("nope"); }), HasSubstr("has no section 'nope'"));
}

TEST(Container, RefusesWrongMagicAndVersion) {
    auto dir = test::scratch_dir("container_magic");
    auto path = write_sample(dir);
    patch_byte(path, 0, 'X');
    EXPECT_THAT(test::input_error_of([&] { ContainerReader(path, ContainerKind::mesh); }),
                HasSubstr("wrong magic"));
    path = write_sample(dir);
    patch_byte(path, 8, 9); // version field
    EXPECT_THAT(test::input_error_of([&] { ContainerReader(path, ContainerKind::mesh); }),
                HasSubstr("format version 9"));
    std::ofstream(dir / "text.cwm") << "hello";
    EXPECT_THAT(
        test::input_error_of([&] { ContainerReader(dir / "text.cwm", ContainerKind::mesh); }),
        HasSubstr("truncated"));
}

TEST(Container, RefusesTruncationAndCorruption) {
    auto dir = test::scratch_dir("container_truncated");
    auto path = write_sample(dir);
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, size - 5);
    EXPECT_THAT(test::input_error_of([&] { ContainerReader(path, ContainerKind::mesh); }),
                HasSubstr("truncated: section"));

    path = write_sample(dir);
    patch_byte(path, static_cast<std::streamoff>(size - 3), 0x55); // inside the last payload
    ContainerReader r(path, ContainerKind::mesh);
    EXPECT_THAT(test::input_error_of([&] { r.verify_all(); }),
                HasSubstr("checksum mismatch in section"));

    path = write_sample(dir);
    patch_byte(path, 64 + 40, 0x7f); // inside the section table
    EXPECT_THAT(test::input_error_of([&] { ContainerReader(path, ContainerKind::mesh); }),
                HasSubstr("section table checksum mismatch"));
}
