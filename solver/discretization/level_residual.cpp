#include "solver/discretization/level_residual.hpp"

#include "solver/boundary/boundary_states.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cartwheel {

/// Second-order data: the least-squares stencil and per cell the primitive gradients of the
/// last update. With a cell-based limiter the gradients are stored limited (limit_gradients:
/// each row times its factor), so a face value is v + G offset. Van Albada is edge-based: on
/// interior faces it limits each side's increment of the unlimited gradient against the jump
/// across the face (van_albada_increment); at domain-box faces and walls, where there is no
/// cell across, the cell's Venkatakrishnan factors `phi` apply (kept for van Albada only).
template <int Dim> struct LevelResidual<Dim>::Reconstruction {
    Reconstruction(const FlowLevel<Dim>& level, bool edge_limiter)
        : stencil(level), gradient(level.cell_count(), PrimitiveGradient<Dim>::Zero()),
          phi(edge_limiter ? level.cell_count() : 0, PrimitiveVector<Dim>::Ones()) {}
    LeastSquaresStencil<Dim> stencil;
    std::vector<PrimitiveGradient<Dim>> gradient;
    std::vector<PrimitiveVector<Dim>> phi; ///< van Albada's factors at boundaries, else empty
};

template <int Dim>
LevelResidual<Dim>::LevelResidual(const FlowLevel<Dim>& level, const Gas& gas,
                                  const SpatialScheme& scheme, const BoundaryData<Dim>& boundary,
                                  std::size_t cells_per_block)
    : m_level(level), m_gas(gas), m_scheme(scheme), m_boundary(boundary),
      m_blocks(make_cell_blocks(level, cells_per_block)), m_primitive(level.cell_count()),
      m_cut_flux(m_blocks.cut_face.size()), m_wall_flux(level.wall_count()) {
    if (scheme.order == 2 && (level.face_centroid.size() != level.face_count() ||
                              level.boundary_centroid.size() != level.boundary_count() ||
                              level.wall_centroid.size() != level.wall_count()))
        throw std::invalid_argument("LevelResidual: a second-order scheme on a level without "
                                    "its face centroids (release_reconstruction_points)");
    if (scheme.order == 2)
        m_reconstruction =
            std::make_unique<Reconstruction>(level, scheme.limiter == Limiter::van_albada);
}

template <int Dim> LevelResidual<Dim>::~LevelResidual() = default;

template <int Dim> void LevelResidual<Dim>::set_face_motion(FaceMotion<Dim> motion) {
    if (motion.moving() && (motion.face.size() != m_level.face_count() ||
                            motion.boundary.size() != m_level.boundary_count() ||
                            motion.wall.size() != m_level.wall_count()))
        throw std::invalid_argument("LevelResidual::set_face_motion: not this level's pieces");
    m_motion = std::move(motion);
}

template <int Dim>
PrimitiveVector<Dim> LevelResidual<Dim>::face_value(std::size_t cell, const Vec<Dim>& at) const {
    if (!m_reconstruction) return m_primitive[cell];
    const Reconstruction& r = *m_reconstruction;
    const Vec<Dim> offset = at - m_level.centroid[cell];
    if (!r.phi.empty())
        return reconstruct<Dim>(m_primitive[cell], r.gradient[cell], r.phi[cell], offset);
    return m_primitive[cell] + r.gradient[cell] * offset; // gradients stored limited
}

template <int Dim>
PrimitiveVector<Dim> LevelResidual<Dim>::van_albada_face_value(std::size_t cell, std::size_t across,
                                                               const Vec<Dim>& at) const {
    const Vec<Dim> offset = at - m_level.centroid[cell];
    const Vec<Dim> d = m_level.centroid[across] - m_level.centroid[cell];
    const double t = offset.dot(d) / d.squaredNorm();
    const PrimitiveVector<Dim> extrapolated = m_reconstruction->gradient[cell] * offset;
    PrimitiveVector<Dim> v = m_primitive[cell];
    for (int k = 0; k < Dim + 2; ++k)
        v[k] += van_albada_increment(extrapolated[k], t * (m_primitive[across][k] - v[k]));
    return v;
}

