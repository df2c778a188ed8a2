#pragma once
/// \file
/// Cart3D `.tri` surface triangulations, ASCII and binary.
///
/// Layout (both encodings): `nVerts nTris [nScalars]`, nVerts vertices (x y z), nTris
/// triangles (three 1-based vertex indices, in the outward orientation of surface.hpp), then an
/// optional component section of nTris integer tags. A third header integer is the per-vertex
/// scalar count of a `.triq` file (a solution on the surface): its nVerts * nScalars values
/// follow the component section; they are checked for presence and count, then discarded
/// (a Triangulation has no place for them, and the mesher does not need them).
///
/// Binary files are Fortran unformatted sequential records, each framed by 4-byte length
/// markers: header, vertices, triangles, [components, [scalars]]. The byte order and the real
/// size (4 or 8 bytes) are detected from the record markers, not from the file name; Cart3D
/// calls the variants `.lr4`/`.lr8` (little-endian) and `.b4`/`.b8` (big-endian). Records
/// over 2 GiB (which gfortran splits into sub-records) are not supported.
///
/// Components: one per distinct tag, in ascending tag order, named "component_<tag>"; a file
/// without a component section has one component, tag 1.

#include "common/geometry/surface.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace cartwheel {

/// The six encodings of a .tri file cartwheel writes.
enum class TriEncoding {
    ascii,
    little_endian_r4, ///< Cart3D .lr4: little-endian, 4-byte reals
    little_endian_r8, ///< Cart3D .lr8
    big_endian_r4,    ///< Cart3D .b4
    big_endian_r8,    ///< Cart3D .b8
};

/// How write_tri encodes the file.
struct TriWriteOptions {
    TriEncoding encoding = TriEncoding::ascii;
};

/// Reads a .tri/.triq file of any encoding (chosen from the content). Throws InputError naming
/// the file, and the line (ASCII) or record (binary), for any inconsistency: bad counts, vertex
/// index 0 or above nVerts (naming the triangle), truncation, trailing data, marker mismatch.
Triangulation read_tri(const std::filesystem::path& path);

/// Parses ASCII .tri text; `source` names it in messages.
Triangulation read_tri_ascii(std::string_view text, const std::string& source);

/// Parses binary .tri bytes (any byte order, 4- or 8-byte reals); `source` names it.
Triangulation read_tri_binary(std::string_view bytes, const std::string& source);

/// True if `bytes` start with a Fortran record marker of a .tri header (8 or 12, either order).
bool looks_like_binary_tri(std::string_view bytes);

/// Writes `surface` through AtomicOutput. Each facet gets its component's tag; throws
/// InputError if two components share a tag (a .tri file could not tell them apart), or if a
/// coordinate does not fit a 4-byte real in the r4 encodings. ASCII reals are written with 17
/// significant digits, so an ASCII or r8 round trip is exact.
void write_tri(const std::filesystem::path& path, const Triangulation& surface,
               const TriWriteOptions& options = {});

} // namespace cartwheel
