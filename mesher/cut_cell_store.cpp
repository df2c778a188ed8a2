#include "mesher/cut_cell_store.hpp"

#include <algorithm>
#include <utility>

namespace cartwheel {

namespace {

/// The items [offset[c], offset[c + 1]) of `items`.
template <class T> std::span<const T>
items_of(const std::vector<T>& items, const std::vector<std::uint32_t>& offset, std::size_t c) {
    return std::span<const T>(items).subspan(offset[c], offset[c + 1] - offset[c]);
}

template <class T> void free_vector(std::vector<T>& v) { std::vector<T>().swap(v); }

} // namespace

template <int Dim> CutCellStore<Dim>::CutCellStore(std::size_t cells)
    : m_cells(cells), m_chunks((cells + chunk_cells - 1) / chunk_cells) {}

template <int Dim> std::size_t CutCellStore<Dim>::chunk_end(std::size_t chunk) const {
    return std::min(m_cells, (chunk + 1) * chunk_cells);
}

template <int Dim> void CutCellStore<Dim>::append(std::size_t chunk, const CutCell<Dim>& cell,
                                                  std::span<const std::int32_t> facets) {
    Chunk& c = m_chunks[chunk];
    for (const FluidRegion<Dim>& r : cell.regions) {
        c.region_volume.push_back(r.volume);
        c.region_centroid.push_back(r.centroid);
        c.region_corners.push_back(r.corners);
    }
    for (const FluidRegion<Dim>& r : cell.slivers) c.sliver_corners.push_back(r.corners);
    c.face_pieces.insert(c.face_pieces.end(), cell.face_pieces.begin(), cell.face_pieces.end());
    for (const WallPiece<Dim>& w : cell.walls) {
        c.walls.push_back({w.area_vector, w.centroid, w.component, w.region});
        c.wall_facets.push_back(w.facet);
        c.wall_regions.push_back(w.region);
    }
    c.facets.insert(c.facets.end(), facets.begin(), facets.end());
    c.corner_inside.push_back(static_cast<std::uint8_t>(cell.corner_inside));
    c.region_offset.push_back(static_cast<std::uint32_t>(c.region_volume.size()));
    c.sliver_offset.push_back(static_cast<std::uint32_t>(c.sliver_corners.size()));
    c.piece_offset.push_back(static_cast<std::uint32_t>(c.face_pieces.size()));
    c.wall_offset.push_back(static_cast<std::uint32_t>(c.walls.size()));
    c.facet_offset.push_back(static_cast<std::uint32_t>(c.facets.size()));
}

template <int Dim> void CutCellStore<Dim>::shrink_chunk(std::size_t chunk) {
    Chunk& c = m_chunks[chunk];
    c.region_offset.shrink_to_fit();
    c.sliver_offset.shrink_to_fit();
    c.piece_offset.shrink_to_fit();
    c.wall_offset.shrink_to_fit();
    c.corner_inside.shrink_to_fit();
    c.region_volume.shrink_to_fit();
    c.region_centroid.shrink_to_fit();
    c.region_corners.shrink_to_fit();
    c.sliver_corners.shrink_to_fit();
    c.face_pieces.shrink_to_fit();
    c.walls.shrink_to_fit();
    c.wall_facets.shrink_to_fit();
    c.wall_regions.shrink_to_fit();
    c.facet_offset.shrink_to_fit();
    c.facets.shrink_to_fit();
}

template <int Dim> StoredCutCell<Dim> CutCellStore<Dim>::cell(std::size_t cell) const {
    const Chunk& c = m_chunks[cell / chunk_cells];
    const std::size_t k = cell % chunk_cells;
    StoredCutCell<Dim> s;
    s.corner_inside = c.corner_inside[k];
    s.region_volume = items_of(c.region_volume, c.region_offset, k);
    s.region_centroid = items_of(c.region_centroid, c.region_offset, k);
    s.region_corners = items_of(c.region_corners, c.region_offset, k);
    s.sliver_corners = items_of(c.sliver_corners, c.sliver_offset, k);
    s.face_pieces = items_of(c.face_pieces, c.piece_offset, k);
    s.walls = items_of(c.walls, c.wall_offset, k);
    s.wall_facets = items_of(c.wall_facets, c.wall_offset, k);
    s.wall_regions = items_of(c.wall_regions, c.wall_offset, k);
    s.facets = items_of(c.facets, c.facet_offset, k);
    return s;
}

template <int Dim>
std::span<const StoredWall<Dim>> CutCellStore<Dim>::walls(std::size_t cell) const {
    const Chunk& c = m_chunks[cell / chunk_cells];
    return items_of(c.walls, c.wall_offset, cell % chunk_cells);
}

template <int Dim> std::size_t CutCellStore<Dim>::wall_count() const {
    std::size_t n = 0;
    for (const Chunk& c : m_chunks) n += c.walls.size();
    return n;
}

template <class T> std::size_t capacity_bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

template <int Dim> std::size_t CutCellStore<Dim>::memory_bytes() const {
    std::size_t bytes = m_chunks.capacity() * sizeof(Chunk);
    for (const Chunk& c : m_chunks)
        bytes += capacity_bytes(c.region_offset) + capacity_bytes(c.sliver_offset) +
                 capacity_bytes(c.piece_offset) + capacity_bytes(c.wall_offset) +
                 capacity_bytes(c.corner_inside) + capacity_bytes(c.region_volume) +
                 capacity_bytes(c.region_centroid) + capacity_bytes(c.region_corners) +
                 capacity_bytes(c.sliver_corners) + capacity_bytes(c.face_pieces) +
                 capacity_bytes(c.walls) + capacity_bytes(c.wall_facets) +
                 capacity_bytes(c.wall_regions) + capacity_bytes(c.facet_offset) +
                 capacity_bytes(c.facets);
    return bytes;
}

template <int Dim> void CutCellStore<Dim>::release_all_but_walls(std::size_t chunk) {
    Chunk& c = m_chunks[chunk];
    free_vector(c.region_offset);
    free_vector(c.sliver_offset);
    free_vector(c.piece_offset);
    free_vector(c.corner_inside);
    free_vector(c.region_volume);
    free_vector(c.region_centroid);
    free_vector(c.region_corners);
    free_vector(c.sliver_corners);
    free_vector(c.face_pieces);
    free_vector(c.facet_offset);
    free_vector(c.facets);
    free_vector(c.wall_facets);
    free_vector(c.wall_regions);
}

template <int Dim> void CutCellStore<Dim>::release_chunk(std::size_t chunk) {
    Chunk released;
    std::swap(released, m_chunks[chunk]);
    free_vector(m_chunks[chunk].region_offset);
    free_vector(m_chunks[chunk].sliver_offset);
    free_vector(m_chunks[chunk].piece_offset);
    free_vector(m_chunks[chunk].wall_offset);
    free_vector(m_chunks[chunk].facet_offset);
}

template class CutCellStore<2>;
template class CutCellStore<3>;

} // namespace cartwheel
