#pragma once
/// \file
/// Periodicity of a dual-time run's loads. A motion periodic over a whole number P of steps
/// (a roll revolution, a canard schedule's period, a pitch cycle) gives loads that repeat once
/// the start-up has washed out: the run is periodic once every total coefficient of its last P
/// steps repeats the P before within time.periodic_tolerance (absolute, coefficient units).
/// From one whole period on, averages.csv holds the last period's mean coefficients.

#include "common/casefile/case.hpp"
#include "solver/unsteady/unsteady_solver.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

/// The case motion's period in whole physical steps, or 0 (no period, as a free roll's, or not
/// a whole number of steps within 1e-6).
std::int64_t period_steps_of(const Case& c);

/// Updates `p` (whose period_steps is set) with the loads history `rows`: the total
/// coefficients of every step, the first the run's step 1. Sets the averages over the last
/// period once one is complete, and the largest change from the period before (periodic, and
/// the step it first was, once that change is within `tolerance`) once two are.
void check_periodicity(PeriodicReport& p, const std::vector<std::vector<double>>& rows,
                       double tolerance);

/// Writes averages.csv at `path`: the last period's steps (first, last, count), whether the
/// run was periodic and since when, the largest change, then the mean of each coefficient of
/// `names`.
void write_averages(const std::filesystem::path& path, const PeriodicReport& p,
                    std::int64_t last_step, const std::vector<std::string>& names);

/// Logs what the run's periodicity came to: periodic or not over the last period with its
/// averages, or that not one whole period ran. Nothing for a motion without a period.
void log_periodicity(const PeriodicReport& p);

} // namespace cartwheel
