// STL reader and writer (ASCII and binary).
#include "common/geometry/stl_format.hpp"

#include "common/core/error.hpp"
#include "common/geometry/detail/text_scanner.hpp"
#include "common/geometry/surface_cleanup.hpp"
#include "common/io/atomic_output.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace cartwheel {

namespace {

constexpr std::size_t header_bytes = 84;
constexpr std::size_t facet_bytes = 50;

std::uint32_t load_u32_le(const char* p) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= static_cast<std::uint32_t>(static_cast<unsigned char>(p[i])) << (8 * i);
    return v;
}

void store_u32_le(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffU));
}

/// First word of the text, ignoring leading whitespace.
bool starts_with_solid(std::string_view bytes) {
    detail::TextScanner scan(bytes.substr(0, std::min<std::size_t>(bytes.size(), 256)), "");
    return detail::equal_ignoring_case(scan.next_token(), "solid");
}

/// Second line starts with "facet" or "endsolid": an ASCII file that happens to have the
/// size of a binary one.
bool second_line_is_ascii_stl(std::string_view bytes) {
    const std::size_t eol = bytes.find('\n');
    if (eol == std::string_view::npos) return false;
    detail::TextScanner scan(bytes.substr(eol + 1, 256), "");
    const std::string_view word = scan.next_token();
    return detail::equal_ignoring_case(word, "facet") ||
           detail::equal_ignoring_case(word, "endsolid");
}

std::size_t declared_binary_size(std::string_view bytes) {
    if (bytes.size() < header_bytes) return 0;
    return header_bytes + facet_bytes * static_cast<std::size_t>(load_u32_le(bytes.data() + 80));
}

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a);
    const double length = n.norm();
    // isnormal excludes zero and NaN without a signalling comparison.
    return std::isnormal(length) ? Vec3(n / length) : Vec3::Zero();
}

} // namespace

bool looks_like_binary_stl(std::string_view bytes) {
    if (bytes.size() < header_bytes || declared_binary_size(bytes) != bytes.size()) return false;
    return !(starts_with_solid(bytes) && second_line_is_ascii_stl(bytes));
}

