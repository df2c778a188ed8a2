// Per-facet data and cell-list plumbing of the refinement (see refine_detail.hpp).
#include "mesher/octree/refine_detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

namespace cartwheel::octree_detail {

template <int Dim>
FacetData<Dim>::FacetData(const Surface<Dim>& surface, const RefineRequest<Dim>& request,
                          const KeySpace<Dim>& keys)
    : m_surface(surface) {
    const std::size_t n = surface.facet_count();
    if (request.facet_max_level.size() != n)
        throw std::invalid_argument(fmt::format("build_octree: {} facet levels for {} facets",
                                                request.facet_max_level.size(), n));
    if (!request.component_min_level.empty() &&
        request.component_min_level.size() != surface.components.size())
        throw std::invalid_argument(
            "build_octree: component_min_level does not match the components");
    if (!(request.feature_angle_deg > 0.0 && request.feature_angle_deg < 180.0))
        throw std::invalid_argument("build_octree: feature_angle_deg must be in (0, 180)");
    m_cos_angle = std::cos(request.feature_angle_deg * std::numbers::pi / 180.0);

    // Checked once per component so that a message names the component.
    std::vector<int> component_level(surface.components.size(), -1);
    m_levels.resize(n);
    m_normals.resize(n);
    for (std::size_t f = 0; f < n; ++f) {
        const auto c = static_cast<std::size_t>(surface.facet_component[f]);
        int level = request.facet_max_level[f];
        if (level < 0) throw std::invalid_argument("build_octree: negative facet level");
        if (!request.component_min_level.empty())
            level = std::max(level, request.component_min_level[c]);
        m_levels[f] = level;
        component_level[c] = std::max(component_level[c], level);
    }
    for (std::size_t c = 0; c < component_level.size(); ++c)
        if (component_level[c] >= 0)
            keys.check_level(component_level[c], fmt::format("geometry.component.{}.max_level",
                                                             surface.components[c].name));
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t f) {
        const FacetVertices<Dim> v = vertices(static_cast<std::int32_t>(f));
        Vec<Dim> normal;
        if constexpr (Dim == 3)
            normal = (v[1] - v[0]).cross(v[2] - v[0]);
        else
            normal = Vec2(v[1].y() - v[0].y(), v[0].x() - v[1].x());
        const double length = normal.norm();
        m_normals[f] = length > 0.0 ? Vec<Dim>(normal / length) : Vec<Dim>::Zero();
    });
}

template <int Dim> bool FacetData<Dim>::normals_turn(std::span<const std::int32_t> facets) const {
    for (std::size_t i = 0; i < facets.size(); ++i) {
        const Vec<Dim>& a = m_normals[static_cast<std::size_t>(facets[i])];
        if (a.isZero()) continue;
        for (std::size_t j = i + 1; j < facets.size(); ++j) {
            const Vec<Dim>& b = m_normals[static_cast<std::size_t>(facets[j])];
            if (!b.isZero() && a.dot(b) < m_cos_angle) return true;
        }
    }
    return false;
}

CellList concatenate(std::vector<ChunkOutput>& chunks, CellList ChunkOutput::*part) {
    std::vector<std::size_t> cell_start(chunks.size() + 1, 0), facet_start(chunks.size() + 1, 0);
    for (std::size_t p = 0; p < chunks.size(); ++p) {
        cell_start[p + 1] = cell_start[p] + (chunks[p].*part).size();
        facet_start[p + 1] = facet_start[p] + (chunks[p].*part).facets.size();
    }
    CellList out;
    out.codes.resize(cell_start.back());
    out.offsets.resize(cell_start.back() + 1);
    out.offsets[0] = 0;
    out.facets.resize(facet_start.back());
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t p) {
        CellList& in = chunks[p].*part;
        std::copy(in.codes.begin(), in.codes.end(),
                  out.codes.begin() + static_cast<std::ptrdiff_t>(cell_start[p]));
        for (std::size_t i = 0; i < in.size(); ++i)
            out.offsets[cell_start[p] + i + 1] = facet_start[p] + in.offsets[i + 1];
        std::copy(in.facets.begin(), in.facets.end(),
                  out.facets.begin() + static_cast<std::ptrdiff_t>(facet_start[p]));
        in = CellList{};
    });
    return out;
}

CellList merge_levels(std::vector<CellList>& by_level, std::vector<std::uint8_t>& levels) {
    std::size_t cells = 0, facets = 0;
    for (const CellList& l : by_level) {
        cells += l.size();
        facets += l.facets.size();
    }
    CellList out;
    out.codes.reserve(cells);
    out.offsets.reserve(cells + 1);
    out.facets.reserve(facets);
    levels.clear();
    levels.reserve(cells);
    std::vector<std::size_t> next(by_level.size(), 0);
    // A k-way merge over at most one list per level (k <= 33): a linear scan of the heads.
    while (out.codes.size() < cells) {
        std::size_t best = by_level.size();
        for (std::size_t l = 0; l < by_level.size(); ++l)
            if (next[l] < by_level[l].size() &&
                (best == by_level.size() ||
                 by_level[l].codes[next[l]] < by_level[best].codes[next[best]]))
                best = l;
        out.push(by_level[best].codes[next[best]], by_level[best].facets_of(next[best]));
        levels.push_back(static_cast<std::uint8_t>(best));
        ++next[best];
    }
    by_level.clear();
    return out;
}

template class FacetData<2>;
template class FacetData<3>;

} // namespace cartwheel::octree_detail
