#pragma once
// Helpers of the case-file tests: edit the valid 3D case's text and load it from a scratch
// folder (with the surface file it refers to).
#include "common/casefile/case.hpp"

#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>

namespace cartwheel::test {

/// tests/data/casefile.
std::filesystem::path casefile_data();
/// The text of a file.
std::string read_text(const std::filesystem::path& p);
/// The valid case rm1_schedule1.toml with `from` replaced by `to` (`from` must occur once).
std::string edited(const std::string& from, const std::string& to);
/// The same with several replacements, applied in order.
std::string edited(std::initializer_list<std::pair<std::string, std::string>> edits);
/// 1-based line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle);
/// Writes `text` as case.toml (and sting.tri) in build/test-scratch/casefile_<test>; returns
/// the case file's path.
std::filesystem::path write_case(const std::string& test, const std::string& text);

} // namespace cartwheel::test