template <int Dim> void LevelResidual<Dim>::update_reconstruction_now() {
    if (!m_reconstruction) return;
    Reconstruction& r = *m_reconstruction;
    compute_gradients<Dim>(r.stencil, m_primitive, r.gradient);
    if (m_scheme.limiter == Limiter::none) return;
    LimiterParameters parameters;
    parameters.venkatakrishnan_k = m_scheme.venkatakrishnan_k;
    parameters.positivity_floor = m_scheme.positivity_floor;
    if (m_scheme.limiter == Limiter::van_albada)
        compute_limiters<Dim>(m_level, r.stencil, m_primitive, r.gradient, Limiter::venkatakrishnan,
                              parameters, r.phi);
    else
        limit_gradients<Dim>(m_level, r.stencil, m_primitive, r.gradient, m_scheme.limiter,
                             parameters);
}

template <int Dim>
Primitive<Dim> LevelResidual<Dim>::cell_face_state(std::size_t cell,
                                                   const std::vector<Vec<Dim>>& centroids,
                                                   std::size_t k) const {
    if (!m_reconstruction) return to_primitive<Dim>(m_primitive[cell]);
    return to_primitive<Dim>(positive(cell, face_value(cell, centroids[k])));
}

template <int Dim> PrimitiveVector<Dim>
LevelResidual<Dim>::positive(std::size_t cell, const PrimitiveVector<Dim>& v) const {
    if (!(v[0] > 0.0) || !(v[Dim + 1] > 0.0)) [[unlikely]] {
        m_fallbacks.fetch_add(1, std::memory_order_relaxed);
        return m_primitive[cell];
    }
    return v;
}

template <int Dim> template <class Body>
void LevelResidual<Dim>::with_face_kernel(Body&& body) const {
    auto with_flux = [&]<FaceValues V>() {
        if (m_scheme.flux == FluxScheme::hllc)
            body(FaceKernel<V, FluxScheme::hllc>{});
        else
            body(FaceKernel<V, FluxScheme::van_leer>{});
    };
    if (!m_reconstruction)
        with_flux.template operator()<FaceValues::cell_value>();
    else if (m_scheme.limiter == Limiter::van_albada)
        with_flux.template operator()<FaceValues::van_albada_edge>();
    else
        with_flux.template operator()<FaceValues::limited_gradient>();
}

template <int Dim> template <class Kernel>
void LevelResidual<Dim>::set_interior_states(std::size_t f, FaceStateBatch<Dim>& batch,
                                             std::size_t k) const {
    const FlowLevel<Dim>& L = m_level;
    const auto owner = static_cast<std::size_t>(L.face_cells[f][0]);
    const auto neighbour = static_cast<std::size_t>(L.face_cells[f][1]);
    // Written into the batch as primitive vectors: no Primitive<Dim> in between (6% of an RM-1
    // W-cycle on 2 threads in alternated runs).
    PrimitiveVector<Dim> left, right;
    if constexpr (Kernel::values == FaceValues::cell_value) {
        left = m_primitive[owner];
        right = m_primitive[neighbour];
    } else if constexpr (Kernel::values == FaceValues::van_albada_edge) {
        const Vec<Dim>& x = L.face_centroid[f];
        left = positive(owner, van_albada_face_value(owner, neighbour, x));
        right = positive(neighbour, van_albada_face_value(neighbour, owner, x));
    } else { // gradients stored limited: v + G (x - x_c)
        const Vec<Dim>& x = L.face_centroid[f];
        const auto& gradient = m_reconstruction->gradient;
        left = positive(owner, m_primitive[owner] + gradient[owner] * (x - L.centroid[owner]));
        right = positive(neighbour, m_primitive[neighbour] +
                                        gradient[neighbour] * (x - L.centroid[neighbour]));
    }
    batch.set(k, left, right, L.face_area[f], m_motion.face.empty() ? 0.0 : m_motion.face[f]);
}

