#pragma once
/// \file
/// Internal to mesher/octree (refine.cpp, refine_request.cpp): per-facet data and the
/// curve-ordered cell lists with CSR facet lists that refinement passes between levels.

#include "common/geometry/surface.hpp"
#include "mesher/octree/overlap.hpp"
#include "mesher/octree/refine.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace cartwheel::octree_detail {

/// What refinement needs of each facet: its vertices (read from the surface, which must
/// outlive this), its level (max_level, at least its component's min_level) and unit normal.
template <int Dim> class FacetData {
  public:
    /// Checks the request against the surface (std::invalid_argument) and every component's
    /// level against the key space (InputError naming the component).
    FacetData(const Surface<Dim>& surface, const RefineRequest<Dim>& request,
              const KeySpace<Dim>& keys);
    std::size_t count() const { return m_levels.size(); }
    FacetVertices<Dim> vertices(std::int32_t f) const {
        FacetVertices<Dim> v;
        const auto& facet = m_surface.facets[static_cast<std::size_t>(f)];
        for (std::size_t i = 0; i < Dim; ++i)
            v[i] = m_surface.vertices[static_cast<std::size_t>(facet[i])];
        return v;
    }
    int level(std::int32_t f) const { return m_levels[static_cast<std::size_t>(f)]; }
    /// True if the unit normals of two of `facets` differ by more than the feature angle
    /// (degenerate facets, with no normal, are ignored).
    bool normals_turn(std::span<const std::int32_t> facets) const;

  private:
    const Surface<Dim>& m_surface;
    std::vector<int> m_levels;
    std::vector<Vec<Dim>> m_normals; ///< unit, or zero for a degenerate facet
    double m_cos_angle = 1.0;
};

/// Cells of one level in curve order with their facets: cell i's are
/// facets[offsets[i] .. offsets[i + 1]).
struct CellList {
    std::vector<std::uint64_t> codes;
    std::vector<std::uint64_t> offsets{0};
    std::vector<std::int32_t> facets;

    std::size_t size() const { return codes.size(); }
    std::span<const std::int32_t> facets_of(std::size_t i) const {
        return {facets.data() + offsets[i], facets.data() + offsets[i + 1]};
    }
    void push(std::uint64_t code, std::span<const std::int32_t> cell_facets) {
        codes.push_back(code);
        facets.insert(facets.end(), cell_facets.begin(), cell_facets.end());
        offsets.push_back(facets.size());
    }
};

/// What one chunk of a level's cells produces: finished leaves and the next level's cells.
struct ChunkOutput {
    CellList leaves;
    CellList children;
};

/// The `part` lists of all chunks, concatenated in chunk order (in parallel); the chunks'
/// lists are released.
CellList concatenate(std::vector<ChunkOutput>& chunks, CellList ChunkOutput::*part);

/// The leaves of every level merged into one curve-ordered list; `levels` receives each
/// merged leaf's level. Releases `by_level`'s storage as it goes.
CellList merge_levels(std::vector<CellList>& by_level, std::vector<std::uint8_t>& levels);

} // namespace cartwheel::octree_detail
