#include "solver/discretization/flux_slots.hpp"

namespace cartwheel {

template <int Dim> FluxSlots make_flux_slots(const FlowLevel<Dim>& level) {
    FluxSlots s;
    s.interior = level.face_count();
    s.boundary = level.boundary_count();
    s.walls = level.wall_count();
    const std::size_t cells = level.cell_count();
    std::vector<std::int64_t> count(cells + 1, 0);
    for (const auto& fc : level.face_cells) {
        ++count[static_cast<std::size_t>(fc[0]) + 1];
        ++count[static_cast<std::size_t>(fc[1]) + 1];
    }
    for (auto c : level.boundary_cell) ++count[static_cast<std::size_t>(c) + 1];
    for (auto c : level.wall_cell) ++count[static_cast<std::size_t>(c) + 1];
    for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
    s.offset = count;
    s.slot.resize(static_cast<std::size_t>(count[cells]));
    s.outward.resize(s.slot.size());
    std::vector<std::int64_t> next(count.begin(), count.end() - 1);
    auto put = [&](std::int32_t cell, std::size_t slot, std::int8_t sign) {
        const auto at = static_cast<std::size_t>(next[static_cast<std::size_t>(cell)]++);
        s.slot[at] = static_cast<std::int32_t>(slot);
        s.outward[at] = sign;
    };
    for (std::size_t f = 0; f < s.interior; ++f) {
        put(level.face_cells[f][0], f, +1);
        put(level.face_cells[f][1], f, -1);
    }
    for (std::size_t b = 0; b < s.boundary; ++b) put(level.boundary_cell[b], s.interior + b, +1);
    for (std::size_t w = 0; w < s.walls; ++w) put(level.wall_cell[w], s.first_wall() + w, +1);
    return s;
}

template FluxSlots make_flux_slots(const FlowLevel<2>&);
template FluxSlots make_flux_slots(const FlowLevel<3>&);

} // namespace cartwheel