template <int Dim> void LevelResidual<Dim>::set_wall_states(std::size_t w,
                                                            FaceStateBatch<Dim>& batch,
                                                            std::size_t k) const {
    const FlowLevel<Dim>& L = m_level;
    const Vec<Dim>& area = L.wall_area[w];
    const double a = area.norm();
    const Primitive<Dim> inside =
        cell_face_state(static_cast<std::size_t>(L.wall_cell[w]), L.wall_centroid, w);
    // A wall piece of zero area carries nothing: its own state on both sides gives zero flux.
    if (m_motion.wall.empty()) {
        const Primitive<Dim> ghost =
            a > 0.0 ? wall_ghost_state<Dim>(inside, area / a, Vec<Dim>::Zero()) : inside;
        batch.set(k, inside, ghost, area, 0.0);
        return;
    }
    // A moving wall: only its normal speed s enters the mirror image, as the velocity s n.
    const double rate = m_motion.wall[w];
    const Primitive<Dim> ghost =
        a > 0.0 ? wall_ghost_state<Dim>(inside, area / a, Vec<Dim>((rate / (a * a)) * area))
                : inside;
    batch.set(k, inside, ghost, area, a > 0.0 ? rate : 0.0);
}

template <int Dim> template <class Kernel>
void LevelResidual<Dim>::compute_batch_fluxes(FaceStateBatch<Dim>& batch) const {
    if constexpr (Kernel::flux == FluxScheme::van_leer) {
        van_leer_face_fluxes(m_gas, batch); // vectorised; needs no unit normal
    } else {
        for (std::size_t k = 0; k < batch.size; ++k) {
            const Vec<Dim> area = batch.area_vector(k);
            const double a = area.norm();
            const State flux = a > 0.0 ? State(a * numerical_flux<Kernel::flux, Dim>(
                                                       m_gas, batch.state(0, k), batch.state(1, k),
                                                       area * (1.0 / a), batch.volume_rate[k] / a))
                                       : State::Zero();
            for (int e = 0; e < Dim + 2; ++e) batch.flux[static_cast<std::size_t>(e)][k] = flux[e];
        }
    }
}

template <int Dim> template <class Kernel, class SetStates, class Use> void
LevelResidual<Dim>::for_batched_fluxes(std::size_t count, SetStates set_states, Use use) const {
    FaceStateBatch<Dim> batch;
    for (std::size_t first = 0; first < count; first += FaceStateBatch<Dim>::capacity) {
        batch.size = std::min(FaceStateBatch<Dim>::capacity, count - first);
        for (std::size_t k = 0; k < batch.size; ++k) set_states(first + k, batch, k);
        compute_batch_fluxes<Kernel>(batch);
        for (std::size_t k = 0; k < batch.size; ++k) use(first + k, batch.flux_of(k));
    }
}

template <int Dim> template <class GhostOf> typename LevelResidual<Dim>::State
LevelResidual<Dim>::ghost_flux(std::size_t cell, const std::vector<Vec<Dim>>& centroids,
                               std::size_t k, const Vec<Dim>& area, double volume_rate,
                               GhostOf ghost_of) const {
    const double a = area.norm();
    if (!(a > 0.0)) return State::Zero(); // a wall piece of zero area carries nothing
    const Vec<Dim> n = area / a;
    const double speed = volume_rate == 0.0 ? 0.0 : volume_rate / a;
    const Primitive<Dim> inside = cell_face_state(cell, centroids, k);
    return a *
           numerical_flux<Dim>(m_scheme.flux, m_gas, inside, ghost_of(inside, n, speed), n, speed);
}

template <int Dim>
typename LevelResidual<Dim>::State LevelResidual<Dim>::boundary_flux(std::size_t b) const {
    const FlowLevel<Dim>& L = m_level;
    const bool symmetry = m_boundary.symmetry[L.boundary_side[b]];
    // A symmetry plane of a moving domain moves with it, like a wall.
    return ghost_flux(static_cast<std::size_t>(L.boundary_cell[b]), L.boundary_centroid, b,
                      L.boundary_area[b], m_motion.boundary.empty() ? 0.0 : m_motion.boundary[b],
                      [&](const Primitive<Dim>& inside, const Vec<Dim>& n, double speed) {
                          return symmetry ? wall_ghost_state<Dim>(inside, n, Vec<Dim>(speed * n))
                                          : farfield_ghost_state<Dim>(
                                                m_gas, inside, m_boundary.freestream, n, speed);
                      });
}

