#pragma once
/// \file
/// The content id of a container computed without writing it.
///
/// A container's content id (common/io/container.hpp) is the FNV-1a 64 digest of its section
/// table: every section's name (32 bytes, NUL-padded), size in bytes (u64) and CRC-32 of the
/// payload, the "meta" section (the metadata as sorted `key=value\n` lines) first when there is
/// metadata, then the sections in the order they were added. ContentIdBuilder takes the same
/// calls as ContainerWriter and returns the id ContainerWriter::write would, so that a mesh
/// assembled from a base and a difference (common/mesh/mesh_difference.hpp) is identified
/// without writing 100 MB. tests/unit/core/test_mesh_difference.cpp checks the two agree.
// TODO(integration): ContainerWriter could expose content_id() itself; this file mirrors
// container.cpp's digest and must change with it.

#include "common/mesh/cartesian_mesh.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace cartwheel {

/// Collects sections as views (the caller keeps the data alive until content_id() returns or
/// the sections are used).
class ContentIdBuilder {
  public:
    struct Section {
        std::string name;
        std::size_t element_size = 1;
        std::span<const std::byte> data;
    };

    void add_bytes(const std::string& name, std::span<const std::byte> bytes,
                   std::size_t element_size = 1);
    template <class T> void add_array(const std::string& name, std::span<const T> values) {
        static_assert(std::is_trivially_copyable_v<T>);
        add_bytes(name, std::as_bytes(values), sizeof(T));
    }
    template <class T> void add_array(const std::string& name, const std::vector<T>& values) {
        add_array(name, std::span<const T>(values));
    }
    void set_metadata(const std::string& key, const std::string& value);

    /// The id ContainerWriter::write would return for the same calls. CRCs in parallel (TBB).
    std::uint64_t content_id() const;

    /// The sections collected, in order, and the metadata (for containers that store them
    /// transformed, such as the compressed literal rows of a mesh difference).
    const std::vector<Section>& sections() const { return m_sections; }
    const std::map<std::string, std::string>& metadata() const { return m_metadata; }

  private:
    std::vector<Section> m_sections;
    std::map<std::string, std::string> m_metadata;
};

/// Sections held in memory by name, read like a ContainerReader (read_mesh_sections takes
/// either): for containers that store a mesh's sections transformed (mesh differences).
class SectionMap {
  public:
    explicit SectionMap(std::filesystem::path path) : m_path(std::move(path)) {}
    void add(const std::string& name, std::vector<std::byte> bytes);
    void set_metadata(const std::string& key, const std::string& value) { m_metadata[key] = value; }

    const std::filesystem::path& path() const { return m_path; }
    bool has(const std::string& name) const { return m_sections.count(name) != 0; }
    std::string metadata(const std::string& key) const;
    /// The bytes of section `name`; throws InputError naming the file if absent.
    const std::vector<std::byte>& bytes(const std::string& name) const;
    /// Section `name` as elements of T; throws InputError if absent or not whole elements.
    template <class T> std::vector<T> array(const std::string& name) const {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::vector<std::byte>& b = bytes(name);
        if (b.size() % sizeof(T) != 0) fail_size(name);
        std::vector<T> out(b.size() / sizeof(T));
        if (!b.empty()) std::memcpy(out.data(), b.data(), b.size());
        return out;
    }

  private:
    [[noreturn]] void fail_size(const std::string& name) const;
    std::filesystem::path m_path;
    std::map<std::string, std::vector<std::byte>> m_sections;
    std::map<std::string, std::string> m_metadata;
};

/// The content id write_mesh(path, mesh) would return (the mesh is not checked).
template <int Dim> std::uint64_t mesh_content_id(const CartesianMesh<Dim>& mesh);

} // namespace cartwheel
