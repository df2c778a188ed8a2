#pragma once
// Where tests find their inputs and put their outputs.
#include <filesystem>
#include <string>

namespace cartwheel::test {

/// ../shared (reference data, real files written by other tools); fails the test if absent.
std::filesystem::path shared_dir();
/// tests/data in the source tree (small hand-written files, bad inputs).
std::filesystem::path test_data_dir();
/// The build directory.
std::filesystem::path binary_dir();
/// A fresh, empty scratch directory for one test under build/test-scratch/<name>.
std::filesystem::path scratch_dir(const std::string& name);
/// build/bin/<program>.
std::filesystem::path program(const std::string& name);

} // namespace cartwheel::test
