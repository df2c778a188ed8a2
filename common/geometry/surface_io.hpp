#pragma once
/// \file
/// Reading and writing surface triangulations in any supported format: Cart3D .tri (ASCII and
/// the four binary variants), STL (ASCII and binary), OFF, OBJ, PLY. The format-specific
/// functions (and what each format keeps: components, precision) are in tri_format.hpp,
/// stl_format.hpp and polygon_soup_formats.hpp.

#include "common/geometry/stl_format.hpp"
#include "common/geometry/surface.hpp"
#include "common/geometry/tri_format.hpp"

#include <filesystem>
#include <string_view>

namespace cartwheel {

enum class SurfaceFormat { tri_ascii, tri_binary, stl_ascii, stl_binary, off, obj, ply };

/// Lower-case name of a format for messages ("tri (binary)", "stl (ascii)", "off", ...).
std::string_view to_string(SurfaceFormat format);

/// The format of the file at `path`, from its extension and content: .tri/.triq (and Cart3D's
/// .lr4/.lr8/.b4/.b8/.r4/.r8) are .tri, ASCII or binary by the first record marker; .stl is
/// ASCII or binary by its size and first word; .off/.obj/.ply by the extension. A file with
/// another extension is recognised by content (binary .tri markers, "solid", "OFF", "ply").
/// Throws InputError naming the file if it cannot be read or its format is not recognised.
SurfaceFormat detect_surface_format(const std::filesystem::path& path);

/// Reads the surface at `path` in whatever format detect_surface_format finds. Throws
/// InputError (one line, naming the file) for any defect of the file; the surface is not
/// checked for validity (see checks.hpp).
Triangulation read_surface(const std::filesystem::path& path);

/// Encodings for the formats that have several.
struct SurfaceWriteOptions {
    TriEncoding tri = TriEncoding::ascii;
    StlEncoding stl = StlEncoding::ascii;
};

/// Writes `surface` to `path` in the format its extension names (.tri, .stl, .off, .obj,
/// .ply; anything else, .triq included, is an InputError), through a temporary file renamed
/// into place.
void write_surface(const std::filesystem::path& path, const Triangulation& surface,
                   const SurfaceWriteOptions& options = {});

} // namespace cartwheel
