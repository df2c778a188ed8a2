#include "solver/reconstruction/limiters.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cartwheel {

namespace {

constexpr std::size_t cell_grain = 1024;

struct NamedLimiter {
    std::string_view name;
    Limiter limiter;
};
constexpr std::array<NamedLimiter, 5> limiter_names{{{"none", Limiter::none},
                                                     {"venkatakrishnan", Limiter::venkatakrishnan},
                                                     {"van_albada", Limiter::van_albada},
                                                     {"barth_jespersen", Limiter::barth_jespersen},
                                                     {"minmod", Limiter::minmod}}};

// Lets one loop body read either storage of the states.
template <int Dim> const PrimitiveVector<Dim>& as_vector(const PrimitiveVector<Dim>& v) {
    return v;
}
template <int Dim> PrimitiveVector<Dim> as_vector(const Primitive<Dim>& w) {
    return as_primitive_vector<Dim>(w);
}

/// Venkatakrishnan's h: the largest distance from the cell's centroid to a neighbour's, which
/// is the cell size on a uniform grid. Not volume^(1/Dim): a cut cell's fluid volume may be a
/// tiny fraction of its box, and eps would then vanish there, limiting smooth flow along the
/// wall as if it were an extremum. volume^(1/Dim) only for a cell without neighbours.
template <int Dim> double cell_size(const FlowLevel<Dim>& level,
                                    const LeastSquaresStencil<Dim>& stencil, std::size_t c) {
    double h2 = 0.0; // one root for the largest: the root is monotone and correctly rounded
    for (const std::int32_t n : stencil.neighbours(c))
        h2 = std::max(
            h2, (level.centroid[static_cast<std::size_t>(n)] - level.centroid[c]).squaredNorm());
    if (h2 > 0.0) return std::sqrt(h2);
    const double v = std::max(level.volume[c], 0.0);
    return Dim == 2 ? std::sqrt(v) : std::cbrt(v);
}

/// The factors of one cell (file comment of limiters.hpp). Every point factor is non-increasing
/// in |d2| for a fixed d1 (where it is below 1: for y < 2), so the minimum over the points is
/// the factor at the largest increment of each sign: two point factors per variable, not one
/// per point (the points are 6 to 12 per cell in 3D).
/// Then the positivity floor caps density's and pressure's (LimiterParameters): their largest
/// fall may take at most (1 - floor) of the cell's value.
template <int Dim, class Value>
PrimitiveVector<Dim> cell_factors(std::size_t c, const LeastSquaresStencil<Dim>& stencil,
                                  std::span<const Value> values,
                                  const PrimitiveGradient<Dim>& gradient, Limiter limiter,
                                  double eps, double positivity_floor) {
    const PrimitiveVector<Dim> centre = as_vector<Dim>(values[c]);
    PrimitiveVector<Dim> highest = centre;
    PrimitiveVector<Dim> lowest = centre;
    for (const std::int32_t n : stencil.neighbours(c)) {
        const PrimitiveVector<Dim> v = as_vector<Dim>(values[static_cast<std::size_t>(n)]);
        highest = highest.cwiseMax(v);
        lowest = lowest.cwiseMin(v);
    }
    const PrimitiveVector<Dim> room_up = highest - centre;    // >= 0
    const PrimitiveVector<Dim> room_down = centre - lowest;   // >= 0
    PrimitiveVector<Dim> rise = PrimitiveVector<Dim>::Zero(); // the largest increment, >= 0
    PrimitiveVector<Dim> fall = PrimitiveVector<Dim>::Zero(); // the most negative one, <= 0
    for (const Vec<Dim>& offset : stencil.point_offsets(c)) {
        const PrimitiveVector<Dim> increment = gradient * offset;
        rise = rise.cwiseMax(increment);
        fall = fall.cwiseMin(increment);
    }
    PrimitiveVector<Dim> factor = PrimitiveVector<Dim>::Ones();
    for (int k = 0; k < Dim + 2; ++k) {
        if (rise[k] > 0.0) factor[k] = point_limiter(limiter, room_up[k], rise[k], eps);
        if (fall[k] < 0.0)
            factor[k] = std::min(factor[k], point_limiter(limiter, room_down[k], -fall[k], eps));
    }
    if (positivity_floor > 0.0)
        for (const int k : {0, Dim + 1}) // density, pressure
            if (fall[k] < 0.0)
                factor[k] = std::min(factor[k], (1.0 - positivity_floor) * centre[k] / -fall[k]);
    return factor;
}

/// Throws std::invalid_argument unless every array has the stencil's cells and K >= 0.
template <int Dim>
void check_limiter_inputs(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                          std::size_t values, std::size_t gradients, std::size_t outputs,
                          const LimiterParameters& parameters) {
    const std::size_t cells = stencil.cell_count();
    if (level.cell_count() != cells || values != cells || gradients != cells || outputs != cells)
        throw std::invalid_argument(
            "compute_limiters: level, values, gradients and factors must have the " +
            std::to_string(cells) + " cells of the stencil");
    if (!(parameters.venkatakrishnan_k >= 0.0))
        throw std::invalid_argument("compute_limiters: venkatakrishnan_k must be >= 0");
}

/// Calls `use(c, factors of c)` for every cell, in parallel (factors from the cell's own
/// gradient and its neighbours' values).
template <int Dim, class Value, class Use>
void for_each_cell_factors(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                           std::span<const Value> values,
                           std::span<const PrimitiveGradient<Dim>> gradients, Limiter limiter,
                           const LimiterParameters& parameters, Use&& use) {
    const std::size_t cells = stencil.cell_count();
    const double k = limiter == Limiter::venkatakrishnan ? parameters.venkatakrishnan_k : 0.0;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, cell_grain),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t c = range.begin(); c != range.end(); ++c) {
                              const double kh = k * cell_size<Dim>(level, stencil, c);
                              // eps = sqrt((K h)^3)
                              use(c, cell_factors<Dim>(c, stencil, values, gradients[c], limiter,
                                                       kh * std::sqrt(kh),
                                                       parameters.positivity_floor));
                          }
                      });
}

