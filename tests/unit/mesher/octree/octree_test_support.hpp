#pragma once
// Helpers of the octree tests: surfaces from shape recipes, brute-force geometry on integer
// boxes, and CGAL's exact facet-box intersection as the reference for facet lists.
#include "common/config/toml_table.hpp"
#include "common/mesh/grid.hpp"
#include "common/shapes/recipe.hpp"
#include "mesher/octree/linear_octree.hpp"
#include "tests/support/fpe.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace cartwheel::test {

/// A surface from recipe text (one TOML document whose root is the recipe).
inline ShapeRecipe recipe(const std::string& text) {
    toml::table doc = TomlTable::parse_text(text, "recipe.toml");
    TomlTable root(doc, "");
    return parse_shape_recipe(root);
}

/// A leaf as a box of integer coordinates at the key space's code level: [lo, hi).
template <int Dim> struct IntBox { std::array<std::uint64_t, Dim> lo{}, hi{}; };

template <int Dim> IntBox<Dim> int_box(const KeySpace<Dim>& keys, const CellKey<Dim>& k) {
    IntBox<Dim> b;
    const int shift = keys.max_level() - k.level;
    for (std::size_t a = 0; a < Dim; ++a) {
        b.lo[a] = std::uint64_t{k.coords[a]} << shift;
        b.hi[a] = b.lo[a] + (std::uint64_t{1} << shift);
    }
    return b;
}

/// The face (2 axis + side of `a`) through which boxes a and b share a face part of positive
/// measure, or -1.
template <int Dim> int shared_face(const IntBox<Dim>& a, const IntBox<Dim>& b) {
    int face = -1;
    for (std::size_t k = 0; k < Dim; ++k) {
        if (a.hi[k] == b.lo[k] || b.hi[k] == a.lo[k]) {
            if (face >= 0) return -1; // touching along two axes: an edge or a vertex
            face = static_cast<int>(2 * k) + (a.hi[k] == b.lo[k] ? 1 : 0);
        } else if (a.hi[k] <= b.lo[k] || b.hi[k] <= a.lo[k]) {
            return -1;
        }
    }
    return face;
}

/// Every pair of leaves sharing a face part (i < j), with the face of i: a sweep over the
/// leaves sorted by their lower x, so that it stays fast on tens of thousands of leaves.
struct FacePair {
    std::size_t i, j;
    int face;
};
template <int Dim> std::vector<FacePair> brute_force_faces(const LinearOctree<Dim>& tree) {
    std::vector<IntBox<Dim>> boxes(tree.size());
    std::vector<std::size_t> order(tree.size());
    for (std::size_t i = 0; i < tree.size(); ++i) {
        boxes[i] = int_box(tree.keys(), tree.key(i));
        order[i] = i;
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return boxes[a].lo[0] < boxes[b].lo[0]; });
    std::vector<FacePair> pairs;
    for (std::size_t u = 0; u < order.size(); ++u)
        for (std::size_t v = u + 1;
             v < order.size() && boxes[order[v]].lo[0] <= boxes[order[u]].hi[0]; ++v) {
            std::size_t i = order[u], j = order[v];
            if (i > j) std::swap(i, j);
            if (const int f = shared_face(boxes[i], boxes[j]); f >= 0) pairs.push_back({i, j, f});
        }
    return pairs;
}

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Exact: does the closed facet touch the closed box (optionally grown by `grow` per side)?
inline bool exact_touches(const std::array<Vec3, 3>& t, const Box<3>& box, double grow = 0.0) {
    FpeTrapsOff traps_off;
    const Kernel::Iso_cuboid_3 cuboid(box.lo.x() - grow, box.lo.y() - grow, box.lo.z() - grow,
                                      box.hi.x() + grow, box.hi.y() + grow, box.hi.z() + grow);
    const Kernel::Triangle_3 tri({t[0].x(), t[0].y(), t[0].z()}, {t[1].x(), t[1].y(), t[1].z()},
                                 {t[2].x(), t[2].y(), t[2].z()});
    return CGAL::do_intersect(tri, cuboid);
}

inline bool exact_touches(const std::array<Vec2, 2>& s, const Box<2>& box, double grow = 0.0) {
    FpeTrapsOff traps_off;
    const Kernel::Iso_rectangle_2 rect(box.lo.x() - grow, box.lo.y() - grow, box.hi.x() + grow,
                                       box.hi.y() + grow);
    const Kernel::Segment_2 seg({s[0].x(), s[0].y()}, {s[1].x(), s[1].y()});
    return CGAL::do_intersect(seg, rect);
}

} // namespace cartwheel::test
