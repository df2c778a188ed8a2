#include "tests/support/test_paths.hpp"

#include <gtest/gtest.h>

namespace cartwheel::test {

std::filesystem::path shared_dir() {
    std::filesystem::path p(CARTWHEEL_SHARED_DIR);
    if (!std::filesystem::is_directory(p))
        ADD_FAILURE() << "shared folder not found at " << p
                      << " (configure with -DCARTWHEEL_SHARED_DIR=...)";
    return p;
}

std::filesystem::path test_data_dir() { return CARTWHEEL_TEST_DATA_DIR; }

std::filesystem::path binary_dir() { return CARTWHEEL_BINARY_DIR; }

std::filesystem::path scratch_dir(const std::string& name) {
    std::filesystem::path p = binary_dir() / "test-scratch" / name;
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

std::filesystem::path program(const std::string& name) { return binary_dir() / "bin" / name; }

} // namespace cartwheel::test