Triangulation read_stl_binary(std::string_view bytes, const std::string& source,
                              const std::string& name) {
    if (bytes.size() < header_bytes)
        throw InputError(fmt::format("{}: {} bytes is too short for a binary STL (84-byte header)",
                                     source, bytes.size()));
    const std::size_t count = load_u32_le(bytes.data() + 80);
    const std::size_t expected = declared_binary_size(bytes);
    if (bytes.size() < expected)
        throw InputError(fmt::format("{}: binary STL is truncated: {} triangles need {} bytes, "
                                     "the file has {} (triangle {} is incomplete)",
                                     source, count, expected, bytes.size(),
                                     (bytes.size() - header_bytes) / facet_bytes + 1));
    if (bytes.size() > expected)
        throw InputError(fmt::format("{}: binary STL has {} bytes after its {} triangles", source,
                                     bytes.size() - expected, count));
    Triangulation surface;
    surface.vertices.reserve(3 * count);
    surface.facets.reserve(count);
    for (std::size_t t = 0; t < count; ++t) {
        const char* p = bytes.data() + header_bytes + facet_bytes * t + 12; // skip the normal
        Triangulation::Facet f;
        for (int k = 0; k < 3; ++k) {
            Vec3 v;
            for (int d = 0; d < 3; ++d)
                v[d] = static_cast<double>(std::bit_cast<float>(load_u32_le(p + 12 * k + 4 * d)));
            f[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(surface.vertices.size());
            surface.vertices.push_back(v);
        }
        surface.facets.push_back(f);
    }
    surface.components.push_back(Component{1, name});
    surface.facet_component.assign(count, 0);
    merge_duplicate_vertices(surface);
    return surface;
}

Triangulation read_stl_ascii(std::string_view text, const std::string& source,
                             const std::string& default_name) {
    detail::TextScanner in(text, source);
    Triangulation surface;
    if (in.at_end()) in.fail("empty file");
    std::size_t facet_number = 0;
    while (!in.at_end()) {
        in.expect_keyword("solid");
        std::string name(in.rest_of_line());
        if (name.empty()) name = default_name;
        int component = surface.find_component(name);
        if (component < 0) {
            component = static_cast<int>(surface.components.size());
            surface.components.push_back(Component{component + 1, name});
        }
        for (;;) {
            const std::string_view word = in.next_token();
            if (word.empty()) in.fail(fmt::format("file ends inside solid '{}'", name));
            if (detail::equal_ignoring_case(word, "endsolid")) {
                in.rest_of_line(); // the repeated name, if any
                break;
            }
            if (!detail::equal_ignoring_case(word, "facet"))
                in.fail(fmt::format("expected 'facet' or 'endsolid', found '{}'", word));
            ++facet_number;
            in.expect_keyword("normal");
            for (int d = 0; d < 3; ++d) in.read_double("a normal component");
            in.expect_keyword("outer");
            in.expect_keyword("loop");
            Triangulation::Facet f;
            std::size_t corners = 0;
            for (;;) {
                const std::string_view tag = in.next_token();
                if (detail::equal_ignoring_case(tag, "endloop")) break;
                if (!detail::equal_ignoring_case(tag, "vertex"))
                    in.fail(fmt::format("facet {}: expected 'vertex' or 'endloop', found '{}'",
                                        facet_number, tag));
                const auto number = static_cast<std::int64_t>(facet_number);
                const double x = in.read_double("a coordinate of facet", number);
                const double y = in.read_double("a coordinate of facet", number);
                const double z = in.read_double("a coordinate of facet", number);
                if (corners < 3) f[corners] = static_cast<std::int32_t>(surface.vertices.size());
                surface.vertices.emplace_back(x, y, z);
                ++corners;
            }
            if (corners != 3)
                in.fail(fmt::format("facet {} has {} vertices; STL facets are triangles",
                                    facet_number, corners));
            in.expect_keyword("endfacet");
            surface.facets.push_back(f);
            surface.facet_component.push_back(component);
        }
    }
    merge_duplicate_vertices(surface);
    return surface;
}

Triangulation read_stl(const std::filesystem::path& path) {
    const std::string bytes = detail::read_file_bytes(path);
    const std::string stem = path.stem().string();
    if (looks_like_binary_stl(bytes)) return read_stl_binary(bytes, path.string(), stem);
    if (starts_with_solid(bytes)) {
        try {
            return read_stl_ascii(bytes, path.string(), stem);
        } catch (const InputError& e) {
            // A damaged binary file whose header happens to start with "solid" lands here.
            if (bytes.size() >= header_bytes && !second_line_is_ascii_stl(bytes))
                throw InputError(fmt::format("{} (or, read as binary STL, its size {} does not "
                                             "match the {} bytes its header declares)",
                                             e.what(), bytes.size(), declared_binary_size(bytes)));
            throw;
        }
    }
    return read_stl_binary(bytes, path.string(), stem);
}

void write_stl(const std::filesystem::path& path, const Triangulation& surface,
               StlEncoding encoding) {
    if (surface.facet_component.size() != surface.facets.size())
        throw std::invalid_argument(
            fmt::format("{}: facet_component does not match the facets", path.string()));
    AtomicOutput out(path, encoding == StlEncoding::binary);
    if (encoding == StlEncoding::binary) {
        if (surface.facets.size() > std::numeric_limits<std::uint32_t>::max())
            throw InputError(fmt::format("{}: too many triangles for binary STL", path.string()));
        std::string buffer(80, '\0');
        const std::string_view banner = "binary STL written by cartwheel"; // not "solid..."
        buffer.replace(0, banner.size(), banner);
        store_u32_le(buffer, static_cast<std::uint32_t>(surface.facets.size()));
        auto put = [&](double x, std::size_t facet) {
            if (std::isfinite(x) && std::abs(x) > std::numeric_limits<float>::max())
                throw InputError(fmt::format("{}: triangle {}: coordinate {} does not fit a "
                                             "4-byte real",
                                             path.string(), facet + 1, x));
            store_u32_le(buffer, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
        };
        for (std::size_t t = 0; t < surface.facets.size(); ++t) {
            const auto& f = surface.facets[t];
            const Vec3 &a = surface.vertices[f[0]], &b = surface.vertices[f[1]],
                       &c = surface.vertices[f[2]];
            const Vec3 n = unit_normal(a, b, c);
            for (const Vec3* p : {&n, &a, &b, &c})
                for (int d = 0; d < 3; ++d) put((*p)[d], t);
            buffer.append(2, '\0');
            if (buffer.size() > (1 << 20)) {
                out.stream().write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
                buffer.clear();
            }
        }
        out.stream().write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        out.commit();
        return;
    }
    fmt::memory_buffer buffer;
    auto flush = [&] {
        out.stream().write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
    };
    for (std::size_t c = 0; c < surface.components.size(); ++c) {
        const std::string& name = surface.components[c].name;
        if (name.find_first_of("\r\n") != std::string::npos)
            throw InputError(
                fmt::format("{}: component name '{}' contains a line break", path.string(), name));
        fmt::format_to(std::back_inserter(buffer), "solid {}\n", name);
        for (std::size_t t = 0; t < surface.facets.size(); ++t) {
            if (surface.facet_component[t] != static_cast<std::int32_t>(c)) continue;
            const auto& f = surface.facets[t];
            const Vec3 &a = surface.vertices[f[0]], &b = surface.vertices[f[1]],
                       &cc = surface.vertices[f[2]];
            const Vec3 n = unit_normal(a, b, cc);
            fmt::format_to(std::back_inserter(buffer), "  facet normal {:.9g} {:.9g} {:.9g}\n",
                           n.x(), n.y(), n.z());
            fmt::format_to(std::back_inserter(buffer), "    outer loop\n");
            for (const Vec3* p : {&a, &b, &cc})
                fmt::format_to(std::back_inserter(buffer), "      vertex {:.17g} {:.17g} {:.17g}\n",
                               p->x(), p->y(), p->z());
            fmt::format_to(std::back_inserter(buffer), "    endloop\n  endfacet\n");
            if (buffer.size() > (1 << 20)) flush();
        }
        fmt::format_to(std::back_inserter(buffer), "endsolid {}\n", name);
    }
    flush();
    out.commit();
}

} // namespace cartwheel
