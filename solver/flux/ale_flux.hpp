#pragma once
/// \file
/// The exact inviscid flux through a moving face (ALE form, the paper's Eq. 2), shared by the
/// numerical fluxes and their tests.
///
/// Conventions of every flux in solver/flux:
/// - `unit_normal` n is a unit vector pointing from the left state into the right state (from
///   a face's owner into its neighbour; out of the fluid at a wall; out of the domain at the
///   far field).
/// - `face_speed` s = u_Omega . n is the normal velocity of the face itself (the moving domain's
///   velocity at the face centroid, dotted with n); s = 0 for a fixed mesh.
/// - Fluxes are per unit face area, in the solver's non-dimensional units (gas.hpp), in the
///   frame the velocities are given in (the inertial components u, not velocities relative to
///   the face): Q = (rho, rho u, rho E) changes by -(flux x area) / volume per unit time.
/// - With q = u . n - s the velocity relative to the face and H the total enthalpy,
///     F(w) = ( rho q,  rho q u + p n,  rho q E + p u.n ) = rho q (1, u, H) + p (0, n, s).

#include "solver/physics/gas.hpp"

namespace cartwheel {

/// Exact ALE flux of one state `w` through a face of unit normal `unit_normal` moving with
/// normal speed `face_speed` (per unit area, non-dimensional; see the file comment).
template <int Dim> inline Conserved<Dim> ale_flux(const Gas& gas, const Primitive<Dim>& w,
                                                  const Vec<Dim>& unit_normal, double face_speed) {
    const double relative_normal_velocity = w.u.dot(unit_normal) - face_speed;
    const double mass_flux = w.rho * relative_normal_velocity;
    Conserved<Dim> f;
    f[0] = mass_flux;
    f.template segment<Dim>(1) = mass_flux * w.u + w.p * unit_normal;
    f[Dim + 1] = mass_flux * gas.total_enthalpy(w) + w.p * face_speed;
    return f;
}

} // namespace cartwheel
