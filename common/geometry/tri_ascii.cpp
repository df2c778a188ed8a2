// ASCII Cart3D .tri reader and writer.
#include "common/geometry/detail/text_scanner.hpp"
#include "common/geometry/detail/tri_detail.hpp"
#include "common/geometry/tri_format.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>

#include <fmt/format.h>

namespace cartwheel {

Triangulation read_tri_ascii(std::string_view text, const std::string& source) {
    detail::TextScanner in(text, source);
    constexpr std::int64_t max_count = std::numeric_limits<std::int32_t>::max();
    const std::int64_t n_verts = in.read_integer("the vertex count", 0, max_count);
    const std::int64_t n_tris = in.read_integer("the triangle count", 0, max_count);
    // The optional third header integer (.triq) must be on the header line: below it, an
    // integer-looking token is the first vertex coordinate.
    std::int64_t n_scalars = 0;
    if (in.token_on_current_line())
        n_scalars = in.read_integer("the scalar count (.triq)", 0, max_count);
    if (in.token_on_current_line())
        in.fail("the header has more than three integers (nVerts nTris [nScalars])");

    Triangulation surface;
    // A corrupt header must not make us reserve gigabytes: a vertex takes at least 6 bytes.
    surface.vertices.reserve(static_cast<std::size_t>(
        std::min<std::int64_t>(n_verts, static_cast<std::int64_t>(text.size() / 6))));
    for (std::int64_t i = 0; i < n_verts; ++i) {
        const double x = in.read_double("coordinate of vertex", i + 1);
        const double y = in.read_double("coordinate of vertex", i + 1);
        const double z = in.read_double("coordinate of vertex", i + 1);
        surface.vertices.emplace_back(x, y, z);
    }
    surface.facets.reserve(static_cast<std::size_t>(
        std::min<std::int64_t>(n_tris, static_cast<std::int64_t>(text.size() / 6))));
    for (std::int64_t t = 0; t < n_tris; ++t) {
        Triangulation::Facet f;
        for (auto& v : f) {
            const std::int64_t index =
                in.read_integer("a vertex index of triangle",
                                std::numeric_limits<std::int64_t>::min(), max_count, t + 1);
            if (index < 1 || index > n_verts)
                in.fail(fmt::format("triangle {}: vertex index {} is out of range 1..{}", t + 1,
                                    index, n_verts));
            v = static_cast<std::int32_t>(index - 1);
        }
        surface.facets.push_back(f);
    }
    std::vector<std::int32_t> tags;
    if (!in.at_end()) {
        tags.reserve(static_cast<std::size_t>(n_tris));
        for (std::int64_t t = 0; t < n_tris; ++t)
            tags.push_back(static_cast<std::int32_t>(in.read_integer(
                "the component tag of triangle", std::numeric_limits<std::int32_t>::min(),
                std::numeric_limits<std::int32_t>::max(), t + 1)));
    } else if (n_scalars > 0) {
        in.fail(fmt::format("the header declares {} scalars per vertex (.triq), but the file "
                            "ends after the triangles",
                            n_scalars));
    }
    for (std::int64_t i = 0; i < n_verts * n_scalars; ++i)
        in.read_double("a scalar value of vertex", i / n_scalars + 1);
    if (!in.at_end()) {
        const std::string_view extra = in.next_token();
        in.fail(fmt::format("unexpected '{}' after the last section", extra));
    }
    detail::assign_components_from_tags(surface, tags);
    return surface;
}

namespace detail {

void write_tri_ascii(std::ostream& out, const Triangulation& surface,
                     const std::vector<std::int32_t>& tags) {
    fmt::memory_buffer buffer;
    auto flush = [&] {
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
    };
    fmt::format_to(std::back_inserter(buffer), "{} {}\n", surface.vertices.size(),
                   surface.facets.size());
    // 17 significant digits: the shortest form that always reads back to the same double.
    for (const Vec3& p : surface.vertices) {
        fmt::format_to(std::back_inserter(buffer), "{:.17g} {:.17g} {:.17g}\n", p.x(), p.y(),
                       p.z());
        if (buffer.size() > (1 << 20)) flush();
    }
    for (const auto& f : surface.facets) {
        fmt::format_to(std::back_inserter(buffer), "{} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
        if (buffer.size() > (1 << 20)) flush();
    }
    for (std::int32_t tag : tags) {
        fmt::format_to(std::back_inserter(buffer), "{}\n", tag);
        if (buffer.size() > (1 << 20)) flush();
    }
    flush();
}

} // namespace detail
} // namespace cartwheel
