#pragma once
/// \file
/// Slope limiters for the linear reconstruction v(x) = v_c + phi .* (G (x - x_c)) of the
/// primitive variables (layout and conventions in least_squares.hpp).
///
/// Cell-based limiters (compute_limiters): per cell and per variable, one factor phi in [0, 1],
/// the minimum over the cell's reconstruction points (interior face, domain-box face and wall
/// centroids: every point where the solver reconstructs) of a point factor. At a point,
///   d2 = G (x_point - x_c)               the unlimited increment,
///   d1 = v_max - v_c  if d2 > 0,  v_min - v_c  if d2 < 0,
/// with v_max, v_min over the cell and its face neighbours (the cells of its least-squares
/// stencil). The point factor depends on y = d1 / d2 >= 0 (y = 2 is the uniform-grid value for
/// a linear field in 1D: the neighbour is twice as far as the face):
///   barth_jespersen   min(1, y)                             the largest monotone factor
///   minmod            min(1, y / 2)                         each point may move at most half
///                     way to the neighbourhood extreme; on a uniform grid this is exactly the
///                     classic minmod slope minmod(v_c - v_l, v_r - v_c) / h in 1D
///   van_albada        min(1, vA(y / 2)), vA(r) = (r^2 + r) / (r^2 + 1)   (cell-based variant:
///                     between minmod and Barth-Jespersen, smooth at r = 0; vA(r) <= 2 r keeps
///                     it monotone)
///   venkatakrishnan   min(1, (d1^2 + eps^2 + 2 d1 d2) / (d1^2 + 2 d2^2 + d1 d2 + eps^2)),
///                     eps^2 = (K h)^3, h the largest centroid distance to a
///                     neighbour (the cell size; not volume^(1/Dim), tiny in a cut cell);
///                     differentiable, not strictly monotone (eps^2 lets small oscillations
///                     through: smooth extrema keep second order). The function exceeds 1 exactly
///                     when y > 2; it is clipped.
///   none              1
/// The factor is 1 where d2 = 0 (nothing to limit), 0 at a local extremum (d1 = 0) except for
/// Venkatakrishnan with eps > 0. Barth-Jespersen, minmod, van Albada (and Venkatakrishnan with
/// K = 0) keep every reconstructed point value within [v_min, v_max] (minmod: within half of
/// it). All are invariant under v -> -v; all but Venkatakrishnan (eps^2 is absolute) under
/// v -> a v + b.
/// Linear fields, cells not touching the box or a wall (test_reconstruction figures):
/// - uniform grid: phi = 1 from every limiter;
/// - 2:1 refinement jump: phi = 1 from Barth-Jespersen (each face centroid lies in the convex
///   hull of the stencil's centroids); minmod and van Albada assume the uniform ratio y = 2 and
///   limit there (min phi 0.53 and 0.63 in 3D);
/// - cut cells (centroids away from the Cartesian centres): face points may leave that hull,
///   and every limiter may act; Venkatakrishnan stays near 1 while eps^2 >> d2^2, i.e.
///   K^3 h >> |G|^2 (> 0.99 for K = 5, h = 1/16, |G| ~ 0.1; ~0.8-0.9 for |G| ~ 2).
///
/// Positivity floor (LimiterParameters::positivity_floor, f = 0.5 by default): with every
/// limiter but `none`, the factors of density and pressure are also capped so that their value
/// at every reconstruction point stays >= f times the cell's. (The solver's van Albada limits
/// interior faces edge by edge, without it; its cell factors, and so the floor, act at
/// domain-box faces and walls only.)
///
/// Edge-based van Albada (van_albada_increment) is also provided for a face loop that limits
/// per face instead of per cell; see its comment.

#include "solver/reconstruction/least_squares.hpp"

#include <span>
#include <string_view>
#include <type_traits>

