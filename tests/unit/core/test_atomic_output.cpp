#include "common/io/atomic_output.hpp"

#include "tests/support/test_paths.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

using namespace cartwheel;

namespace {
std::string contents(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
std::size_t files_in(const std::filesystem::path& dir) {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}
} // namespace

TEST(AtomicOutput, CommitReplacesTarget) {
    auto dir = test::scratch_dir("atomic_commit");
    std::ofstream(dir / "f.txt") << "old";
    {
        AtomicOutput out(dir / "f.txt", false);
        out.stream() << "new";
        EXPECT_EQ(contents(dir / "f.txt"), "old"); // not visible before commit
        out.commit();
    }
    EXPECT_EQ(contents(dir / "f.txt"), "new");
    EXPECT_EQ(files_in(dir), 1u);
}

TEST(AtomicOutput, UncommittedLeavesNothing) {
    auto dir = test::scratch_dir("atomic_abort");
    try {
        AtomicOutput out(dir / "sub" / "f.bin");
        out.stream() << "partial";
        throw std::runtime_error("writer failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "sub" / "f.bin"));
    EXPECT_EQ(files_in(dir / "sub"), 0u);
}

TEST(AtomicOutput, WriteAtomicallyRemovesTemporaryOnFailure) {
    auto dir = test::scratch_dir("atomic_callback");
    EXPECT_THROW(write_atomically(dir / "x.vtp",
                                  [](const std::filesystem::path& tmp) {
                                      std::ofstream(tmp) << "half";
                                      throw std::runtime_error("boom");
                                  }),
                 std::runtime_error);
    EXPECT_EQ(files_in(dir), 0u);
}
