#pragma once
/// \file
/// Pieces shared by the ASCII and binary .tri readers and writers. Internal.

#include "common/geometry/surface.hpp"

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace cartwheel::detail {

/// Fills components and facet_component from one tag per facet (ascending tag order, names
/// "component_<tag>"); an empty `tags` means one component, tag 1.
void assign_components_from_tags(Triangulation& surface, const std::vector<std::int32_t>& tags);

/// Per facet, its component's tag; throws InputError naming `target` if two components share
/// a tag, std::invalid_argument if the surface's arrays are inconsistent.
std::vector<std::int32_t> facet_tags_for_writing(const Triangulation& surface,
                                                 const std::string& target);

void write_tri_ascii(std::ostream& out, const Triangulation& surface,
                     const std::vector<std::int32_t>& tags);

/// `real_bytes` is 4 or 8. Throws InputError naming `target` if a coordinate overflows a
/// 4-byte real or a record would exceed 2 GiB.
void write_tri_binary(std::ostream& out, const Triangulation& surface,
                      const std::vector<std::int32_t>& tags, bool big_endian, int real_bytes,
                      const std::string& target);

} // namespace cartwheel::detail
