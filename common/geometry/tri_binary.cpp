// Binary Cart3D .tri: Fortran unformatted sequential records with 4-byte markers.
#include "common/core/error.hpp"
#include "common/geometry/detail/tri_detail.hpp"
#include "common/geometry/tri_format.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <fmt/format.h>

namespace cartwheel {

namespace {

// Byte order is handled by assembling integers from bytes, so the code does not depend on the
// host's byte order.
std::uint32_t load_u32(const char* p, bool big_endian) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
        const auto byte = static_cast<std::uint32_t>(static_cast<unsigned char>(p[i]));
        v |= byte << (big_endian ? 8 * (3 - i) : 8 * i);
    }
    return v;
}

std::uint64_t load_u64(const char* p, bool big_endian) {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) {
        const auto byte = static_cast<std::uint64_t>(static_cast<unsigned char>(p[i]));
        v |= byte << (big_endian ? 8 * (7 - i) : 8 * i);
    }
    return v;
}

void store_u32(std::string& out, std::uint32_t v, bool big_endian) {
    for (int i = 0; i < 4; ++i)
        out.push_back(static_cast<char>((v >> (big_endian ? 8 * (3 - i) : 8 * i)) & 0xffU));
}

void store_u64(std::string& out, std::uint64_t v, bool big_endian) {
    for (int i = 0; i < 8; ++i)
        out.push_back(static_cast<char>((v >> (big_endian ? 8 * (7 - i) : 8 * i)) & 0xffU));
}

/// Walks the records of one file.
class RecordReader {
  public:
    RecordReader(std::string_view bytes, const std::string& source, bool big_endian)
        : m_bytes(bytes), m_source(source), m_big_endian(big_endian) {}

    bool at_end() const { return m_pos == m_bytes.size(); }
    bool big_endian() const { return m_big_endian; }

    /// The payload of the next record; `name` says what it holds, for messages.
    std::string_view next(const std::string& name) {
        ++m_record;
        const std::size_t left = m_bytes.size() - m_pos;
        if (left < 4)
            fail(fmt::format("file ends where record {} ({}) should begin", m_record, name));
        const std::uint32_t raw = load_u32(m_bytes.data() + m_pos, m_big_endian);
        const auto length = static_cast<std::int32_t>(raw);
        if (length < 0)
            fail(fmt::format("record {} ({}) has a negative length marker (a record split "
                             "into sub-records, over 2 GiB, is not supported)",
                             m_record, name));
        const auto size = static_cast<std::size_t>(length);
        if (left < 8 + size)
            fail(fmt::format("file is truncated: record {} ({}) declares {} bytes but only {} "
                             "remain",
                             m_record, name, size, left < 8 ? 0 : left - 8));
        const std::uint32_t trailing = load_u32(m_bytes.data() + m_pos + 4 + size, m_big_endian);
        if (trailing != raw)
            fail(fmt::format("record {} ({}): trailing marker {} does not match the leading "
                             "marker {}",
                             m_record, name, trailing, raw));
        std::string_view payload = m_bytes.substr(m_pos + 4, size);
        m_pos += 8 + size;
        return payload;
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(fmt::format("{}: {}", m_source, message));
    }

    int record() const { return m_record; }

  private:
    std::string_view m_bytes;
    const std::string& m_source;
    bool m_big_endian;
    std::size_t m_pos = 0;
    int m_record = 0;
};

} // namespace

bool looks_like_binary_tri(std::string_view bytes) {
    if (bytes.size() < 4) return false;
    const std::uint32_t le = load_u32(bytes.data(), false);
    const std::uint32_t be = load_u32(bytes.data(), true);
    return le == 8 || le == 12 || be == 8 || be == 12;
}

