#pragma once
/// \file
/// The boundary representation every stage shares: a surface made of simplices (triangles in
/// 3D, segments in 2D), each carrying the index of the component it belongs to.
///
/// Conventions (owned here):
/// - Orientation: the surface is oriented outward, into the fluid. In 3D a triangle (a, b, c)
///   has normal (b - a) x (c - a) pointing out of the body. In 2D a closed loop around a body
///   runs counter-clockwise, so a segment (a, b) has the outward normal (b - a) turned
///   clockwise: n = (dy, -dx); the body lies to the left of the direction of travel.
/// - Enclosed volume (area in 2D) is the divergence-theorem sum over facets; it is positive for
///   an outward-oriented closed surface.
/// - A *component* is a named group of facets (Cart3D's component / face tag). It carries the
///   per-component settings (loads, refinement level). A component need not be closed on its
///   own (a Cart3D body may be tagged cap/body/base); the closed unit for watertightness and
///   volume is the *shell*, a set of facets connected through shared edges (vertices in 2D).
/// - Vertex indices are 0-based. Units are the case's geometry units.

#include "common/core/vec.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cartwheel {

/// A named group of facets. `tag` is the integer the source file used (Cart3D component
/// number; 1-based by default); `name` defaults to "component_<tag>".
struct Component {
    std::int32_t tag = 1;
    std::string name;
};

/// A surface in Dim dimensions: triangles for Dim == 3, segments for Dim == 2.
template <int Dim> struct Surface {
    using Point = Vec<Dim>;
    using Facet = std::array<std::int32_t, Dim>;

    std::vector<Point> vertices;
    std::vector<Facet> facets;
    /// Per facet: index into `components` (not the tag).
    std::vector<std::int32_t> facet_component;
    std::vector<Component> components;

    std::size_t vertex_count() const { return vertices.size(); }
    std::size_t facet_count() const { return facets.size(); }

    /// Index of the component named `name`, or -1.
    int find_component(const std::string& name) const;

    /// Append `other`, keeping its components as new components (names must stay unique:
    /// an InputError names the clash).
    void append(const Surface& other);
};

using Triangulation = Surface<3>;
using Polyline = Surface<2>;

/// Signed enclosed volume (3D) or area (2D) of the facets whose component index is
/// `component` (all facets if -1), summed with compensated (Neumaier) summation.
template <int Dim> double enclosed_volume(const Surface<Dim>& surface, int component = -1);

/// Axis-aligned bounds of the vertices actually used by facets.
template <int Dim> struct Bounds {
    Vec<Dim> lo;
    Vec<Dim> hi;
};
template <int Dim> Bounds<Dim> bounds(const Surface<Dim>& surface);

} // namespace cartwheel
