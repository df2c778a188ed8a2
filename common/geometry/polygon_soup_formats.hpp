#pragma once
/// \file
/// OFF, OBJ and PLY surfaces, read and written through CGAL's polygon-soup I/O.
///
/// These formats carry no component tags that CGAL's soup readers expose (OBJ groups and PLY
/// face properties are ignored): a file read here is one component, tag 1, named after the
/// file's stem, and the writers drop component information. Only triangles are accepted: a
/// polygon with more than 3 vertices is an InputError naming it (cartwheel does not
/// triangulate, since splitting a non-planar polygon changes the geometry; triangulate it in
/// the tool that made it).

#include "common/geometry/surface.hpp"

#include <filesystem>

namespace cartwheel {

/// True if the extension of `path` is .off, .obj or .ply (any letter case).
bool is_polygon_soup_path(const std::filesystem::path& path);

/// Reads an OFF, OBJ or PLY file (format from the extension, as CGAL decides). Throws
/// InputError naming the file: unreadable by CGAL, a polygon (numbered from 1 in file order)
/// with other than 3 vertices, a vertex index out of range.
Triangulation read_polygon_soup_surface(const std::filesystem::path& path);

/// Writes the vertices and triangles of `surface` as OFF, OBJ or PLY (from the extension; OFF
/// and OBJ as text with 17 significant digits, PLY binary with 8-byte reals: all exact),
/// through a temporary file renamed into place, so no partial file is left.
void write_polygon_soup_surface(const std::filesystem::path& path, const Triangulation& surface);

} // namespace cartwheel
