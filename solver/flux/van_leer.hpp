#pragma once
/// \file
/// Van Leer flux-vector splitting (Haenel's total-enthalpy variant) modified for a moving face:
/// the paper's ALE flux. Conventions (normal, face speed, units): solver/flux/ale_flux.hpp.
///
/// Derivation. Seen from a frame that moves with the face, a state has velocity u' = u - s n
/// and the face is fixed, so the classical splitting applies there with the relative normal
/// Mach number M = q / a, q = u . n - s. The inertial-frame ALE flux is a fixed linear map of
/// the moving-frame flux F' (the Galilean transformation of mass, momentum and energy):
///     F = ( F'_m,  F'_mom + s n F'_m,  F'_E + s n.F'_mom + s^2/2 F'_m ),
/// and applying the same map to each half F'+ and F'- of Haenel's splitting gives, for |M| < 1,
///     f+- = +- rho a (M +- 1)^2 / 4                       (split mass flux)
///     P+- = f+- a (+-2 - M) / gamma = p (M +- 1)^2 (2 -+ M) / 4  (split pressure)
///     F+- = f+- (1, u, H) + P+- (0, n, s)
/// with u and H = a^2/(gamma-1) + |u|^2/2 of the inertial frame. Since f+ + f- = rho q and
/// P+ + P- = p, F+ + F- is the exact ALE flux rho q (1, u, H) + p (0, n, s); for M >= 1,
/// F+ is the whole ALE flux and F- = 0 (M <= -1: the reverse). f+- and P+- are continuous with
/// continuous first derivatives in M at M = +-1, so the split fluxes are C1. For s = 0 these
/// are exactly the classical van Leer mass and momentum fluxes with Haenel's energy flux
/// f+- H; the only ALE changes are M relative to the face and the pressure work P+- s.
/// The interface flux is F = F+(left) + F-(right).
///
/// Limits: both states must have rho > 0 and p > 0 (no check: the hot face loop). Van Leer's
/// splitting smears contact and shear waves (it does not resolve a stationary contact).

#include "solver/flux/ale_flux.hpp"

