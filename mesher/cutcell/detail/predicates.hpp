#pragma once
/// \file
/// Exact predicates of the symbolically perturbed grid (cut_cell.hpp): every grid coordinate c
/// on axis a stands for c + e_a, e_0 >> e_1 >> e_2 > 0 infinitesimal. Each function returns
/// the exact sign (-1 or +1; 0 only where stated) of a polynomial in the input doubles,
/// resolving zeros by the perturbation. CGAL's filtered predicates live in predicates.cpp.

#include "common/core/vec.hpp"

#include <array>

namespace cartwheel::cutcell_detail {

/// Sign of orient2d((s_a, s_b), (t_a, t_b), (c_a + e_a, c_b + e_b)), a != b. Zero only if s and
/// t coincide in the (a, b) projection.
int orient2d_perturbed(const double* s, const double* t, int a, int b, double ca, double cb);

/// Sign of X_b - (c_b + e_b) for X = segment (s, t) intersected with the plane
/// x_a = c_a + e_a; the segment must cross that plane (s_a <= c_a < t_a or t_a <= c_a < s_a).
inline int edge_point_side(const double* s, const double* t, int a, double ca, int b, double cb) {
    const int dir = t[a] > s[a] ? 1 : -1;
    return -dir * orient2d_perturbed(s, t, a, b, ca, cb);
}

/// The vertices of one facet (Dim points).
template <int Dim> using FacetPoints = std::array<Vec<Dim>, Dim>;

/// Sign of the k-th component of the facet's outward normal N (3D: (q - p) x (r - p); 2D:
/// (dy, -dx)). Zero if the facet is parallel to axis k.
template <int Dim> int normal_sign(const FacetPoints<Dim>& f, int k);

/// Sign of ((c + e) - p) . N: +1 if the perturbed grid point is on the fluid side of the
/// facet's hyperplane. Zero only for a zero-area facet.
template <int Dim> int facet_side(const FacetPoints<Dim>& f, const Vec<Dim>& c);

/// Compares, along axis k, where the hyperplanes of facets f1 and f2 cross the perturbed grid
/// line through c (all coordinates but k fixed at c + e): -1 if f1 crosses first (lower
/// coordinate), +1 if later, 0 only if the hyperplanes coincide. Both normals must have a
/// non-zero k component. Interval filter, exact rational fallback.
template <int Dim> int compare_crossings(const FacetPoints<Dim>& f1, const FacetPoints<Dim>& f2,
                                         const Vec<Dim>& c, int k);

/// True if the facet crosses the perturbed grid line through c along axis k (ignoring where
/// along the line).
template <int Dim> bool crosses_line(const FacetPoints<Dim>& f, const Vec<Dim>& c, int k);

/// Sign of X_k - (c_k + e_k) where X is the crossing of the facet's hyperplane with the
/// perturbed grid line through c along k; N_k must be non-zero.
template <int Dim> inline int crossing_side(const FacetPoints<Dim>& f, const Vec<Dim>& c, int k) {
    return -normal_sign<Dim>(f, k) * facet_side<Dim>(f, c);
}

} // namespace cartwheel::cutcell_detail