template <int Dim> void LevelResidual<Dim>::residual(const std::vector<State>& q,
                                                     std::vector<State>& r,
                                                     bool update_reconstruction) {
    const std::size_t cells = m_level.cell_count();
    // Chunks of 1024 cells or more: a small coarse level is one task (see multigrid.cpp).
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 1024),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t c = range.begin(); c != range.end(); ++c)
                              m_primitive[c] = as_primitive_vector<Dim>(m_gas.primitive<Dim>(q[c]));
                      });
    if (update_reconstruction) update_reconstruction_now();

    r.resize(cells);
    with_face_kernel([&](auto kernel) { sum_fluxes<decltype(kernel)>(r); });
}

template <int Dim> template <class Kernel>
void LevelResidual<Dim>::sum_fluxes(std::vector<State>& r) {
    const FlowLevel<Dim>& L = m_level;
    const CellBlocks& B = m_blocks;
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, B.cut_face.size(), 256),
        [&](const tbb::blocked_range<std::size_t>& range) {
            for_batched_fluxes<Kernel>(
                range.size(),
                [&](std::size_t i, FaceStateBatch<Dim>& batch, std::size_t k) {
                    set_interior_states<Kernel>(
                        static_cast<std::size_t>(B.cut_face[range.begin() + i]), batch, k);
                },
                [&](std::size_t i, const State& flux) { m_cut_flux[range.begin() + i] = flux; });
        });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, B.count(), 1), [&](const auto& range) {
        for (std::size_t b = range.begin(); b != range.end(); ++b) {
            for (std::size_t c = B.begin(b); c < B.end(b); ++c) r[c].setZero();
            const auto inner = CellBlocks::entries(b, B.inner_first, B.inner);
            for_batched_fluxes<Kernel>(
                inner.size(),
                [&](std::size_t i, FaceStateBatch<Dim>& batch, std::size_t k) {
                    set_interior_states<Kernel>(static_cast<std::size_t>(inner[i]), batch, k);
                },
                [&](std::size_t i, const State& flux) {
                    const auto f = static_cast<std::size_t>(inner[i]);
                    r[static_cast<std::size_t>(L.face_cells[f][0])] += flux;
                    r[static_cast<std::size_t>(L.face_cells[f][1])] -= flux;
                });
            for (const std::int32_t e : CellBlocks::entries(b, B.cut_first, B.cut_side)) {
                const auto k = static_cast<std::size_t>(e) / 2,
                           side = static_cast<std::size_t>(e) % 2;
                const auto f = static_cast<std::size_t>(B.cut_face[k]);
                State& cell = r[static_cast<std::size_t>(L.face_cells[f][side])];
                if (side == 0)
                    cell += m_cut_flux[k];
                else
                    cell -= m_cut_flux[k];
            }
            for (const std::int32_t k : CellBlocks::entries(b, B.boundary_first, B.boundary))
                r[static_cast<std::size_t>(L.boundary_cell[static_cast<std::size_t>(k)])] +=
                    boundary_flux(static_cast<std::size_t>(k));
            const auto walls = CellBlocks::entries(b, B.wall_first, B.wall);
            for_batched_fluxes<Kernel>(
                walls.size(),
                [&](std::size_t i, FaceStateBatch<Dim>& batch, std::size_t k) {
                    set_wall_states(static_cast<std::size_t>(walls[i]), batch, k);
                },
                [&](std::size_t i, const State& flux) {
                    const auto w = static_cast<std::size_t>(walls[i]);
                    m_wall_flux[w] = flux;
                    r[static_cast<std::size_t>(L.wall_cell[w])] += flux;
                });
        }
    });
}