namespace cartwheel {

namespace detail {

/// Adds to `flux` the split flux F+ (Sign = +1) or F- (Sign = -1) of one state through a face
/// of area vector `area` = |A| n, with `area_squared` = |A|^2 and `volume_rate` = s |A| (the
/// volume the moving face sweeps per unit time): |A| times the per-unit-area split flux. With
/// area = n, area_squared = 1 and volume_rate = s it is the per-unit-area flux itself.
/// Written for the residual's face loop:
/// - The regime is decided without a square root: |M| >= 1 exactly when
///   rho q_A^2 >= gamma p |A|^2, with q_A = u . A - s |A| = q |A|. At M 1.6 most faces have
///   one side all-crossing and the other none, and those sides cost no square root and no
///   division; a mispredicted branch waits only for a few multiplications.
/// - A subsonic side needs one square root, c |A| = sqrt(gamma (p / rho) |A|^2), and one
///   division, M = q_A / (c |A|); its split pressure is p (M + Sign)^2 (2 - Sign M) / 4
///   (rho c^2 / gamma = p).
/// So a whole face's flux needs no unit normal, hence neither |A| nor a division by it.
template <int Sign, int Dim>
inline void add_van_leer_split_flux(const Gas& gas, const Primitive<Dim>& w, const Vec<Dim>& area,
                                    double area_squared, double volume_rate, Conserved<Dim>& flux) {
    static_assert(Sign == 1 || Sign == -1);
    const double relative_volume_flux = w.u.dot(area) - volume_rate; // q |A|
    const bool supersonic = w.rho * relative_volume_flux * relative_volume_flux >=
                            gas.gamma * w.p * area_squared; // |M| >= 1
    const bool crossing = Sign * relative_volume_flux > 0.0;
    if (supersonic && !crossing) return; // no wave crosses the face in this half's direction
    const double p_over_rho = w.p / w.rho;
    double mass_flux = 0.0;       // |A| times the split mass flux
    double pressure_factor = 1.0; // split pressure / p
    if (supersonic) {             // all waves do
        mass_flux = w.rho * relative_volume_flux;
    } else {
        const double sound_times_area = std::sqrt(gas.gamma * p_over_rho * area_squared);
        const double mach = relative_volume_flux / sound_times_area;
        const double quarter_shifted2 = 0.25 * (mach + Sign) * (mach + Sign);
        mass_flux = Sign * w.rho * sound_times_area * quarter_shifted2;
        pressure_factor = quarter_shifted2 * (2.0 - Sign * mach);
    }
    const double split_pressure = w.p * pressure_factor;
    const double enthalpy = gas.total_enthalpy(p_over_rho, w.u.squaredNorm());
    flux[0] += mass_flux;
    flux.template segment<Dim>(1) += mass_flux * w.u + split_pressure * area;
    flux[Dim + 1] += mass_flux * enthalpy + split_pressure * volume_rate;
}
} // namespace detail

/// Van Leer's forward split flux F+(w) through a face of unit normal `unit_normal` moving with
/// normal speed `face_speed` (per unit area, non-dimensional). Zero for M <= -1, the exact ALE
/// flux for M >= 1, where M = (u . n - face_speed) / a.
template <int Dim>
inline Conserved<Dim> van_leer_forward_flux(const Gas& gas, const Primitive<Dim>& w,
                                            const Vec<Dim>& unit_normal, double face_speed) {
    Conserved<Dim> flux = Conserved<Dim>::Zero();
    detail::add_van_leer_split_flux<+1>(gas, w, unit_normal, 1.0, face_speed, flux);
    return flux;
}

/// Van Leer's backward split flux F-(w) (see van_leer_forward_flux): zero for M >= 1, the
/// exact ALE flux for M <= -1; F+(w) + F-(w) is the exact ALE flux of w.
template <int Dim>
inline Conserved<Dim> van_leer_backward_flux(const Gas& gas, const Primitive<Dim>& w,
                                             const Vec<Dim>& unit_normal, double face_speed) {
    Conserved<Dim> flux = Conserved<Dim>::Zero();
    detail::add_van_leer_split_flux<-1>(gas, w, unit_normal, 1.0, face_speed, flux);
    return flux;
}

/// The paper's numerical flux F+(left) + F-(right) through a face of unit normal
/// `unit_normal` (from left to right) moving with normal speed `face_speed` = u_Omega . n; per
/// unit area, non-dimensional, inertial-frame components (solver/flux/ale_flux.hpp).
template <int Dim> inline Conserved<Dim> van_leer_flux(const Gas& gas, const Primitive<Dim>& left,
                                                       const Primitive<Dim>& right,
                                                       const Vec<Dim>& unit_normal,
                                                       double face_speed) {
    Conserved<Dim> flux = Conserved<Dim>::Zero();
    detail::add_van_leer_split_flux<+1>(gas, left, unit_normal, 1.0, face_speed, flux);
    detail::add_van_leer_split_flux<-1>(gas, right, unit_normal, 1.0, face_speed, flux);
    return flux;
}

/// The paper's flux through a whole face: |A| F+(left) + |A| F-(right) for the face of area
/// vector `area` = |A| n (n from left to right) sweeping `volume_rate` = s |A| per unit time.
/// Equal to |A| van_leer_flux(gas, left, right, n, s) up to rounding, without computing n.
template <int Dim>
inline Conserved<Dim> van_leer_face_flux(const Gas& gas, const Primitive<Dim>& left,
                                         const Primitive<Dim>& right, const Vec<Dim>& area,
                                         double volume_rate) {
    const double area_squared = area.squaredNorm();
    Conserved<Dim> flux = Conserved<Dim>::Zero();
    detail::add_van_leer_split_flux<+1>(gas, left, area, area_squared, volume_rate, flux);
    detail::add_van_leer_split_flux<-1>(gas, right, area, area_squared, volume_rate, flux);
    return flux;
}

} // namespace cartwheel
