#pragma once
// Case files for the mesher's tests, written from text into a scratch folder.
#include "common/casefile/case.hpp"
#include "tests/support/test_paths.hpp"

#include <fstream>
#include <string>

namespace cartwheel::test {

/// `[freestream]` and `[reference]` every mesher test case shares.
inline const char* mesh_case_tail = R"(
[freestream]
mach = 0.5

[reference]
length = 1.0
area = 1.0
moment_centre = [0.0, 0.0, 0.0]
)";

/// Writes `text` (plus mesh_case_tail unless it has a [freestream]) as case.toml in a fresh
/// scratch folder `name`, copying `files` (paths relative to tests/data or absolute) beside it,
/// and loads it.
inline Case mesh_case(const std::string& name, const std::string& text,
                      const std::vector<std::filesystem::path>& files = {}) {
    const std::filesystem::path dir = scratch_dir(name);
    for (const auto& f : files) {
        const std::filesystem::path from = f.is_absolute() ? f : test_data_dir() / f;
        std::filesystem::copy_file(from, dir / from.filename());
    }
    std::ofstream(dir / "case.toml")
        << text << (text.find("[freestream]") == std::string::npos ? mesh_case_tail : "");
    return load_case(dir / "case.toml");
}

} // namespace cartwheel::test

namespace cartwheel::test {

/// The [domain] of a 3D test case (TOML arrays as text).
struct TestDomain {
    std::string lo = "[-2.0, -2.0, -2.0]";
    std::string hi = "[2.0, 2.0, 2.0]";
    std::string root_cells = "[1, 1, 1]";
};

/// A 3D case named `name` (its scratch folder too) with `geometry` (the [[geometry.part]]
/// tables and any [geometry.component.*] settings) refined to `max_level` in `domain`.
inline Case mesh_case_3d(const std::string& name, int max_level, const std::string& geometry,
                         const TestDomain& domain = {},
                         const std::vector<std::filesystem::path>& files = {}) {
    const std::string text = "[case]\nname = \"" + name + "\"\ndimension = 3\n[geometry]\n" +
                             "max_level = " + std::to_string(max_level) + "\n" + geometry +
                             "\n[domain]\nlo = " + domain.lo + "\nhi = " + domain.hi +
                             "\nroot_cells = " + domain.root_cells + "\n";
    return mesh_case(name, text, files);
}

} // namespace cartwheel::test
