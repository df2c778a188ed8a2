#pragma once
/// \file
/// The case's [solver] section translated into the solver's own settings types.

#include "common/casefile/case.hpp"
#include "solver/discretization/level_residual.hpp"
#include "solver/multigrid/multigrid.hpp"

namespace cartwheel {

SpatialScheme spatial_scheme_of(const SolverSettings& s);
MultigridSettings multigrid_settings_of(const SolverSettings& s, int dimension);
/// Freestream and symmetry planes of the case.
template <int Dim> BoundaryData<Dim> boundary_data_of(const Case& c, const Gas& gas);

} // namespace cartwheel
