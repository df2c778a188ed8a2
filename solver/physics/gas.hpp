#pragma once
/// \file
/// The perfect gas and the flow states the solver works with.
///
/// Non-dimensionalisation (every solver quantity): density by the freestream density,
/// velocity by the freestream speed of sound, pressure by rho_inf a_inf^2, lengths in
/// geometry units, time by (geometry unit) / a_inf. Hence the freestream is rho = 1,
/// |u| = M_inf, p = 1/gamma, a = 1, and the dynamic pressure is q_inf = M_inf^2 / 2.
///
/// Conserved variables Q = (rho, rho u_1 .. rho u_Dim, rho E), E = p / ((gamma - 1) rho) + |u|^2/2.

#include "common/core/vec.hpp"

#include <Eigen/Core>

#include <cmath>

namespace cartwheel {

/// Number of conserved variables in Dim dimensions.
template <int Dim> inline constexpr int equation_count = Dim + 2;

template <int Dim> using Conserved = Eigen::Matrix<double, Dim + 2, 1>;

/// Primitive state: density, velocity, pressure (non-dimensional, see above).
template <int Dim> struct Primitive {
    double rho = 1.0;
    Vec<Dim> u = Vec<Dim>::Zero();
    double p = 1.0;
};

/// Perfect gas of ratio of specific heats gamma.
struct Gas {
    double gamma = 1.4;

    template <int Dim> double sound_speed(const Primitive<Dim>& w) const {
        return std::sqrt(gamma * w.p / w.rho);
    }
    template <int Dim> double total_enthalpy(const Primitive<Dim>& w) const {
        return total_enthalpy(w.p / w.rho, w.u.squaredNorm());
    }
    /// The same from p / rho and |u|^2, for callers that already hold them.
    double total_enthalpy(double p_over_rho, double speed_squared) const {
        return gamma / (gamma - 1.0) * p_over_rho + 0.5 * speed_squared;
    }
    template <int Dim> Conserved<Dim> conserved(const Primitive<Dim>& w) const {
        Conserved<Dim> q;
        q[0] = w.rho;
        q.template segment<Dim>(1) = w.rho * w.u;
        q[Dim + 1] = w.p / (gamma - 1.0) + 0.5 * w.rho * w.u.squaredNorm();
        return q;
    }
    template <int Dim> Primitive<Dim> primitive(const Conserved<Dim>& q) const {
        Primitive<Dim> w;
        w.rho = q[0];
        w.u = q.template segment<Dim>(1) / q[0];
        w.p = (gamma - 1.0) * (q[Dim + 1] - 0.5 * w.rho * w.u.squaredNorm());
        return w;
    }
    /// Entropy measure p / rho^gamma (the freestream's is 1/gamma).
    template <int Dim> double entropy(const Primitive<Dim>& w) const {
        return w.p / std::pow(w.rho, gamma);
    }
};

/// The internal energy per unit volume rho E - rho |u|^2 / 2 of a conserved state (p / (gamma-1)).
template <int Dim> double internal_energy(const Conserved<Dim>& q) {
    return q[Dim + 1] - 0.5 * q.template segment<Dim>(1).squaredNorm() / q[0];
}

/// True if `q` has a positive density and a positive pressure (any gamma).
template <int Dim> bool is_physical(const Conserved<Dim>& q) {
    // rho E - |m|^2 / 2 > 0 times 2 rho > 0: no division (the smoother checks every stage).
    return q[0] > 0.0 && 2.0 * q[0] * q[Dim + 1] > q.template segment<Dim>(1).squaredNorm();
}

/// The freestream state for Mach number `mach` along the unit vector `direction`.
template <int Dim>
Primitive<Dim> freestream_state(const Gas& gas, double mach, const Vec<Dim>& direction) {
    Primitive<Dim> w;
    w.rho = 1.0;
    w.u = mach * direction;
    w.p = 1.0 / gas.gamma;
    return w;
}

} // namespace cartwheel
