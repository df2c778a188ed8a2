#include "common/motion/time_scale.hpp"

#include "common/core/error.hpp"

#include <cmath>

#include <fmt/format.h>

namespace cartwheel {

namespace {

void require_positive(double value, const char* what) {
    if (!(std::isfinite(value) && value > 0.0))
        throw InputError(fmt::format("{} = {}: must be > 0", what, value));
}

} // namespace

double speed_of_sound(double gamma, double gas_constant, double temperature_k) {
    if (!(std::isfinite(gamma) && gamma > 1.0))
        throw InputError(fmt::format("gamma = {}: must be > 1", gamma));
    require_positive(gas_constant, "gas constant");
    require_positive(temperature_k, "temperature");
    return std::sqrt(gamma * gas_constant * temperature_k);
}

TimeScale::TimeScale(double mach, double speed_of_sound_m_s, double reference_length_m)
    : m_mach(mach), m_speed_of_sound(speed_of_sound_m_s), m_length(reference_length_m) {
    require_positive(mach, "Mach number");
    require_positive(speed_of_sound_m_s, "speed of sound");
    require_positive(reference_length_m, "reference length");
}

} // namespace cartwheel