template <int Dim> template <class Visit>
void LevelResidual<Dim>::for_block_face_sides(std::size_t b, Visit visit) const {
    const FlowLevel<Dim>& L = m_level;
    const CellBlocks& B = m_blocks;
    for (const std::int32_t f : CellBlocks::entries(b, B.inner_first, B.inner)) {
        const auto face = static_cast<std::size_t>(f);
        const auto owner = static_cast<std::size_t>(L.face_cells[face][0]);
        const auto neighbour = static_cast<std::size_t>(L.face_cells[face][1]);
        visit(owner, neighbour, face);
        visit(neighbour, owner, face);
    }
    for (const std::int32_t e : CellBlocks::entries(b, B.cut_first, B.cut_side)) {
        const auto side = static_cast<std::size_t>(e) % 2;
        const auto face = static_cast<std::size_t>(B.cut_face[static_cast<std::size_t>(e) / 2]);
        visit(static_cast<std::size_t>(L.face_cells[face][side]),
              static_cast<std::size_t>(L.face_cells[face][1 - side]), face);
    }
}

template <int Dim> void LevelResidual<Dim>::spectral_radius(const std::vector<State>& q,
                                                            std::vector<double>& lambda) const {
    const FlowLevel<Dim>& L = m_level;
    const CellBlocks& B = m_blocks;
    lambda.resize(L.cell_count());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, B.count(), 1), [&](const auto& range) {
        std::vector<Vec<Dim>> u;
        std::vector<double> sound;
        for (std::size_t b = range.begin(); b != range.end(); ++b) {
            const std::size_t first = B.begin(b), n = B.end(b) - first;
            u.resize(n);
            sound.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                const Primitive<Dim> w = m_gas.primitive<Dim>(q[first + i]);
                u[i] = w.u;
                sound[i] = m_gas.sound_speed(w);
                lambda[first + i] = 0.0;
            }
            // (|u.A - s |A|| + a |A|) of cell c (in this block) through area vector A sweeping
            // the volume rate s |A| (the sign of A does not matter: both flip together).
            auto add = [&](std::int32_t c, const Vec<Dim>& area, double volume_rate) {
                const std::size_t i = static_cast<std::size_t>(c) - first;
                lambda[static_cast<std::size_t>(c)] +=
                    std::abs(u[i].dot(area) - volume_rate) + sound[i] * area.norm();
            };
            const auto rate = [](const std::vector<double>& rates, std::size_t k) {
                return rates.empty() ? 0.0 : rates[k];
            };
            for_block_face_sides(b, [&](std::size_t cell, std::size_t, std::size_t face) {
                add(static_cast<std::int32_t>(cell), L.face_area[face], rate(m_motion.face, face));
            });
            for (const std::int32_t k : CellBlocks::entries(b, B.boundary_first, B.boundary))
                add(L.boundary_cell[static_cast<std::size_t>(k)],
                    L.boundary_area[static_cast<std::size_t>(k)],
                    rate(m_motion.boundary, static_cast<std::size_t>(k)));
            for (const std::int32_t w : CellBlocks::entries(b, B.wall_first, B.wall))
                add(L.wall_cell[static_cast<std::size_t>(w)],
                    L.wall_area[static_cast<std::size_t>(w)],
                    rate(m_motion.wall, static_cast<std::size_t>(w)));
        }
    });
}

template <int Dim> void LevelResidual<Dim>::sum_over_neighbours(const std::vector<State>& x,
                                                                std::vector<State>& sum) const {
    const CellBlocks& B = m_blocks;
    sum.resize(m_level.cell_count());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, B.count(), 1), [&](const auto& range) {
        for (std::size_t b = range.begin(); b != range.end(); ++b) {
            for (std::size_t c = B.begin(b); c < B.end(b); ++c) sum[c].setZero();
            for_block_face_sides(b, [&](std::size_t cell, std::size_t other, std::size_t) {
                sum[cell] += x[other];
            });
        }
    });
}

template <int Dim> std::size_t LevelResidual<Dim>::first_order_cells() const {
    return m_reconstruction ? m_reconstruction->stencil.first_order_count() : 0;
}

template class LevelResidual<2>;
template class LevelResidual<3>;

} // namespace cartwheel
