#pragma once
/// \file
/// The per-thread workspace of compute_cut_cell and the steps shared by 2D and 3D: clipping
/// every facet, ordering the crossings on the box lines exactly, the corner status, and the
/// final geometry (divergence theorem over each region's closed boundary). The steps that
/// differ (the topology of the fluid boundary: faces of a polyhedron vs sides of a polygon)
/// are assemble_topology in cut_cell_3d.cpp / cut_cell_2d.cpp.

#include "mesher/cutcell/cut_cell.hpp"
#include "mesher/cutcell/detail/clip.hpp"
#include "mesher/cutcell/detail/face_builder.hpp"

#include <vector>

namespace cartwheel::cutcell_detail {

/// A surface crossing of a box line: wall `wall`'s vertex `vertex` (label facet in 3D, edge
/// in 2D).
struct LineCrossing {
    std::int32_t wall = -1;
    std::int32_t vertex = -1;
};

/// A fluid face piece found by assemble_topology.
template <int Dim> struct PieceWork {
    std::int32_t face = 0;
    double area = 0.0;
    Vec<Dim> centroid = Vec<Dim>::Zero();
    std::int32_t key = -1;
    std::int32_t component = -1;
};

/// Simple union-find over the boundary pieces.
struct UnionFind {
    std::vector<std::int32_t> parent;
    void reset(std::int32_t n) {
        parent.resize(n);
        for (std::int32_t i = 0; i < n; ++i) parent[i] = i;
    }
    std::int32_t add() {
        parent.push_back(static_cast<std::int32_t>(parent.size()));
        return parent.back();
    }
    std::int32_t find(std::int32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    }
    void unite(std::int32_t a, std::int32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b); // smallest id is the root
    }
};

template <int Dim> struct Workspace {
    std::vector<ClippedFacet<Dim>> walls;
    /// Rank of each wall vertex on its box line (crossing vertices only).
    std::vector<std::array<std::int32_t, max_clip_vertices>> ranks;
    std::array<std::vector<LineCrossing>, box_line_count<Dim>> lines;
    std::uint32_t corner_inside = 0;
    bool used_seed = false;
    bool ambiguous_nesting = false;

    FaceBuilder builder;
    UnionFind uf;
    std::vector<std::pair<std::int64_t, std::int32_t>> keys; // scratch for unions
    std::vector<std::int32_t> scratch;                       // scratch, one per wall
    std::vector<std::uint32_t> corner_pairs; // (node, corner) pairs of the 3D face pieces

    // Output of assemble_topology: the component of each wall and piece, and per component
    // the fluid corners. Components are numbered 0 .. component_count - 1.
    std::vector<std::int32_t> wall_component;
    std::vector<PieceWork<Dim>> pieces;
    std::vector<std::uint32_t> component_corners;
    std::int32_t component_count = 0;
};

/// Clips every listed facet (duplicates are not allowed), orders the crossings of every box
/// line and finds the corner status.
template <int Dim> void prepare_cell(const Bounds<Dim>& box, const Surface<Dim>& surface,
                                     std::span<const std::int32_t> facets, bool lo_corner_inside,
                                     Workspace<Dim>& ws);

/// Connected components of the fluid boundary (per dimension).
template <int Dim>
void assemble_topology(const Bounds<Dim>& box, const Surface<Dim>& surface, Workspace<Dim>& ws);

/// Area vector (out of the fluid), centroid, and the two boundary integrals the divergence
/// theorem needs: dot = integral of y . n dA and sq[k] = integral of y_k^2 n_k dA, with
/// y = x - origin.
template <int Dim> struct WallIntegrals {
    Vec<Dim> area_vector = Vec<Dim>::Zero();
    Vec<Dim> centroid = Vec<Dim>::Zero();
    double dot = 0.0;
    Vec<Dim> sq = Vec<Dim>::Zero();
};
WallIntegrals<3> wall_integrals(const ClippedFacet<3>& wall, const Vec3& origin);
WallIntegrals<2> wall_integrals(const ClippedFacet<2>& wall, const Vec2& origin);

/// The line crossed at a crossing vertex label (3D facet label, 2D edge label).
template <int Dim> int crossing_line(const Label& label);

/// Packs a surface edge (v0 < v1) into a junction / union key.
inline std::int64_t edge_key(std::int32_t v0, std::int32_t v1) {
    return (static_cast<std::int64_t>(v0) << 32) | static_cast<std::uint32_t>(v1);
}

/// The thread's workspace (reused between calls: no allocation once warm).
template <int Dim> Workspace<Dim>& thread_workspace();

} // namespace cartwheel::cutcell_detail
