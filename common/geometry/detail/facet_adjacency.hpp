#pragma once
/// \file
/// Connectivity of facets through their sides, the same code for both dimensions. Internal to
/// the geometry module (checks and repair).
///
/// A *side* of a facet is what it shares with a neighbour: an edge of a triangle (3D; side k
/// of (a, b, c) runs from vertex k to vertex k+1 mod 3) or an end point of a segment (2D; side
/// 0 is where the segment starts, side 1 where it ends). Each use of a side has a direction:
/// in 3D +1 if it runs from the lower to the higher vertex index, in 2D +1 at the start and -1
/// at the end. A closed, consistently oriented surface uses every side exactly twice, in
/// opposite directions; flipping a facet reverses all its directions.

#include "common/core/disjoint_sets.hpp"
#include "common/geometry/surface.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace cartwheel::detail {

struct SideUse {
    std::uint64_t key = 0;  ///< the side's vertices: (min << 32 | max) in 3D, the vertex in 2D
    std::int32_t facet = 0; ///< 0-based facet index
    std::int8_t slot = 0;   ///< which side of the facet (0..Dim-1)
    std::int8_t direction = 0;
};

/// All side uses of a surface, grouped into runs of equal key.
struct SideAdjacency {
    std::vector<SideUse> uses;           ///< sorted by (key, facet, slot)
    std::vector<std::int32_t> run_begin; ///< run r is uses[run_begin[r], run_begin[r + 1])
    std::vector<std::int32_t> side_run;  ///< facet * Dim + slot -> its run

    std::size_t run_count() const { return run_begin.size() - 1; }
    std::span<const SideUse> run(std::int32_t r) const {
        return {uses.data() + run_begin[r],
                static_cast<std::size_t>(run_begin[r + 1] - run_begin[r])};
    }
};

/// Builds the adjacency; vertex indices must be valid (check_structure). O(n log n).
template <int Dim> SideAdjacency build_side_adjacency(const Surface<Dim>& surface);

/// The direction of `slot` of a facet as stored (see the file comment).
template <int Dim> int side_direction(const typename Surface<Dim>::Facet& facet, int slot);

/// Text naming side `slot` of `facet` with 1-based vertex numbers: "edge (88, 91)" (in the
/// facet's own order) or "vertex 88".
template <int Dim> std::string describe_side(const typename Surface<Dim>::Facet& facet, int slot);

/// Shells: facets connected through shared sides (any number of uses), numbered in the order
/// of their lowest facet; each shell's facets in increasing order.
struct ShellPartition {
    std::vector<std::int32_t> facet_shell;
    std::vector<std::vector<std::int32_t>> shell_facets;
};
ShellPartition find_shells(std::size_t facet_count, const SideAdjacency& adjacency);

/// Sorted, distinct component indices of `facets`.
std::vector<std::int32_t> components_of(const std::vector<std::int32_t>& facet_component,
                                        const std::vector<std::int32_t>& facets);

/// Signed volume (area in 2D) enclosed by `facets`, compensated sum about their first vertex.
template <int Dim>
double enclosed_volume_of(const Surface<Dim>& surface, const std::vector<std::int32_t>& facets);

/// "'body'" or "'body', 'cap'": component names for messages.
template <int Dim> std::string quoted_component_names(const Surface<Dim>& surface,
                                                      const std::vector<std::int32_t>& components);

/// "triangle"/"segment" and plurals, for messages.
template <int Dim> constexpr const char* facet_word() { return Dim == 3 ? "triangle" : "segment"; }
template <int Dim> constexpr const char* facets_word() {
    return Dim == 3 ? "triangles" : "segments";
}

/// Throws InputError "<source>: ..." unless every facet has Dim valid vertex indices and a
/// valid component index (the arrays a reader or recipe must produce consistently).
template <int Dim> void check_structure(const Surface<Dim>& surface, const std::string& source);

} // namespace cartwheel::detail
