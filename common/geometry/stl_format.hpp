#pragma once
/// \file
/// STL surfaces, ASCII and binary.
///
/// STL stores each triangle with its own three points; reading welds exactly equal
/// coordinates (merge_duplicate_vertices) so that the triangles share vertices, which is part
/// of reading STL, not a repair. The facet normals in the file are ignored: the orientation is
/// the vertex order (outward by surface.hpp's convention). The 2-byte attribute of binary STL
/// is ignored.
///
/// Components: in ASCII STL each `solid NAME ... endsolid` block is a component named NAME
/// (tags 1, 2, ... in order of first appearance; blocks with the same name form one
/// component; an unnamed block takes the file's stem). Binary STL has one component, tag 1,
/// named after the file's stem.

#include "common/geometry/surface.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace cartwheel {

enum class StlEncoding { ascii, binary };

/// Reads an STL file, ASCII or binary (from its content: a binary file's size is exactly
/// 84 + 50 x its triangle count). Throws InputError naming the file and line (ASCII) or
/// triangle (binary) at fault: a facet with other than 3 vertices, truncation, bad numbers.
Triangulation read_stl(const std::filesystem::path& path);

/// Parses ASCII STL text. `source` names it in messages; `default_name` names unnamed solids.
Triangulation read_stl_ascii(std::string_view text, const std::string& source,
                             const std::string& default_name);

/// Parses binary STL bytes into one component called `name`.
Triangulation read_stl_binary(std::string_view bytes, const std::string& source,
                              const std::string& name);

/// True if `bytes` have exactly the size the binary header's triangle count implies, and do
/// not read as ASCII STL (some binary writers start their header with "solid" too).
bool looks_like_binary_stl(std::string_view bytes);

/// Writes `surface` through AtomicOutput. ASCII: one solid per component, named by the
/// component (a name containing a line break is an InputError), reals with 17 digits (exact
/// round trip). Binary: one solid, 4-byte reals (components are lost; a coordinate beyond the
/// 4-byte range is an InputError). Normals are computed from the vertices (zero if degenerate).
void write_stl(const std::filesystem::path& path, const Triangulation& surface,
               StlEncoding encoding = StlEncoding::ascii);

} // namespace cartwheel
