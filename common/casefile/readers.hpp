#pragma once
// Section readers of the case file (internal to common/casefile). Each consumes its table's
// keys and calls finish() on every table it opens; the caller finishes the table it passes.
#include "common/casefile/case.hpp"
#include "common/config/toml_table.hpp"

#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace cartwheel::casefile_detail {

/// A required point or size vector of `dim` numbers, padded to 3 with zeros.
Vec3 read_point(TomlTable& t, std::string_view key, int dim);
/// The same with a fallback when the key is absent.
Vec3 read_point_or(TomlTable& t, std::string_view key, int dim, const Vec3& fallback);
/// A refinement level: integer in [0, max_refinement_level].
int read_level(TomlTable& t, std::string_view key, int fallback);
/// Fails on `second` if both alternative keys are present.
void exclusive(TomlTable& t, std::string_view first, std::string_view second);

CaseInfo read_case_info(TomlTable& table, const std::filesystem::path& file);
GeometrySettings read_geometry(TomlTable& table, const CaseInfo& info);
DomainSettings read_domain(TomlTable& table, int dim);
RefineRegion read_refine_region(TomlTable& table, const DomainSettings& domain, int dim);
Freestream read_freestream(TomlTable& table, int dim);
ReferenceSettings read_reference(TomlTable& table, int dim);

/// What the motion reader needs from the other sections.
struct MotionContext {
    int dimension = 3;
    std::set<std::string> components; ///< every known component name
    std::optional<TimeScale> time_scale;
    std::string time_scale_hint; ///< which keys give the time scale, for messages
};
MotionSettings read_motion(TomlTable& table, const MotionContext& context);

/// `table` is the [time] section if present.
TimeSettings read_time(std::optional<TomlTable>& table, const MotionSettings& motion,
                       const std::optional<TimeScale>& scale, const std::string& scale_hint);
/// `table` is the [solver] section if present.
SolverSettings read_solver(std::optional<TomlTable>& table);
OutputSettings read_output(std::optional<TomlTable>& table, const CaseInfo& info);

} // namespace cartwheel::casefile_detail
