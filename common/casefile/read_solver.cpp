// [solver]: the numerical method.
#include "common/casefile/readers.hpp"

#include <fmt/format.h>

namespace cartwheel::casefile_detail {

SolverSettings read_solver(std::optional<TomlTable>& table) {
    SolverSettings s;
    if (!table) return s;
    TomlTable& t = *table;
    s.flux = t.choice_or("flux", s.flux, {"van_leer", "hllc"});
    s.order = static_cast<int>(t.integer_or("order", s.order, Range::between(1, 2)));
    s.limiter = t.choice_or("limiter", s.limiter,
                            {"venkatakrishnan", "van_albada", "barth_jespersen", "minmod", "none"});
    s.venkatakrishnan_k = t.number_or("venkatakrishnan_k", s.venkatakrishnan_k, Range::positive());
    s.positivity_floor =
        t.number_or("positivity_floor", s.positivity_floor, Range{0.0, 1.0, false, true});
    s.cfl = t.optional_number("cfl", Range{0.0, 100.0, true, false});
    s.wall_cfl = t.optional_number("wall_cfl", Range{0.0, 100.0, true, false});
    if (t.has("rk_coefficients")) {
        s.rk_coefficients = t.numbers("rk_coefficients", 0, Range{0.0, 1.0, true, false});
        if (s.rk_coefficients.size() > 8) t.fail("rk_coefficients", "at most 8 stages");
        if (s.rk_coefficients.back() != 1.0)
            t.fail("rk_coefficients", "the last stage coefficient must be 1");
    }
    s.multigrid_levels = static_cast<int>(
        t.integer_or("multigrid_levels", s.multigrid_levels, Range::between(0, 16)));
    s.cycle = t.choice_or("cycle", s.cycle, {"V", "W"});
    s.pre_smoothing =
        static_cast<int>(t.integer_or("pre_smoothing", s.pre_smoothing, Range::between(1, 10)));
    s.post_smoothing =
        static_cast<int>(t.integer_or("post_smoothing", s.post_smoothing, Range::between(0, 10)));
    s.coarsest_smoothing = static_cast<int>(
        t.integer_or("coarsest_smoothing", s.coarsest_smoothing, Range::between(1, 100)));
    s.correction_damping =
        t.number_or("correction_damping", s.correction_damping, Range{0.0, 1.0, true, false});
    s.correction_smoothing =
        t.number_or("correction_smoothing", s.correction_smoothing, Range{0.0, 10.0, false, false});
    s.small_cell_fraction = t.optional_number("small_cell_fraction", Range{0.0, 0.5, false, false});
    s.full_multigrid = t.boolean_or("full_multigrid", s.full_multigrid);
    s.full_multigrid_cycles = static_cast<int>(
        t.integer_or("full_multigrid_cycles", s.full_multigrid_cycles, Range::between(1, 10000)));
    t.finish();
    return s;
}

} // namespace cartwheel::casefile_detail
