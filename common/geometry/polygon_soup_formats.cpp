// OFF / OBJ / PLY through CGAL::IO::read_polygon_soup and write_polygon_soup.
#include "common/geometry/polygon_soup_formats.hpp"

#include "common/core/error.hpp"
#include "common/io/atomic_output.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <cctype>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace cartwheel {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Polygon = std::vector<std::size_t>;

/// "off", "obj", "ply" or "" (lower case, as CGAL compares it).
std::string soup_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == "off" || ext == "obj" || ext == "ply" ? ext : std::string();
}

} // namespace

bool is_polygon_soup_path(const std::filesystem::path& path) {
    return !soup_extension(path).empty();
}

Triangulation read_polygon_soup_surface(const std::filesystem::path& path) {
    const std::string format = soup_extension(path);
    if (format.empty())
        throw InputError(fmt::format("{}: not an .off, .obj or .ply file name", path.string()));
    if (!std::filesystem::is_regular_file(path))
        throw InputError(fmt::format("{}: cannot open for reading", path.string()));
    std::vector<Point> points;
    std::vector<Polygon> polygons;
    if (!CGAL::IO::read_polygon_soup(path.string(), points, polygons))
        throw InputError(fmt::format("{}: not a readable {} file (CGAL's reader rejected it)",
                                     path.string(), format));
    Triangulation surface;
    surface.vertices.reserve(points.size());
    for (const Point& p : points) surface.vertices.emplace_back(p.x(), p.y(), p.z());
    surface.facets.reserve(polygons.size());
    for (std::size_t i = 0; i < polygons.size(); ++i) {
        const Polygon& polygon = polygons[i];
        if (polygon.size() != 3)
            throw InputError(fmt::format("{}: polygon {} has {} vertices; only triangles are "
                                         "accepted (triangulate it first)",
                                         path.string(), i + 1, polygon.size()));
        Triangulation::Facet f;
        for (std::size_t k = 0; k < 3; ++k) {
            if (polygon[k] >= points.size())
                throw InputError(fmt::format("{}: polygon {}: vertex index {} (0-based) is out "
                                             "of range: the file has {} vertices",
                                             path.string(), i + 1, polygon[k], points.size()));
            f[k] = static_cast<std::int32_t>(polygon[k]);
        }
        surface.facets.push_back(f);
    }
    if (points.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        throw InputError(fmt::format("{}: too many vertices", path.string()));
    surface.components.push_back(Component{1, path.stem().string()});
    surface.facet_component.assign(surface.facets.size(), 0);
    return surface;
}

void write_polygon_soup_surface(const std::filesystem::path& path, const Triangulation& surface) {
    const std::string format = soup_extension(path);
    if (format.empty())
        throw InputError(fmt::format("{}: not an .off, .obj or .ply file name", path.string()));
    std::vector<Point> points;
    points.reserve(surface.vertices.size());
    for (const Vec3& v : surface.vertices) points.emplace_back(v.x(), v.y(), v.z());
    std::vector<Polygon> polygons;
    polygons.reserve(surface.facets.size());
    for (const auto& f : surface.facets)
        polygons.push_back({static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[1]),
                            static_cast<std::size_t>(f[2])});
    // write_polygon_soup picks the format from the file name's extension, so the temporary
    // file (renamed into place by write_atomically) must end in it too.
    const std::filesystem::path temporary = temporary_path_for(path).string() + "." + format;
    try {
        const bool ok = CGAL::IO::write_polygon_soup(temporary.string(), points, polygons,
                                                     CGAL::parameters::stream_precision(17));
        if (!ok)
            throw InputError(
                fmt::format("{}: CGAL could not write the {} file", path.string(), format));
        rename_into_place(temporary, path);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw;
    }
}

} // namespace cartwheel
