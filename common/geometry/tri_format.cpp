// Cart3D .tri: encoding detection, components from tags, the writer's entry point.
#include "common/geometry/tri_format.hpp"

#include "common/core/error.hpp"
#include "common/geometry/detail/text_scanner.hpp"
#include "common/geometry/detail/tri_detail.hpp"
#include "common/io/atomic_output.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

namespace cartwheel {

Triangulation read_tri(const std::filesystem::path& path) {
    const std::string bytes = detail::read_file_bytes(path);
    if (looks_like_binary_tri(bytes)) return read_tri_binary(bytes, path.string());
    return read_tri_ascii(bytes, path.string());
}

void write_tri(const std::filesystem::path& path, const Triangulation& surface,
               const TriWriteOptions& options) {
    const std::vector<std::int32_t> tags = detail::facet_tags_for_writing(surface, path.string());
    const bool ascii = options.encoding == TriEncoding::ascii;
    AtomicOutput out(path, !ascii);
    switch (options.encoding) {
    case TriEncoding::ascii:
        detail::write_tri_ascii(out.stream(), surface, tags);
        break;
    case TriEncoding::little_endian_r4:
        detail::write_tri_binary(out.stream(), surface, tags, false, 4, path.string());
        break;
    case TriEncoding::little_endian_r8:
        detail::write_tri_binary(out.stream(), surface, tags, false, 8, path.string());
        break;
    case TriEncoding::big_endian_r4:
        detail::write_tri_binary(out.stream(), surface, tags, true, 4, path.string());
        break;
    case TriEncoding::big_endian_r8:
        detail::write_tri_binary(out.stream(), surface, tags, true, 8, path.string());
        break;
    }
    out.commit();
}

namespace detail {

void assign_components_from_tags(Triangulation& surface, const std::vector<std::int32_t>& tags) {
    surface.components.clear();
    if (tags.empty()) {
        surface.components.push_back(Component{1, "component_1"});
        surface.facet_component.assign(surface.facets.size(), 0);
        return;
    }
    std::vector<std::int32_t> distinct = tags;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    for (std::int32_t tag : distinct)
        surface.components.push_back(Component{tag, fmt::format("component_{}", tag)});
    surface.facet_component.resize(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i)
        surface.facet_component[i] = static_cast<std::int32_t>(
            std::lower_bound(distinct.begin(), distinct.end(), tags[i]) - distinct.begin());
}

std::vector<std::int32_t> facet_tags_for_writing(const Triangulation& surface,
                                                 const std::string& target) {
    if (surface.facet_component.size() != surface.facets.size())
        throw std::invalid_argument(fmt::format("{}: surface has {} facets but {} facet components",
                                                target, surface.facets.size(),
                                                surface.facet_component.size()));
    std::map<std::int32_t, std::size_t> owner;
    for (std::size_t c = 0; c < surface.components.size(); ++c) {
        const auto [it, fresh] = owner.emplace(surface.components[c].tag, c);
        if (!fresh)
            throw InputError(fmt::format(
                "{}: components '{}' and '{}' share tag {}; a .tri file could not tell them "
                "apart",
                target, surface.components[it->second].name, surface.components[c].name,
                surface.components[c].tag));
    }
    std::vector<std::int32_t> tags(surface.facets.size());
    for (std::size_t i = 0; i < tags.size(); ++i) {
        const std::int32_t c = surface.facet_component[i];
        if (c < 0 || static_cast<std::size_t>(c) >= surface.components.size())
            throw std::invalid_argument(fmt::format("{}: facet {} has component index {} of {}",
                                                    target, i + 1, c, surface.components.size()));
        tags[i] = surface.components[static_cast<std::size_t>(c)].tag;
    }
    for (const auto& f : surface.facets)
        for (std::int32_t v : f)
            if (v < 0 || static_cast<std::size_t>(v) >= surface.vertices.size())
                throw std::invalid_argument(
                    fmt::format("{}: vertex index {} out of range", target, v));
    return tags;
}

} // namespace detail
} // namespace cartwheel
