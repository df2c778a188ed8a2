#include "tests/unit/casefile/case_text.hpp"

#include "tests/support/test_paths.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace cartwheel::test {

std::filesystem::path casefile_data() { return test_data_dir() / "casefile"; }

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    EXPECT_TRUE(in.good()) << "cannot read " << p;
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

namespace {

void replace_once(std::string& text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "not in the base case: " << from;
    if (at == std::string::npos) return;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "ambiguous: " << from;
    text.replace(at, from.size(), to);
}

} // namespace

std::string edited(const std::string& from, const std::string& to) { return edited({{from, to}}); }

std::string edited(std::initializer_list<std::pair<std::string, std::string>> edits) {
    std::string text = read_text(casefile_data() / "rm1_schedule1.toml");
    for (const auto& [from, to] : edits) replace_once(text, from, to);
    return text;
}

int line_of(const std::string& text, const std::string& needle) {
    const std::size_t at = text.find(needle);
    EXPECT_NE(at, std::string::npos) << needle;
    if (at == std::string::npos) return 0;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::filesystem::path write_case(const std::string& test, const std::string& text) {
    const std::filesystem::path dir = scratch_dir("casefile_" + test);
    std::filesystem::copy_file(casefile_data() / "sting.tri", dir / "sting.tri");
    std::ofstream(dir / "case.toml") << text;
    return dir / "case.toml";
}

} // namespace cartwheel::test
