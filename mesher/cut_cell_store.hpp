#pragma once
/// \file
/// The cut-cell results of one mesh build, kept compact for the assembly (docs/mesher.md,
/// steps 4 to 6): what the classification, the control volumes, the faces and the walls read
/// of every CutCell, in flat arrays, without a FluidRegion's per-face apertures and without
/// one heap allocation per cell.
///
/// Cut cells are numbered 0, 1, ... in curve order and stored in fixed chunks of
/// `chunk_cells` consecutive cells, so that each chunk is filled by one thread (the result does
/// not depend on the thread count) and the walls can be moved into the mesh one chunk at a
/// time, each chunk freed as soon as it is consumed.

#include "mesher/cutcell/cut_cell.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace cartwheel {

/// A wall piece as the mesh keeps it (WallPiece without its facet).
template <int Dim> struct StoredWall {
    Vec<Dim> area_vector = Vec<Dim>::Zero(); ///< WallPiece::area_vector
    Vec<Dim> centroid = Vec<Dim>::Zero();    ///< WallPiece::centroid
    std::int32_t component = 0;              ///< WallPiece::component
    std::int32_t region = 0;                 ///< WallPiece::region (owner)
};

/// One stored cut cell: views into its chunk (valid until the chunk is released).
template <int Dim> struct StoredCutCell {
    std::uint32_t corner_inside = 0;               ///< CutCell::corner_inside
    std::span<const double> region_volume;         ///< per region, > 0
    std::span<const Vec<Dim>> region_centroid;     ///< per region, global frame
    std::span<const std::uint32_t> region_corners; ///< per region, FluidRegion::corners
    std::span<const std::uint32_t> sliver_corners; ///< per sliver, FluidRegion::corners
    std::span<const FacePiece<Dim>> face_pieces;   ///< CutCell::face_pieces
    std::span<const StoredWall<Dim>> walls;        ///< CutCell::walls
    std::span<const std::int32_t> wall_facets;     ///< WallPiece::facet of each wall
    std::span<const std::int32_t> wall_regions;    ///< WallPiece::region of each wall
    std::span<const std::int32_t> facets;          ///< the facets touching the cell

    /// Number of fluid regions (control volumes; 0: the cell is solid).
    std::size_t regions() const { return region_volume.size(); }
    /// Number of slivers.
    std::size_t slivers() const { return sliver_corners.size(); }
    /// The view face_fluid_pieces needs.
    CellOwners<Dim> owners() const {
        return {corner_inside, region_corners, sliver_corners, wall_facets, wall_regions};
    }
};

template <int Dim> class CutCellStore {
  public:
    /// Consecutive cut cells per chunk.
    static constexpr std::size_t chunk_cells = 256;

    /// Room for `cells` cut cells, none stored yet.
    explicit CutCellStore(std::size_t cells);

    /// Number of cut cells.
    std::size_t size() const { return m_cells; }
    /// Number of chunks.
    std::size_t chunks() const { return m_chunks.size(); }
    /// Cut cells [first, last) of chunk `chunk`.
    std::size_t chunk_begin(std::size_t chunk) const { return chunk * chunk_cells; }
    std::size_t chunk_end(std::size_t chunk) const;

    /// Appends the result of cut cell chunk_begin(chunk) + (cells stored in that chunk so far)
    /// and the facets it was computed from. Different chunks may be filled concurrently; one
    /// chunk by one thread, in order.
    void append(std::size_t chunk, const CutCell<Dim>& cell, std::span<const std::int32_t> facets);
    /// Gives back a filled chunk's spare capacity.
    void shrink_chunk(std::size_t chunk);

    /// Cut cell `cell` (its chunk must be filled, neither released nor reduced to walls).
    StoredCutCell<Dim> cell(std::size_t cell) const;
    /// The wall pieces of cut cell `cell` (valid until its chunk is released).
    std::span<const StoredWall<Dim>> walls(std::size_t cell) const;

    /// Number of wall pieces stored (all chunks, slivers' included).
    std::size_t wall_count() const;
    /// Bytes held (capacity) by the stored results.
    std::size_t memory_bytes() const;
    /// Frees everything of chunk `chunk` but its wall pieces and their offsets (once its faces
    /// are assembled): cell() is then invalid for its cells, walls() still valid.
    void release_all_but_walls(std::size_t chunk);
    /// Frees chunk `chunk` entirely.
    void release_chunk(std::size_t chunk);

  private:
    /// Per cell, offsets into the chunk's arrays: cell c's items are [offset[c], offset[c+1]).
    struct Chunk {
        std::vector<std::uint32_t> region_offset{0}, sliver_offset{0}, piece_offset{0},
            wall_offset{0}, facet_offset{0};
        std::vector<std::uint8_t> corner_inside;
        std::vector<double> region_volume;
        std::vector<Vec<Dim>> region_centroid;
        std::vector<std::uint32_t> region_corners;
        std::vector<std::uint32_t> sliver_corners;
        std::vector<FacePiece<Dim>> face_pieces;
        std::vector<StoredWall<Dim>> walls;
        std::vector<std::int32_t> wall_facets, wall_regions; ///< freed with the faces' share
        std::vector<std::int32_t> facets;
    };
    std::size_t m_cells = 0;
    std::vector<Chunk> m_chunks;
};

} // namespace cartwheel
