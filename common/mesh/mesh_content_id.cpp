#include "common/mesh/mesh_content_id.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <zlib.h>

namespace cartwheel {

namespace {

constexpr std::size_t name_size = 32;       // container.cpp: section name field
constexpr std::size_t crc_chunk = 1u << 22; // bytes per parallel CRC piece

/// CRC-32 (zlib) of `data`, in pieces combined with crc32_combine so large sections use
/// every core. Equal to crc32(0, data, size).
std::uint32_t parallel_crc(std::span<const std::byte> data) {
    const std::size_t pieces = (data.size() + crc_chunk - 1) / crc_chunk;
    if (pieces <= 1)
        return static_cast<std::uint32_t>(
            crc32(0, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
    std::vector<uLong> crc(pieces);
    tbb::parallel_for(std::size_t{0}, pieces, [&](std::size_t p) {
        const std::size_t first = p * crc_chunk;
        const std::size_t n = std::min(crc_chunk, data.size() - first);
        crc[p] =
            crc32(0, reinterpret_cast<const Bytef*>(data.data() + first), static_cast<uInt>(n));
    });
    uLong total = crc[0];
    for (std::size_t p = 1; p < pieces; ++p) {
        const std::size_t n = std::min(crc_chunk, data.size() - p * crc_chunk);
        total = crc32_combine(total, crc[p], static_cast<z_off_t>(n));
    }
    return static_cast<std::uint32_t>(total);
}

} // namespace

void ContentIdBuilder::add_bytes(const std::string& name, std::span<const std::byte> bytes,
                                 std::size_t element_size) {
    if (name.empty() || name.size() >= name_size)
        throw std::invalid_argument("container section name must have 1 to 31 characters");
    m_sections.push_back({name, element_size, bytes});
}

void SectionMap::add(const std::string& name, std::vector<std::byte> bytes) {
    m_sections[name] = std::move(bytes);
}

std::string SectionMap::metadata(const std::string& key) const {
    auto it = m_metadata.find(key);
    return it == m_metadata.end() ? std::string() : it->second;
}

const std::vector<std::byte>& SectionMap::bytes(const std::string& name) const {
    auto it = m_sections.find(name);
    if (it == m_sections.end())
        throw InputError(fmt::format("{}: has no section '{}'", m_path.string(), name));
    return it->second;
}

void SectionMap::fail_size(const std::string& name) const {
    throw InputError(fmt::format("{}: section '{}' size is not a whole number of elements",
                                 m_path.string(), name));
}

void ContentIdBuilder::set_metadata(const std::string& key, const std::string& value) {
    m_metadata[key] = value;
}

std::uint64_t ContentIdBuilder::content_id() const {
    std::string meta_text;
    for (const auto& [k, v] : m_metadata) meta_text += k + "=" + v + "\n";
    std::vector<Section> sections;
    if (!m_metadata.empty())
        sections.push_back(
            {"meta", 1, std::as_bytes(std::span(meta_text.data(), meta_text.size()))});
    sections.insert(sections.end(), m_sections.begin(), m_sections.end());

    std::vector<std::uint32_t> crc(sections.size());
    tbb::parallel_for(std::size_t{0}, sections.size(),
                      [&](std::size_t i) { crc[i] = parallel_crc(sections[i].data); });

    std::uint64_t hash = 1469598103934665603ull; // FNV-1a 64, as container.cpp
    auto mix = [&](const void* data, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            hash ^= b[i];
            hash *= 1099511628211ull;
        }
    };
    for (std::size_t i = 0; i < sections.size(); ++i) {
        std::array<char, name_size> name{};
        std::copy(sections[i].name.begin(), sections[i].name.end(), name.begin());
        const std::uint64_t size = sections[i].data.size();
        mix(name.data(), name.size());
        mix(&size, sizeof size);
        mix(&crc[i], sizeof crc[i]);
    }
    return hash;
}

template <int Dim> std::uint64_t mesh_content_id(const CartesianMesh<Dim>& mesh) {
    ContentIdBuilder builder;
    const MeshSections<Dim> sections(mesh);
    sections.add_to(builder);
    return builder.content_id();
}

template std::uint64_t mesh_content_id(const CartesianMesh<2>&);
template std::uint64_t mesh_content_id(const CartesianMesh<3>&);

} // namespace cartwheel