Triangulation read_tri_binary(std::string_view bytes, const std::string& source) {
    if (!looks_like_binary_tri(bytes))
        throw InputError(fmt::format("{}: not a binary .tri file: the first record marker is "
                                     "neither 8 nor 12 in either byte order",
                                     source));
    const std::uint32_t le = load_u32(bytes.data(), false);
    RecordReader in(bytes, source, !(le == 8 || le == 12));

    const std::string_view header = in.next("header");
    const bool big = in.big_endian();
    const auto n_verts = static_cast<std::int32_t>(load_u32(header.data(), big));
    const auto n_tris = static_cast<std::int32_t>(load_u32(header.data() + 4, big));
    const std::int32_t n_scalars =
        header.size() == 12 ? static_cast<std::int32_t>(load_u32(header.data() + 8, big)) : 0;
    if (n_verts < 0 || n_tris < 0 || n_scalars < 0)
        in.fail(fmt::format("header record holds negative counts ({} vertices, {} triangles, "
                            "{} scalars)",
                            n_verts, n_tris, n_scalars));

    const std::string_view coords = in.next("vertices");
    const std::size_t values = 3 * static_cast<std::size_t>(n_verts);
    int real_bytes = 4;
    if (coords.size() == 8 * values && values > 0)
        real_bytes = 8;
    else if (coords.size() != 4 * values)
        in.fail(fmt::format("record 2 (vertices) has {} bytes; {} vertices need {} (4-byte "
                            "reals) or {} (8-byte reals)",
                            coords.size(), n_verts, 4 * values, 8 * values));
    Triangulation surface;
    surface.vertices.resize(static_cast<std::size_t>(n_verts));
    for (std::size_t i = 0; i < values; ++i) {
        const char* p = coords.data() + i * static_cast<std::size_t>(real_bytes);
        const double x = real_bytes == 8
                             ? std::bit_cast<double>(load_u64(p, big))
                             : static_cast<double>(std::bit_cast<float>(load_u32(p, big)));
        surface.vertices[i / 3][static_cast<Eigen::Index>(i % 3)] = x;
    }

    const std::string_view triangles = in.next("triangles");
    if (triangles.size() != 12 * static_cast<std::size_t>(n_tris))
        in.fail(fmt::format("record 3 (triangles) has {} bytes; {} triangles need {}",
                            triangles.size(), n_tris, 12 * static_cast<std::size_t>(n_tris)));
    surface.facets.resize(static_cast<std::size_t>(n_tris));
    for (std::size_t t = 0; t < surface.facets.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const auto index = static_cast<std::int32_t>(
                load_u32(triangles.data() + 12 * t + 4 * static_cast<std::size_t>(k), big));
            if (index < 1 || index > n_verts)
                in.fail(fmt::format("triangle {}: vertex index {} is out of range 1..{}", t + 1,
                                    index, n_verts));
            surface.facets[t][static_cast<std::size_t>(k)] = index - 1;
        }

    std::vector<std::int32_t> tags;
    if (!in.at_end()) {
        const std::string_view comps = in.next("component tags");
        if (comps.size() != 4 * static_cast<std::size_t>(n_tris))
            in.fail(fmt::format("record 4 (component tags) has {} bytes; {} triangles need {}",
                                comps.size(), n_tris, 4 * static_cast<std::size_t>(n_tris)));
        tags.resize(static_cast<std::size_t>(n_tris));
        for (std::size_t t = 0; t < tags.size(); ++t)
            tags[t] = static_cast<std::int32_t>(load_u32(comps.data() + 4 * t, big));
    } else if (n_scalars > 0) {
        in.fail(fmt::format("the header declares {} scalars per vertex (.triq) but the file "
                            "ends after the triangles",
                            n_scalars));
    }
    if (n_scalars > 0) {
        // Per-vertex solution values of a .triq: checked, then discarded (see tri_format.hpp).
        const std::string_view scalars = in.next("scalars");
        const std::size_t expected = static_cast<std::size_t>(n_verts) *
                                     static_cast<std::size_t>(n_scalars) *
                                     static_cast<std::size_t>(real_bytes);
        if (scalars.size() != expected)
            in.fail(fmt::format("record 5 (scalars) has {} bytes; {} vertices x {} scalars need {}",
                                scalars.size(), n_verts, n_scalars, expected));
    }
    if (!in.at_end())
        in.fail(fmt::format("unexpected data after record {} (the last section)", in.record()));
    detail::assign_components_from_tags(surface, tags);
    return surface;
}

namespace detail {

void write_tri_binary(std::ostream& out, const Triangulation& surface,
                      const std::vector<std::int32_t>& tags, bool big_endian, int real_bytes,
                      const std::string& target) {
    constexpr auto max_record = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
    const std::size_t nv = surface.vertices.size();
    const std::size_t nt = surface.facets.size();
    if (3 * nv * static_cast<std::size_t>(real_bytes) > max_record || 12 * nt > max_record)
        throw InputError(fmt::format("{}: surface too large for single Fortran records "
                                     "(over 2 GiB per record)",
                                     target));
    std::string buffer;
    auto record = [&](std::size_t size, auto&& fill) {
        const auto marker = static_cast<std::uint32_t>(size);
        buffer.clear();
        buffer.reserve(size + 8);
        store_u32(buffer, marker, big_endian);
        fill();
        store_u32(buffer, marker, big_endian);
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    };
    record(8, [&] {
        store_u32(buffer, static_cast<std::uint32_t>(nv), big_endian);
        store_u32(buffer, static_cast<std::uint32_t>(nt), big_endian);
    });
    record(3 * nv * static_cast<std::size_t>(real_bytes), [&] {
        for (std::size_t i = 0; i < nv; ++i)
            for (int d = 0; d < 3; ++d) {
                const double x = surface.vertices[i][d];
                if (real_bytes == 8) {
                    store_u64(buffer, std::bit_cast<std::uint64_t>(x), big_endian);
                    continue;
                }
                // Checked first: converting an out-of-range double to float overflows.
                if (std::isfinite(x) && std::abs(x) > std::numeric_limits<float>::max())
                    throw InputError(fmt::format("{}: vertex {}: coordinate {} does not fit a "
                                                 "4-byte real",
                                                 target, i + 1, x));
                store_u32(buffer, std::bit_cast<std::uint32_t>(static_cast<float>(x)), big_endian);
            }
    });
    record(12 * nt, [&] {
        for (const auto& f : surface.facets)
            for (std::int32_t v : f)
                store_u32(buffer, static_cast<std::uint32_t>(v + 1), big_endian);
    });
    record(4 * nt, [&] {
        for (std::int32_t tag : tags)
            store_u32(buffer, static_cast<std::uint32_t>(tag), big_endian);
    });
}

} // namespace detail
} // namespace cartwheel
