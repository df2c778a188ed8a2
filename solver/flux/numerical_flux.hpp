#pragma once
/// \file
/// The choice of numerical flux ([solver] flux in the case file) and its dispatcher.
/// Conventions (normal, face speed, units): solver/flux/ale_flux.hpp.

#include "common/core/error.hpp"
#include "solver/flux/hllc.hpp"
#include "solver/flux/van_leer.hpp"

#include <string>
#include <string_view>

namespace cartwheel {

/// The numerical fluxes the solver offers.
enum class FluxScheme {
    van_leer, ///< the paper's ALE van Leer flux-vector splitting (solver/flux/van_leer.hpp)
    hllc,     ///< HLLC in ALE form (solver/flux/hllc.hpp)
};

/// The scheme named `name` as the case file spells it ("van_leer", "hllc"). Throws InputError
/// naming the key solver.flux and the accepted names for any other name.
inline FluxScheme flux_scheme_from_name(std::string_view name) {
    if (name == "van_leer") return FluxScheme::van_leer;
    if (name == "hllc") return FluxScheme::hllc;
    throw InputError("solver.flux: unknown flux scheme '" + std::string(name) +
                     "' (expected van_leer or hllc)");
}

/// The case-file name of `scheme` (the inverse of flux_scheme_from_name).
inline std::string_view flux_scheme_name(FluxScheme scheme) {
    switch (scheme) {
    case FluxScheme::van_leer:
        return "van_leer";
    case FluxScheme::hllc:
        return "hllc";
    }
    return "unknown";
}

/// The flux of `scheme` between `left` and `right` through a face of unit normal `unit_normal`
/// (from left to right) moving with normal speed `face_speed` = u_Omega . n; per unit area,
/// non-dimensional, inertial-frame components. (A switch per face: the branch is predicted
/// perfectly; a solver wanting none can call van_leer_flux / hllc_flux directly.)
template <int Dim>
inline Conserved<Dim> numerical_flux(FluxScheme scheme, const Gas& gas, const Primitive<Dim>& left,
                                     const Primitive<Dim>& right, const Vec<Dim>& unit_normal,
                                     double face_speed) {
    switch (scheme) {
    case FluxScheme::hllc:
        return hllc_flux(gas, left, right, unit_normal, face_speed);
    case FluxScheme::van_leer:
        break;
    }
    return van_leer_flux(gas, left, right, unit_normal, face_speed);
}

/// The same with the scheme fixed at compile time (the residual's face loops pick it once per
/// sweep, so the flux inlines into the loop).
template <FluxScheme Scheme, int Dim>
inline Conserved<Dim> numerical_flux(const Gas& gas, const Primitive<Dim>& left,
                                     const Primitive<Dim>& right, const Vec<Dim>& unit_normal,
                                     double face_speed) {
    if constexpr (Scheme == FluxScheme::hllc)
        return hllc_flux(gas, left, right, unit_normal, face_speed);
    else
        return van_leer_flux(gas, left, right, unit_normal, face_speed);
}

} // namespace cartwheel
