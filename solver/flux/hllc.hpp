#pragma once
/// \file
/// HLLC approximate Riemann solver (Toro, Spruce & Speares 1994; Batten, Clarke, Lambert &
/// Causon 1997) in ALE form. Conventions (normal, face speed, units): solver/flux/ale_flux.hpp.
///
/// Everything is solved relative to the face: q = u . n - s for each state. Wave speeds, also
/// relative to the face, are Einfeldt's/Batten's estimates from the Roe average,
///     S_L = min(q_L - a_L, q~ - a~),   S_R = max(q_R + a_R, q~ + a~),
/// with the contact speed and star pressure (Batten)
///     S_M = (p_R - p_L + m_L q_L - m_R q_R) / (m_L - m_R),  m_K = rho_K (S_K - q_K),
///     p*  = p_L + m_L (S_M - q_L)  (= p_R + m_R (S_M - q_R)).
/// The Roe sound speed is computed as
///     a~^2 = w_L a_L^2 + w_R a_R^2 + (gamma-1)/2 w_L w_R |u_R - u_L|^2,  w_K = sqrt(rho_K) / sum,
/// which equals (gamma-1)(H~ - |u~|^2/2) and is positive by construction. The star state on
/// side K keeps the tangential velocity, has relative normal velocity S_M and
///     rho*   = m_K / (S_K - S_M),
///     (rho E)* = ((rho E)_K (S_K - q_K) - p_K (q_K + s) + p* (S_M + s)) / (S_K - S_M)
/// (the Rankine-Hugoniot conditions across S_K of the ALE system). The flux is the exact ALE
/// flux of the state the face sees: left (S_L >= 0), left star (S_L < 0 <= S_M), right star
/// (S_M < 0 < S_R) or right (S_R <= 0). Wave speeds relative to the face and the inertial
/// velocities only entering through differences make the flux Galilean-consistent: the flux of
/// (u, s) is the Galilean image of the flux of (u - s n, 0).
///
/// Properties: exact for an isolated contact or shear wave (a stationary contact gives zero mass
/// flux and momentum p n); consistent, F(w, w) = exact ALE flux. Limits: rho > 0 and p > 0 on
/// both sides (no check: the hot face loop).

#include "solver/flux/ale_flux.hpp"

#include <algorithm>
#include <cmath>

namespace cartwheel {

/// HLLC flux through a face of unit normal `unit_normal` (from left to right) moving with normal
/// speed `face_speed` = u_Omega . n; per unit area, non-dimensional, inertial-frame components
/// (solver/flux/ale_flux.hpp).
template <int Dim> inline Conserved<Dim> hllc_flux(const Gas& gas, const Primitive<Dim>& left,
                                                   const Primitive<Dim>& right,
                                                   const Vec<Dim>& unit_normal, double face_speed) {
    const double a_left = gas.sound_speed(left);
    const double a_right = gas.sound_speed(right);
    const double q_left = left.u.dot(unit_normal) - face_speed;
    const double q_right = right.u.dot(unit_normal) - face_speed;

    const double sqrt_rho_left = std::sqrt(left.rho);
    const double sqrt_rho_right = std::sqrt(right.rho);
    const double weight_left = sqrt_rho_left / (sqrt_rho_left + sqrt_rho_right);
    const double weight_right = sqrt_rho_right / (sqrt_rho_left + sqrt_rho_right);
    const double q_roe = weight_left * q_left + weight_right * q_right;
    const double a_roe = std::sqrt(
        weight_left * a_left * a_left + weight_right * a_right * a_right +
        0.5 * (gas.gamma - 1.0) * weight_left * weight_right * (right.u - left.u).squaredNorm());

    const double speed_left = std::min(q_left - a_left, q_roe - a_roe);
    const double speed_right = std::max(q_right + a_right, q_roe + a_roe);
    if (speed_left >= 0.0) return ale_flux(gas, left, unit_normal, face_speed);
    if (speed_right <= 0.0) return ale_flux(gas, right, unit_normal, face_speed);

    // m_left < 0 < m_right strictly (S_L <= q_L - a_L, S_R >= q_R + a_R), so no division by 0.
    const double m_left = left.rho * (speed_left - q_left);
    const double m_right = right.rho * (speed_right - q_right);
    const double speed_contact =
        (right.p - left.p + m_left * q_left - m_right * q_right) / (m_left - m_right);

    // The side of the contact the face sees; S_L < 0 <= S_M or S_M < 0 < S_R, so S_K != S_M.
    const bool left_side = speed_contact >= 0.0;
    const Primitive<Dim>& w = left_side ? left : right;
    const double q = left_side ? q_left : q_right;
    const double m = left_side ? m_left : m_right;
    const double speed = left_side ? speed_left : speed_right;
    const double star_pressure = w.p + m * (speed_contact - q);

    const double star_rho = m / (speed - speed_contact);
    const Vec<Dim> star_velocity = w.u + (speed_contact - q) * unit_normal;
    const double total_energy = w.p / (gas.gamma - 1.0) + 0.5 * w.rho * w.u.squaredNorm();
    const double star_total_energy = (total_energy * (speed - q) - w.p * (q + face_speed) +
                                      star_pressure * (speed_contact + face_speed)) /
                                     (speed - speed_contact);

    const double star_mass_flux = star_rho * speed_contact;
    Conserved<Dim> flux;
    flux[0] = star_mass_flux;
    flux.template segment<Dim>(1) = star_mass_flux * star_velocity + star_pressure * unit_normal;
    flux[Dim + 1] =
        speed_contact * star_total_energy + star_pressure * (speed_contact + face_speed);
    return flux;
}

} // namespace cartwheel
