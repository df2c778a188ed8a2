// [freestream] and [reference].
#include "common/casefile/readers.hpp"

#include <fmt/format.h>

namespace cartwheel::casefile_detail {

Freestream read_freestream(TomlTable& t, int dim) {
    Freestream f;
    f.mach = t.number("mach", Range::positive());
    f.alpha_deg = t.number_or("alpha_deg", 0.0, Range::between(-90.0, 90.0));
    if (dim == 2 && t.has("beta_deg")) t.fail("beta_deg", "no sideslip in a 2D case");
    f.beta_deg = t.number_or("beta_deg", 0.0, Range::between(-90.0, 90.0));
    f.gamma = t.number_or("gamma", 1.4, Range::greater_than(1.0));
    exclusive(t, "speed_of_sound_m_s", "temperature_k");
    if (t.has("gas_constant") && !t.has("temperature_k"))
        t.fail("gas_constant", "only used with temperature_k");
    f.gas_constant = t.number_or("gas_constant", air_gas_constant, Range::positive());
    f.speed_of_sound_m_s = t.optional_number("speed_of_sound_m_s", Range::positive());
    f.temperature_k = t.optional_number("temperature_k", Range::positive());
    if (f.temperature_k)
        f.speed_of_sound_m_s = speed_of_sound(f.gamma, f.gas_constant, *f.temperature_k);
    t.finish();
    return f;
}

ReferenceSettings read_reference(TomlTable& t, int dim) {
    ReferenceSettings r;
    r.length = t.number("length", Range::positive());
    // In 2D the coefficients are per unit span: the reference "area" is a length.
    r.area = dim == 2 ? t.number_or("area", r.length, Range::positive())
                      : t.number("area", Range::positive());
    r.length_m = t.optional_number("length_m", Range::positive());
    r.moment_centre = read_point(t, "moment_centre", dim);
    t.finish();
    return r;
}

} // namespace cartwheel::casefile_detail