template <int Dim, class Value>
void limiters_of(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                 std::span<const Value> values, std::span<const PrimitiveGradient<Dim>> gradients,
                 Limiter limiter, const LimiterParameters& parameters,
                 std::span<PrimitiveVector<Dim>> phi) {
    check_limiter_inputs<Dim>(level, stencil, values.size(), gradients.size(), phi.size(),
                              parameters);
    if (limiter == Limiter::none) {
        std::fill(phi.begin(), phi.end(), PrimitiveVector<Dim>::Ones());
        return;
    }
    for_each_cell_factors<Dim>(level, stencil, values, gradients, limiter, parameters,
                               [&](std::size_t c, const PrimitiveVector<Dim>& f) { phi[c] = f; });
}

} // namespace

Limiter parse_limiter(std::string_view name) {
    for (const NamedLimiter& entry : limiter_names)
        if (entry.name == name) return entry.limiter;
    std::string valid;
    for (const NamedLimiter& entry : limiter_names)
        valid += (valid.empty() ? "" : ", ") + std::string(entry.name);
    throw std::invalid_argument("unknown limiter '" + std::string(name) + "' (valid: " + valid +
                                ")");
}

std::string_view limiter_name(Limiter limiter) {
    for (const NamedLimiter& entry : limiter_names)
        if (entry.limiter == limiter) return entry.name;
    throw std::invalid_argument("limiter_name: not a Limiter value");
}

double point_limiter(Limiter limiter, double allowed, double extrapolated, double eps) {
    // Every limiter is 1 for y = allowed / extrapolated >= 2; below that, y < 2 and the
    // divisions are safe.
    if (limiter == Limiter::none || !(2.0 * extrapolated > allowed)) return 1.0;
    switch (limiter) {
    case Limiter::barth_jespersen:
        return std::min(1.0, allowed / extrapolated);
    case Limiter::minmod:
        return allowed / (2.0 * extrapolated);
    case Limiter::van_albada: {
        const double r = allowed / (2.0 * extrapolated);
        return (r * r + r) / (r * r + 1.0);
    }
    case Limiter::venkatakrishnan: {
        // Everything scaled by s = b + eps, so nothing overflows and the denominator stays
        // >= 2/3 (b > 0 here).
        const double s = extrapolated + eps;
        const double a = allowed / s, b = extrapolated / s, e = eps / s;
        return std::min(1.0, (a * a + e * e + 2.0 * a * b) / (a * a + 2.0 * b * b + a * b + e * e));
    }
    case Limiter::none:
        break;
    }
    return 1.0;
}