namespace cartwheel {

enum class Limiter { none, venkatakrishnan, van_albada, barth_jespersen, minmod };

/// The limiter called `name` ("none", "venkatakrishnan", "van_albada", "barth_jespersen",
/// "minmod", the case file's spelling). Throws std::invalid_argument naming the valid ones.
Limiter parse_limiter(std::string_view name);

/// The case-file name of `limiter`.
std::string_view limiter_name(Limiter limiter);

/// Parameters of the limiters.
struct LimiterParameters {
    /// Venkatakrishnan's K (>= 0; 0 is the eps = 0 limit). eps^2 = (K h)^3 is an absolute
    /// threshold in the non-dimensional variables (rho, u, p of order 1 in the freestream), so
    /// K trades monotonicity (small K) for accuracy and convergence (large K).
    double venkatakrishnan_k = 5.0;
    /// The positivity floor f in [0, 1): every limiter but `none` also caps the factors of
    /// density and pressure so that their reconstructed values at every point stay >= f times
    /// the cell's (phi <= (1 - f) v_c / |d2| for the most negative increment d2). Eps^2 is
    /// absolute, so where rho or p is small (a base in near-vacuum expansion, a vortex core)
    /// Venkatakrishnan barely limits them, and their undershoots drove the density to zero
    /// behind the RM-1 base at M 3, alpha 8 (divergence at every CFL); f = 0.5 converges it
    /// and moves RM-1's loads at M 1.6 by under 0.2% (docs/solver.md). 0: no floor.
    double positivity_floor = 0.5;
};

/// The point factor of `limiter` (file comment) for `allowed` = |d1| and `extrapolated` = |d2|
/// (both >= 0; d1 taken on the side of d2) and Venkatakrishnan's `eps` = sqrt(eps^2) =
/// (K h)^(3/2) (>= 0; the root, taken once per cell by compute_limiters). In [0, 1]; never
/// divides by zero or overflows (returns 1 when extrapolated <= allowed / 2, where every
/// limiter gives 1).
double point_limiter(Limiter limiter, double allowed, double extrapolated, double eps);

/// Per-cell, per-variable limiter factors phi in [0, 1] (parallel over cells with TBB;
/// independent of the thread count). `values` and `gradients` as given to and returned by
/// compute_gradients; `phi` has level.cell_count() entries, overwritten. `level` must be the
/// level the stencil was built from (its volumes give Venkatakrishnan's h).
/// Throws std::invalid_argument on a size mismatch or K < 0.
template <int Dim>
void compute_limiters(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                      std::type_identity_t<std::span<const PrimitiveVector<Dim>>> values,
                      std::type_identity_t<std::span<const PrimitiveGradient<Dim>>> gradients,
                      Limiter limiter, const LimiterParameters& parameters,
                      std::type_identity_t<std::span<PrimitiveVector<Dim>>> phi);

/// The same from Primitive states.
template <int Dim>
void compute_limiters(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                      std::type_identity_t<std::span<const Primitive<Dim>>> values,
                      std::type_identity_t<std::span<const PrimitiveGradient<Dim>>> gradients,
                      Limiter limiter, const LimiterParameters& parameters,
                      std::type_identity_t<std::span<PrimitiveVector<Dim>>> phi);

/// Limits the gradients in place: row k of each cell's gradient times that cell's phi_k, the
/// factor compute_limiters gives (cell c's factors depend on its own gradient and on its
/// neighbours' values only, so the result is the same). The reconstruction is then
/// v + G_limited offset, without a factor array: the steady solver's cell-based limiters
/// (Venkatakrishnan, Barth-Jespersen, minmod) use this. Same checks as compute_limiters.
template <int Dim>
void limit_gradients(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                     std::type_identity_t<std::span<const PrimitiveVector<Dim>>> values,
                     std::type_identity_t<std::span<PrimitiveGradient<Dim>>> gradients,
                     Limiter limiter, const LimiterParameters& parameters);

/// The limited linear reconstruction at `offset` = x - x_c: v + phi .* (G offset).
template <int Dim> PrimitiveVector<Dim> reconstruct(const PrimitiveVector<Dim>& value,
                                                    const PrimitiveGradient<Dim>& gradient,
                                                    const PrimitiveVector<Dim>& phi,
                                                    const Vec<Dim>& offset) {
    return value + phi.cwiseProduct(gradient * offset);
}

/// Edge-based van Albada, for one variable on one side of a face: the limited increment from
/// the cell value to the face value, given
///   delta_extrapolated = G_c . (x_f - x_c)          (the unlimited gradient increment)
///   delta_central      = t (v_n - v_c), t = (x_f - x_c) . d / |d|^2, d = x_n - x_c
/// (t = 1/2 on a uniform grid: half the jump to the cell across the face). Returns
/// (a (b^2 + eps2) + b (a^2 + eps2)) / (a^2 + b^2 + 2 eps2) for a, b of the same sign, else 0
/// (a, b the two arguments); symmetric in a and b, equal to a when a = b, of the sign of a
/// and b. With eps2 = 0 (the classic form) its magnitude lies between min(|a|, |b|) and
/// 2 min(|a|, |b|), so with t <= 1/2 the face value stays between v_c and v_n; eps2 > 0
/// (e.g. (K h)^3) blends toward the mean (a + b) / 2 where both are small, like
/// Venkatakrishnan's eps, at the price of that bound.
/// A face loop evaluates it for the owner (c = owner, n = neighbour) and for the neighbour
/// (roles swapped), per variable, and adds each result to its cell's value at the face.
double van_albada_increment(double delta_extrapolated, double delta_central, double eps2 = 0.0);

} // namespace cartwheel
