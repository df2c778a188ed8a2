// Small readers shared by the sections, and the [case] section.
#include "common/casefile/readers.hpp"

#include <fmt/format.h>

namespace cartwheel::casefile_detail {

Vec3 read_point(TomlTable& t, std::string_view key, int dim) {
    const std::vector<double> v = t.numbers(key, static_cast<std::size_t>(dim));
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < dim; ++i) p[i] = v[static_cast<std::size_t>(i)];
    return p;
}

Vec3 read_point_or(TomlTable& t, std::string_view key, int dim, const Vec3& fallback) {
    return t.has(key) ? read_point(t, key, dim) : fallback;
}

int read_level(TomlTable& t, std::string_view key, int fallback) {
    return static_cast<int>(t.integer_or(key, fallback, Range::between(0, max_refinement_level)));
}

void exclusive(TomlTable& t, std::string_view first, std::string_view second) {
    if (t.has(first) && t.has(second))
        t.fail(second, fmt::format("give either {} or {}, not both", first, second));
}

CaseInfo read_case_info(TomlTable& t, const std::filesystem::path& file) {
    CaseInfo info;
    info.name = t.string("name");
    if (info.name.empty()) t.fail("name", "must not be empty");
    info.dimension = static_cast<int>(t.integer("dimension", Range::between(2, 3)));
    info.file = std::filesystem::absolute(file).lexically_normal();
    info.folder = info.file.parent_path();
    t.finish();
    return info;
}

} // namespace cartwheel::casefile_detail
