#pragma once
/// \file
/// The geometry subcommands of `mesher`: build a case's surface (`geometry`), read and check
/// any surface file, optionally repairing it (`check`), and build one shape recipe from the
/// command line (`shape`). Each writes its outputs atomically and logs a summary.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cartwheel {

struct GeometryRequest {
    std::filesystem::path case_file;
    std::int64_t step = 0;
    std::optional<std::filesystem::path> output; ///< surface file (3D: .tri/.stl/...)
    std::optional<std::filesystem::path> vtp;    ///< ParaView surface
};
/// `mesher geometry`: assemble, place and check the case's surface at a step.
void run_geometry(const GeometryRequest& request);

struct CheckRequest {
    std::filesystem::path input;
    bool repair = false;
    std::optional<std::filesystem::path> output; ///< the repaired (or re-encoded) surface
    std::optional<std::filesystem::path> vtp;
};
/// `mesher check`: read a surface, repair it if asked, check it.
void run_check(const CheckRequest& request);

struct ShapeRequest {
    std::string kind;
    std::vector<std::string> assignments; ///< "key=value", values in TOML syntax
    std::optional<std::filesystem::path> output;
    std::optional<std::filesystem::path> vtp;
};
/// `mesher shape`: build one recipe given on the command line and check it.
void run_shape(const ShapeRequest& request);

/// The recipe kinds, one per line with a description, for `mesher shape --list`.
std::string shape_kind_list();

/// Turns "key=value" words into a TOML recipe text beginning `shape = "kind"`. A value that is
/// not valid TOML (a bare word such as hemisphere) is taken as a string. Throws InputError for
/// a word without '='.
std::string recipe_text(const std::string& kind, const std::vector<std::string>& assignments);

} // namespace cartwheel
