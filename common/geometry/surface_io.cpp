// Format detection and dispatch for surface files.
#include "common/geometry/surface_io.hpp"

#include "common/core/error.hpp"
#include "common/geometry/detail/text_scanner.hpp"
#include "common/geometry/polygon_soup_formats.hpp"

#include <array>
#include <cctype>
#include <fstream>

#include <fmt/format.h>

namespace cartwheel {

namespace {

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

bool is_tri_extension(const std::string& ext) {
    constexpr std::array<std::string_view, 8> names{".tri", ".triq", ".lr4", ".lr8",
                                                    ".b4",  ".b8",   ".r4",  ".r8"};
    for (std::string_view name : names)
        if (ext == name) return true;
    return false;
}

/// The first bytes of the file, enough to recognise a format.
std::string file_head(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open for reading", path.string()));
    std::string head(512, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head;
}

SurfaceFormat detect_stl(const std::filesystem::path& path) {
    const std::string bytes = detail::read_file_bytes(path);
    return looks_like_binary_stl(bytes) ? SurfaceFormat::stl_binary : SurfaceFormat::stl_ascii;
}

} // namespace

std::string_view to_string(SurfaceFormat format) {
    switch (format) {
    case SurfaceFormat::tri_ascii:
        return "tri (ascii)";
    case SurfaceFormat::tri_binary:
        return "tri (binary)";
    case SurfaceFormat::stl_ascii:
        return "stl (ascii)";
    case SurfaceFormat::stl_binary:
        return "stl (binary)";
    case SurfaceFormat::off:
        return "off";
    case SurfaceFormat::obj:
        return "obj";
    case SurfaceFormat::ply:
        return "ply";
    }
    return "unknown";
}

SurfaceFormat detect_surface_format(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    const std::string head = file_head(path);
    if (is_tri_extension(ext))
        return looks_like_binary_tri(head) ? SurfaceFormat::tri_binary : SurfaceFormat::tri_ascii;
    if (ext == ".stl") return detect_stl(path);
    if (ext == ".off") return SurfaceFormat::off;
    if (ext == ".obj") return SurfaceFormat::obj;
    if (ext == ".ply") return SurfaceFormat::ply;
    // Unknown extension: recognise the content.
    if (looks_like_binary_tri(head)) return SurfaceFormat::tri_binary;
    detail::TextScanner scan(head, path.string());
    const std::string_view word = scan.next_token();
    if (detail::equal_ignoring_case(word, "solid")) return detect_stl(path);
    if (word.ends_with("OFF")) return SurfaceFormat::off; // OFF, COFF, NOFF, STOFF...
    if (word == "ply") return SurfaceFormat::ply;
    throw InputError(fmt::format("{}: unknown surface format (expected .tri, .triq, .stl, .off, "
                                 ".obj or .ply)",
                                 path.string()));
}

Triangulation read_surface(const std::filesystem::path& path) {
    switch (detect_surface_format(path)) {
    case SurfaceFormat::tri_ascii:
    case SurfaceFormat::tri_binary:
        return read_tri(path);
    case SurfaceFormat::stl_ascii:
    case SurfaceFormat::stl_binary:
        return read_stl(path);
    case SurfaceFormat::off:
    case SurfaceFormat::obj:
    case SurfaceFormat::ply:
        if (!is_polygon_soup_path(path))
            throw InputError(fmt::format("{}: looks like an {} file; CGAL's reader needs the "
                                         "file name to end in .{}",
                                         path.string(), to_string(detect_surface_format(path)),
                                         to_string(detect_surface_format(path))));
        return read_polygon_soup_surface(path);
    }
    throw InputError(fmt::format("{}: unknown surface format", path.string()));
}

void write_surface(const std::filesystem::path& path, const Triangulation& surface,
                   const SurfaceWriteOptions& options) {
    const std::string ext = lower_extension(path);
    if (ext == ".tri")
        write_tri(path, surface, TriWriteOptions{options.tri});
    else if (ext == ".stl")
        write_stl(path, surface, options.stl);
    else if (is_polygon_soup_path(path))
        write_polygon_soup_surface(path, surface);
    else
        throw InputError(fmt::format("{}: cannot write a surface with extension '{}' (use .tri, "
                                     ".stl, .off, .obj or .ply)",
                                     path.string(), ext));
}

} // namespace cartwheel
