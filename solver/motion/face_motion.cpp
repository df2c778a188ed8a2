#include "solver/motion/face_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cartwheel {

template <int Dim>
FaceMotion<Dim> face_motion_of(const FlowLevel<Dim>& level, const RigidRotation<Dim>& domain,
                               const std::vector<std::optional<RigidRotation<Dim>>>& components) {
    const bool components_move =
        std::any_of(components.begin(), components.end(),
                    [](const auto& r) { return r.has_value() && !r->at_rest(); });
    FaceMotion<Dim> motion;
    if (domain.at_rest() && !components_move) return motion;
    if (level.face_moment.size() != level.face_count() ||
        level.boundary_moment.size() != level.boundary_count() ||
        level.wall_moment.size() != level.wall_count())
        throw std::invalid_argument("face_motion_of: the level has no area moments");
    motion.face.resize(level.face_count());
    for (std::size_t f = 0; f < level.face_count(); ++f)
        motion.face[f] = domain.volume_rate(level.face_moment[f], level.face_area[f]);
    motion.boundary.resize(level.boundary_count());
    for (std::size_t b = 0; b < level.boundary_count(); ++b)
        motion.boundary[b] = domain.volume_rate(level.boundary_moment[b], level.boundary_area[b]);
    motion.wall.resize(level.wall_count());
    for (std::size_t w = 0; w < level.wall_count(); ++w) {
        double rate = domain.volume_rate(level.wall_moment[w], level.wall_area[w]);
        const auto c = static_cast<std::size_t>(level.wall_component[w]);
        if (c < components.size() && components[c])
            rate += components[c]->volume_rate(level.wall_moment[w], level.wall_area[w]);
        motion.wall[w] = rate;
    }
    return motion;
}

template <int Dim>
double worst_swept_volume_balance(const FlowLevel<Dim>& level, const FaceMotion<Dim>& motion) {
    if (!motion.moving()) return 0.0;
    const std::size_t n = level.cell_count();
    std::vector<double> sum(n, 0.0), largest(n, 0.0);
    auto add = [&](std::int32_t cell, double rate) {
        sum[static_cast<std::size_t>(cell)] += rate;
        largest[static_cast<std::size_t>(cell)] =
            std::max(largest[static_cast<std::size_t>(cell)], std::abs(rate));
    };
    for (std::size_t f = 0; f < level.face_count(); ++f) {
        add(level.face_cells[f][0], motion.face[f]);
        add(level.face_cells[f][1], -motion.face[f]);
    }
    for (std::size_t b = 0; b < level.boundary_count(); ++b)
        add(level.boundary_cell[b], motion.boundary[b]);
    for (std::size_t w = 0; w < level.wall_count(); ++w) add(level.wall_cell[w], motion.wall[w]);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (largest[i] > 0.0) worst = std::max(worst, std::abs(sum[i]) / largest[i]);
    return worst;
}

template FaceMotion<2> face_motion_of(const FlowLevel<2>&, const RigidRotation<2>&,
                                      const std::vector<std::optional<RigidRotation<2>>>&);
template FaceMotion<3> face_motion_of(const FlowLevel<3>&, const RigidRotation<3>&,
                                      const std::vector<std::optional<RigidRotation<3>>>&);
template double worst_swept_volume_balance(const FlowLevel<2>&, const FaceMotion<2>&);
template double worst_swept_volume_balance(const FlowLevel<3>&, const FaceMotion<3>&);

} // namespace cartwheel
