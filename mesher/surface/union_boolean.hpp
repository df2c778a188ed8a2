#pragma once
/// \file
/// Internal to mesher/surface: the dimension-specific half of surface_union (overlap test
/// and Boolean union of shells), implemented with CGAL in union_2d.cpp and union_3d.cpp.
/// No CGAL type appears here.

#include "common/geometry/surface.hpp"
#include "mesher/surface/shells.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace cartwheel::surface_detail {

/// The union of one group of shells.
template <int Dim> struct MergedShells {
    Surface<Dim> surface; ///< the union's boundary, components as in the input
    /// false: the union is not a manifold (shells touch along an edge or at a point) and its
    /// surface is split there, one copy of a contact vertex (3D: and edge) per fluid wedge (3D:
    /// built by exact classification, union_3d.cpp; 2D: CGAL's loops, union_2d.cpp)
    bool manifold = true;
    std::size_t contact_edges = 0;    ///< 3D: edges of more than two faces split
    std::size_t contact_vertices = 0; ///< extra copies of vertices where shells touch
    std::size_t new_vertices = 0;     ///< vertices not at an input vertex (rounded to double)
    /// Per vertex of `surface`: 1 if it is new (rounded to double), 0 if at an input vertex.
    std::vector<char> rounded;
};

/// Overlap tests and unions over the shells of one surface; both refer to shells by index
/// in `shells`. Holds references to `surface` and `shells`, which must outlive it.
template <int Dim> class ShellBoolean {
  public:
    ShellBoolean(const Surface<Dim>& surface, const ShellSet<Dim>& shells);
    ~ShellBoolean();
    ShellBoolean(const ShellBoolean&) = delete;
    ShellBoolean& operator=(const ShellBoolean&) = delete;

    /// True if the closed volumes of shells `a` and `b` share a point: their surfaces meet
    /// (touching counts) or one contains the other. Exact.
    bool overlap(std::int32_t a, std::int32_t b);

    /// The union of the shells in `batches`; the shells of one batch must not overlap each
    /// other (so each batch is a valid, non-self-intersecting operand). Throws InputError if
    /// CGAL finds a self-intersection in an operand.
    MergedShells<Dim> unite(const std::vector<std::vector<std::int32_t>>& batches);

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace cartwheel::surface_detail
