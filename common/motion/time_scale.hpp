#pragma once
/// \file
/// Time scales of the freestream: the reference time L_ref / V_inf that turns seconds into
/// the non-dimensional time t* = t V_inf / L_ref, and the reduced rates built on it.
///
/// Choice (documented in docs/case-file.md): the freestream speed of sound a_inf is either
/// given directly in m/s or computed from the static temperature as a = sqrt(gamma R T) with
/// the gas constant R (287.05 J/(kg K) for air by default). V_inf = M_inf a_inf.
///
/// Worked figures of the rolling missile (reference/rolling-missile.md): at M 1.6 and the
/// sea-level speed of sound 340.29 m/s (T = 288.15 K), V_inf = 544.5 m/s; the quoted
/// D / V_inf = 1.582e-4 s then implies D = 86.1 mm, and omega D / V_inf at 8.75 Hz is
/// 2 pi 8.75 x 1.582e-4 = 0.0087.

namespace cartwheel {

/// Gas constant of dry air, J/(kg K).
inline constexpr double air_gas_constant = 287.05;

/// Speed of sound sqrt(gamma R T) in m/s. gamma > 1, R in J/(kg K) > 0, T in K > 0
/// (InputError otherwise).
double speed_of_sound(double gamma, double gas_constant, double temperature_k);

/// The reference time L_ref / V_inf of a freestream and conversions built on it.
class TimeScale {
  public:
    /// \param mach freestream Mach number, > 0
    /// \param speed_of_sound_m_s freestream speed of sound in m/s, > 0
    /// \param reference_length_m the reference length in metres, > 0 (the body diameter D of
    ///        the rolling missile, the chord c of an airfoil)
    /// Throws InputError if any is not positive and finite.
    TimeScale(double mach, double speed_of_sound_m_s, double reference_length_m);

    /// Freestream Mach number.
    double mach() const { return m_mach; }
    /// Freestream speed of sound, m/s.
    double speed_of_sound_m_s() const { return m_speed_of_sound; }
    /// Reference length, m.
    double reference_length_m() const { return m_length; }
    /// V_inf = M a_inf, m/s.
    double velocity_m_s() const { return m_mach * m_speed_of_sound; }
    /// L_ref / V_inf, seconds.
    double reference_time_s() const { return m_length / velocity_m_s(); }

    /// t* = t V_inf / L_ref from t in seconds.
    double to_nondimensional(double t_s) const { return t_s / reference_time_s(); }
    /// t in seconds from t* = t V_inf / L_ref.
    double to_seconds(double t_nd) const { return t_nd * reference_time_s(); }

    /// Reduced rate omega L_ref / V_inf of an angular rate omega in rad/s (for the rolling
    /// missile omega = 2 pi f and L_ref = D: the paper's Sr_D = 0.0087 at 8.75 Hz).
    double reduced_rate(double omega_rad_s) const { return omega_rad_s * reference_time_s(); }
    /// Angular rate in rad/s of a reduced rate omega L_ref / V_inf.
    double angular_rate(double reduced_rate) const { return reduced_rate / reference_time_s(); }

    /// Reduced frequency k = omega c / (2 V_inf) of an oscillation at omega rad/s, with
    /// c = the reference length (AGARD convention for pitching airfoils).
    double reduced_frequency(double omega_rad_s) const {
        return 0.5 * omega_rad_s * reference_time_s();
    }
    /// omega in rad/s of a reduced frequency k = omega c / (2 V_inf).
    double angular_frequency(double reduced_frequency) const {
        return 2.0 * reduced_frequency / reference_time_s();
    }

  private:
    double m_mach;
    double m_speed_of_sound;
    double m_length;
};

} // namespace cartwheel