double van_albada_increment(double delta_extrapolated, double delta_central, double eps2) {
    const double a = delta_extrapolated;
    const double b = delta_central;
    if (!((a > 0.0 && b > 0.0) || (a < 0.0 && b < 0.0))) return 0.0;
    // Scaled by s = |a| + |b| + eps against overflow; the denominator is then >= 0.4.
    const double eps = std::sqrt(eps2);
    const double s = std::abs(a) + std::abs(b) + eps;
    const double x = a / s, y = b / s, e2 = (eps / s) * (eps / s);
    return s * (x * (y * y + e2) + y * (x * x + e2)) / (x * x + y * y + 2.0 * e2);
}

template <int Dim>
void compute_limiters(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                      std::type_identity_t<std::span<const PrimitiveVector<Dim>>> values,
                      std::type_identity_t<std::span<const PrimitiveGradient<Dim>>> gradients,
                      Limiter limiter, const LimiterParameters& parameters,
                      std::type_identity_t<std::span<PrimitiveVector<Dim>>> phi) {
    limiters_of<Dim>(level, stencil, values, gradients, limiter, parameters, phi);
}

template <int Dim>
void compute_limiters(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                      std::type_identity_t<std::span<const Primitive<Dim>>> values,
                      std::type_identity_t<std::span<const PrimitiveGradient<Dim>>> gradients,
                      Limiter limiter, const LimiterParameters& parameters,
                      std::type_identity_t<std::span<PrimitiveVector<Dim>>> phi) {
    limiters_of<Dim>(level, stencil, values, gradients, limiter, parameters, phi);
}

template <int Dim>
void limit_gradients(const FlowLevel<Dim>& level, const LeastSquaresStencil<Dim>& stencil,
                     std::type_identity_t<std::span<const PrimitiveVector<Dim>>> values,
                     std::type_identity_t<std::span<PrimitiveGradient<Dim>>> gradients,
                     Limiter limiter, const LimiterParameters& parameters) {
    check_limiter_inputs<Dim>(level, stencil, values.size(), gradients.size(), gradients.size(),
                              parameters);
    if (limiter == Limiter::none) return;
    const std::span<const PrimitiveGradient<Dim>> read(gradients.data(), gradients.size());
    for_each_cell_factors<Dim>(level, stencil, values, read, limiter, parameters,
                               [&](std::size_t c, const PrimitiveVector<Dim>& f) {
                                   gradients[c] = f.asDiagonal() * gradients[c];
                               });
}

template void limit_gradients<2>(const FlowLevel<2>&, const LeastSquaresStencil<2>&,
                                 std::span<const PrimitiveVector<2>>,
                                 std::span<PrimitiveGradient<2>>, Limiter,
                                 const LimiterParameters&);
template void limit_gradients<3>(const FlowLevel<3>&, const LeastSquaresStencil<3>&,
                                 std::span<const PrimitiveVector<3>>,
                                 std::span<PrimitiveGradient<3>>, Limiter,
                                 const LimiterParameters&);

template void compute_limiters<2>(const FlowLevel<2>&, const LeastSquaresStencil<2>&,
                                  std::span<const PrimitiveVector<2>>,
                                  std::span<const PrimitiveGradient<2>>, Limiter,
                                  const LimiterParameters&, std::span<PrimitiveVector<2>>);
template void compute_limiters<3>(const FlowLevel<3>&, const LeastSquaresStencil<3>&,
                                  std::span<const PrimitiveVector<3>>,
                                  std::span<const PrimitiveGradient<3>>, Limiter,
                                  const LimiterParameters&, std::span<PrimitiveVector<3>>);
template void compute_limiters<2>(const FlowLevel<2>&, const LeastSquaresStencil<2>&,
                                  std::span<const Primitive<2>>,
                                  std::span<const PrimitiveGradient<2>>, Limiter,
                                  const LimiterParameters&, std::span<PrimitiveVector<2>>);
template void compute_limiters<3>(const FlowLevel<3>&, const LeastSquaresStencil<3>&,
                                  std::span<const Primitive<3>>,
                                  std::span<const PrimitiveGradient<3>>, Limiter,
                                  const LimiterParameters&, std::span<PrimitiveVector<3>>);

} // namespace cartwheel
