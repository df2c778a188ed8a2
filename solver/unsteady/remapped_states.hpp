#pragma once
/// \file
/// The solution carried from one step's mesh onto the next by I_n^{n+1} (the paper's Eq. 6),
/// between the solver's unknowns and the operator's rows and columns: the operator maps mesh
/// cells (remap/operator/remap_operator.hpp), the solver solves for control volumes, which are
/// mesh cells or groups of small cut cells merged into a neighbour
/// (solver/mesh/small_cell_merging.hpp). Both maps keep the totals sum V Q exactly:
/// - to mesh cells: every member of a control volume takes the volume's state;
/// - to control volumes: the volume-weighted mean of the members (a sliver's remapped value,
///   however odd, is averaged into the volume it belongs to).

#include "remap/operator/remap_operator.hpp"
#include "solver/mesh/flow_level.hpp"
#include "solver/physics/gas.hpp"

#include <vector>

namespace cartwheel {

/// Per mesh cell of `fine`'s mesh (volumes `cell_volume`): its control volume's state.
template <int Dim> std::vector<Conserved<Dim>>
states_of_mesh_cells(const FlowLevel<Dim>& fine, const std::vector<Conserved<Dim>>& q);

/// Per control volume of `fine`: the volume-weighted mean of its mesh cells' states
/// (`cell_volume` the mesh cells' volumes).
template <int Dim>
std::vector<Conserved<Dim>> states_of_control_volumes(const FlowLevel<Dim>& fine,
                                                      const std::vector<double>& cell_volume,
                                                      const std::vector<Conserved<Dim>>& q_cells);

/// The totals sum V Q of each conserved variable (compensated sums).
template <int Dim>
Conserved<Dim> conserved_totals(const FlowLevel<Dim>& level, const std::vector<Conserved<Dim>>& q);

/// The factor by which a remapped control volume's density or pressure (its internal energy per
/// volume, p / (gamma - 1)) may stand above or below the volume-weighted mean of its face
/// neighbourhood before it is redistributed (see remap_states).
inline constexpr double remap_extreme_ratio = 2.0;

/// What a remap of one state did.
template <int Dim> struct RemapRecord {
    Conserved<Dim> before = Conserved<Dim>::Zero(); ///< totals on mesh n
    Conserved<Dim> after = Conserved<Dim>::Zero();  ///< totals on mesh n+1
    double largest_density_ratio = 1.0;  ///< max over volumes of rho / (the source field's max rho)
    double smallest_density_ratio = 1.0; ///< min over volumes of rho / (the source field's min rho)
    std::size_t non_physical = 0;        ///< volumes non-physical after the operator (then mixed)
    std::size_t redistributed = 0;       ///< neighbourhoods mixed because of an extreme state
    double mixed_largest_density_ratio = 1.0; ///< the same ratios after the mixing
    double mixed_smallest_density_ratio = 1.0;
    /// Largest |after - before| / sum V |Q| over the variables: 0 up to round-off when the
    /// operator is conservative.
    double relative_defect = 0.0;
};

/// Carries the control-volume state `q` of `from` (mesh cell volumes `from_cell_volume`)
/// onto the control volumes of `to` (mesh cell volumes `to_cell_volume`) by `op`.
///
/// Extreme states. The paper's exact weights V^n / V^{n+1} for a cell cut at both steps keep
/// its content while its volume changes: a cut cell the wall sweeps half-way through in one
/// step doubles its density, and one that grows from a sliver starts near vacuum (AGARD CT5
/// with 72 steps a cycle moves the trailing edge 2.4 surface cells a step: densities from 2e-5
/// to 19 times the freestream's came out of a uniform flow). So every control volume whose
/// density or internal energy (pressure over gamma - 1) lies outside [1/r, r] times the
/// volume-weighted mean of itself and its face neighbours (r = remap_extreme_ratio), or which is
/// non-physical, has that neighbourhood mixed: every member takes the neighbourhood's mean
/// conserved state. Each mixing keeps the totals exactly; the volumes are visited in index order,
/// up to 4 sweeps. The smallest and largest density ratios are those of the operator's output,
/// before mixing.
template <int Dim> std::vector<Conserved<Dim>>
remap_states(const RemapOperator& op, const FlowLevel<Dim>& from,
             const std::vector<double>& from_cell_volume, const FlowLevel<Dim>& to,
             const std::vector<double>& to_cell_volume, const std::vector<Conserved<Dim>>& q,
             RemapRecord<Dim>& record);

/// The state of `from` interpolated onto the control volumes of `to` by `op`'s rows taken as
/// weights of an average (each row divided by its sum), not as a transfer of content: a uniform
/// field stays uniform, whatever the volume changes of cut cells. Not conservative, so not a
/// source term: the pseudo-time start of a step whose mesh changed, whose conservative
/// remapped state (remap_states) may be far from the solution in cells the wall swept. A
/// control volume whose interpolated state is not physical (an empty row: a stranded
/// appearing cell) takes its state in `fallback` (the conservative remap, mixed).
template <int Dim> std::vector<Conserved<Dim>>
interpolated_states(const RemapOperator& op, const FlowLevel<Dim>& from, const FlowLevel<Dim>& to,
                    const std::vector<double>& to_cell_volume, const std::vector<Conserved<Dim>>& q,
                    const std::vector<Conserved<Dim>>& fallback);

} // namespace cartwheel
