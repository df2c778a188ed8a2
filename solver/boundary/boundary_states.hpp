#pragma once
/// \file
/// Ghost states of the boundary conditions: a boundary face's flux is the numerical flux
/// (solver/flux/numerical_flux.hpp) between the interior state (left) and the ghost (right),
/// with the unit normal pointing out of the fluid (into a wall, out of the domain box).
///
/// - Slip wall moving with velocity v_w: the ghost mirrors the velocity relative to the wall
///   about the wall plane. Evaluate its flux with face_speed = v_w . n: both schemes then give,
///   to round-off, zero mass flux, a momentum flux p_w n along the normal only (no shear on a
///   slip wall) and an energy flux p_w (v_w . n), the work of the wall pressure, i.e. zero
///   energy flux relative to the wall. p_w = p (1 + O(M)) with M the interior's normal Mach
///   number relative to the wall: HLLC gives the acoustic p (1 + gamma M), van Leer
///   p (1 + (3 + gamma) M / 2) to first order.
/// - Symmetry plane: a wall at rest.
/// - Far field: one-dimensional characteristics along the outward normal, relative to the
///   face (see farfield_ghost_state).
/// All states are non-dimensional (solver/physics/gas.hpp), velocities in the inertial frame.

#include "solver/physics/gas.hpp"

#include <algorithm>
#include <cmath>

namespace cartwheel {

/// Ghost of a slip wall moving with velocity `wall_velocity` (inertial frame) at a face of unit
/// normal `unit_normal` (out of the fluid): same density and pressure, velocity
/// u_g = u - 2 ((u - v_w) . n) n, so that (u_g - v_w) . n = -(u - v_w) . n and the tangential
/// velocity is kept. Use face_speed = wall_velocity . n in the flux (see the file comment).
template <int Dim> inline Primitive<Dim> wall_ghost_state(const Primitive<Dim>& interior,
                                                          const Vec<Dim>& unit_normal,
                                                          const Vec<Dim>& wall_velocity) {
    Primitive<Dim> ghost = interior;
    ghost.u -= (2.0 * (interior.u - wall_velocity).dot(unit_normal)) * unit_normal;
    return ghost;
}

/// Ghost of a symmetry plane of unit normal `unit_normal` (out of the fluid): a wall at rest,
/// the normal velocity reversed. Use face_speed = 0 in the flux.
template <int Dim> inline Primitive<Dim> symmetry_ghost_state(const Primitive<Dim>& interior,
                                                              const Vec<Dim>& unit_normal) {
    return wall_ghost_state(interior, unit_normal, Vec<Dim>::Zero().eval());
}

/// Characteristic far-field ghost at a domain face of outward unit normal `unit_normal_out`,
/// moving with normal speed `face_speed` (u_Omega . n; 0 for a fixed domain). The regime is
/// set by the interior's normal Mach number relative to the face, M = (u . n - s) / a:
/// - M <= -1, supersonic inflow: the freestream;
/// - M >= 1, supersonic outflow: the interior;
/// - |M| < 1: the normal velocity q_b and sound speed a_b at the boundary from the outgoing
///   Riemann invariant of the interior, R+ = q + 2a/(gamma-1), and the incoming one of the
///   freestream, R- = q_inf - 2a_inf/(gamma-1): q_b = (R+ + R-)/2, a_b = (gamma-1)(R+ - R-)/4;
///   entropy p/rho^gamma and tangential velocity from the upwind side (interior if q_b > 0,
///   else freestream), so rho_b = rho_up (a_b / a_up)^(2/(gamma-1)), p_b = rho_b a_b^2 / gamma.
/// q and q_b are relative to the face; the returned velocity is inertial. If the interior is
/// expanding so violently that R+ <= R- (a vacuum at the boundary), a_b is floored at 1e-3 of
/// the smaller sound speed so the state stays finite.
template <int Dim> inline Primitive<Dim> farfield_ghost_state(const Gas& gas,
                                                              const Primitive<Dim>& interior,
                                                              const Primitive<Dim>& freestream,
                                                              const Vec<Dim>& unit_normal_out,
                                                              double face_speed = 0.0) {
    const Vec<Dim>& n = unit_normal_out;
    const double a_interior = gas.sound_speed(interior);
    const double q_interior = interior.u.dot(n) - face_speed;
    if (q_interior <= -a_interior) return freestream;
    if (q_interior >= a_interior) return interior;

    const double a_freestream = gas.sound_speed(freestream);
    const double q_freestream = freestream.u.dot(n) - face_speed;
    const double two_over_gm1 = 2.0 / (gas.gamma - 1.0);
    const double outgoing = q_interior + two_over_gm1 * a_interior;
    const double incoming = q_freestream - two_over_gm1 * a_freestream;
    const double q_boundary = 0.5 * (outgoing + incoming);
    const double a_boundary = std::max(0.25 * (gas.gamma - 1.0) * (outgoing - incoming),
                                       1e-3 * std::min(a_interior, a_freestream));

    const bool outflow = q_boundary > 0.0;
    const Primitive<Dim>& upwind = outflow ? interior : freestream;
    const double a_upwind = outflow ? a_interior : a_freestream;
    const double q_upwind = outflow ? q_interior : q_freestream;
    Primitive<Dim> ghost;
    ghost.rho = upwind.rho * std::pow(a_boundary / a_upwind, two_over_gm1);
    ghost.p = ghost.rho * a_boundary * a_boundary / gas.gamma;
    ghost.u = upwind.u + (q_boundary - q_upwind) * n;
    return ghost;
}

} // namespace cartwheel
