#include "solver/unsteady/periodicity.hpp"

#include "solver/output/csv_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace cartwheel {

std::int64_t period_steps_of(const Case& c) {
    const MotionSettings& m = c.motion;
    double period_s = 0.0;
    if (m.free_roll) return 0; // its revolution is not known in advance
    if (m.roll && m.roll->frequency_hz() != 0.0) {
        const double revolutions =
            m.canards ? m.canards->motion.profile().period_deg() / 360.0 : 1.0;
        period_s = m.roll->period_s() * revolutions;
    } else if (m.pitching) {
        period_s = m.pitching->motion.period_s();
    }
    if (!(period_s > 0.0) || !c.time.dt_s) return 0;
    const double steps = period_s / *c.time.dt_s;
    const double whole = std::round(steps);
    return whole >= 1.0 && std::abs(steps - whole) <= 1e-6 * whole
               ? static_cast<std::int64_t>(whole)
               : 0;
}

void check_periodicity(PeriodicReport& p, const std::vector<std::vector<double>>& rows,
                       double tolerance) {
    const auto period = static_cast<std::size_t>(p.period_steps);
    if (period == 0 || rows.size() < period) return;
    const std::size_t n = rows.size();
    p.averages.assign(rows.back().size(), 0.0);
    for (std::size_t k = n - period; k < n; ++k)
        for (std::size_t e = 0; e < rows[k].size(); ++e)
            p.averages[e] += rows[k][e] / static_cast<double>(period);
    if (n < 2 * period) return;
    double change = 0.0;
    for (std::size_t k = n - period; k < n; ++k)
        for (std::size_t e = 0; e < rows[k].size(); ++e)
            change = std::max(change, std::abs(rows[k][e] - rows[k - period][e]));
    p.largest_change = change;
    if (!p.periodic && change <= tolerance) {
        p.periodic = true;
        p.periodic_at = static_cast<std::int64_t>(n);
    }
}

void write_averages(const std::filesystem::path& path, const PeriodicReport& p,
                    std::int64_t last_step, const std::vector<std::string>& names) {
    std::vector<std::string> columns{"first_step", "last_step",   "period_steps",
                                     "periodic",   "periodic_at", "largest_change"};
    columns.insert(columns.end(), names.begin(), names.end());
    CsvTable table(path, columns);
    std::vector<double> row{static_cast<double>(last_step - p.period_steps + 1),
                            static_cast<double>(last_step),
                            static_cast<double>(p.period_steps),
                            p.periodic ? 1.0 : 0.0,
                            static_cast<double>(p.periodic_at),
                            p.largest_change};
    row.insert(row.end(), p.averages.begin(), p.averages.end());
    table.add_row(row);
    table.flush();
}

void log_periodicity(const PeriodicReport& p) {
    if (p.period_steps > 0 && !p.averages.empty())
        spdlog::info("{} over the last period ({} steps, largest change from the one before "
                     "{:.3g}): averages {}",
                     p.periodic ? fmt::format("periodic since step {}", p.periodic_at)
                                : std::string("NOT periodic"),
                     p.period_steps, p.largest_change, fmt::join(p.averages, ", "));
    else if (p.period_steps > 0)
        spdlog::info("not one whole period run ({} steps a period): no averages", p.period_steps);
}

} // namespace cartwheel
