#pragma once
/// \file
/// Flux slots: every surface through which a cell exchanges flux (interior faces, then
/// domain-box faces, then wall pieces, in that order), with a cell -> slots table (CSR). Fluxes
/// are computed once per slot, in parallel, into one array; each cell then gathers its own
/// with a sign, in parallel, so no two threads ever write the same cell. The same layout
/// partitions along the space-filling curve for distributed memory later.

#include "solver/mesh/flow_level.hpp"

#include <cstdint>
#include <vector>

namespace cartwheel {

struct FluxSlots {
    std::size_t interior = 0; ///< slots [0, interior): interior faces
    std::size_t boundary = 0; ///< slots [interior, interior + boundary): domain-box faces
    std::size_t walls = 0;    ///< then the wall pieces
    /// Cell c's slots are entries [offset[c], offset[c+1]) of `slot`; `outward` is +1 when the
    /// slot's area vector points out of c, -1 when into c.
    std::vector<std::int64_t> offset;
    std::vector<std::int32_t> slot;
    std::vector<std::int8_t> outward;

    std::size_t total() const { return interior + boundary + walls; }
    std::size_t first_boundary() const { return interior; }
    std::size_t first_wall() const { return interior + boundary; }
};

/// Builds the slots of `level` (cells' entries in slot order).
template <int Dim> FluxSlots make_flux_slots(const FlowLevel<Dim>& level);

} // namespace cartwheel
