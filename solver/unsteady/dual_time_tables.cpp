#include "solver/unsteady/dual_time_tables.hpp"

#include "solver/session/pseudo_time_iteration.hpp"

#include <sstream>

namespace cartwheel {

namespace {

/// step, the times and the motion angles (and a free roll's rate): the columns before the
/// coefficients.
std::vector<std::string> leading_forces_columns(int dim, bool free_roll) {
    if (dim != 3) return {"step", "time", "time_nd", "alpha_deg"};
    std::vector<std::string> c{"step", "time", "time_nd", "phi_deg", "delta_deg"};
    if (free_roll) c.push_back("roll_rate_hz");
    return c;
}

std::vector<std::string> forces_columns(int dim, const std::vector<std::string>& coefficients,
                                        const std::vector<Component>& components, bool rolling,
                                        bool free_roll) {
    std::vector<std::string> c = leading_forces_columns(dim, free_roll);
    for (const auto& name : coefficients) c.push_back(name);
    for (const auto& component : components)
        for (const auto& name : coefficients) c.push_back(name + "_" + component.name);
    if (rolling)
        for (const auto& name : coefficients) c.push_back("rolling_" + name);
    return c;
}

std::vector<std::string> history_columns(int dim) {
    std::vector<std::string> c{"step", "cycle"};
    for (const auto& name : residual_column_names(dim)) c.push_back(name);
    return c;
}

const std::vector<std::string> steps_columns{
    "step",          "time_nd",       "inner_cycles",      "orders",
    "wall_s",        "remap_s",       "positivity_guards", "remap_defect",
    "remap_rho_max", "remap_rho_min", "remap_mixed",       "loads_settled"};

} // namespace

template <int Dim>
DualTimeTables<Dim>::DualTimeTables(const std::filesystem::path& folder,
                                    const std::vector<std::string>& coefficient_names,
                                    const std::vector<Component>& components, bool rolling,
                                    bool free_roll)
    : m_coefficient_count(coefficient_names.size()), m_free_roll(free_roll),
      m_forces(folder / "forces.csv",
               forces_columns(Dim, coefficient_names, components, rolling, free_roll)),
      m_history(folder / "history.csv", history_columns(Dim)),
      m_steps(folder / "steps.csv", steps_columns) {}

template <int Dim> void DualTimeTables<Dim>::add_inner_cycle(std::int64_t step, int cycle,
                                                             const Conserved<Dim>& norms) {
    std::vector<double> row{static_cast<double>(step), static_cast<double>(cycle)};
    for (int e = 0; e < Dim + 2; ++e) row.push_back(norms[e]);
    m_history.add_row(row);
}

template <int Dim> void DualTimeTables<Dim>::add_forces(std::int64_t step, double time_column,
                                                        double time_nd, const MotionState<Dim>& m,
                                                        const StepCoefficients& coefficients) {
    std::vector<double> row = Dim == 3 ? std::vector<double>{static_cast<double>(step), time_column,
                                                             time_nd, m.roll_deg, m.deflection_deg}
                                       : std::vector<double>{static_cast<double>(step), time_column,
                                                             time_nd, m.incidence_deg};
    if (Dim == 3 && m_free_roll) row.push_back(m.roll_rate_hz);
    row.insert(row.end(), coefficients.total.begin(), coefficients.total.end());
    for (const auto& cc : coefficients.per_component) row.insert(row.end(), cc.begin(), cc.end());
    row.insert(row.end(), coefficients.rolling_total.begin(), coefficients.rolling_total.end());
    m_forces.add_row(row);
}

template <int Dim> void DualTimeTables<Dim>::add_step(const StepReport& s,
                                                      std::size_t positivity_guards,
                                                      const RemapReport& remap) {
    m_steps.add_row({static_cast<double>(s.step), s.time_nd, static_cast<double>(s.inner_cycles),
                     s.orders, s.seconds, remap.seconds, static_cast<double>(positivity_guards),
                     remap.relative_defect, remap.largest_density_ratio,
                     remap.smallest_density_ratio, static_cast<double>(remap.redistributed),
                     s.loads_settled ? 1.0 : 0.0});
}

template <int Dim> bool DualTimeTables<Dim>::restore(const RestartData<Dim>& r) {
    return m_forces.restore(r.forces_csv) && m_history.restore(r.history_csv) &&
           m_steps.restore(r.steps_csv);
}

template <int Dim> void DualTimeTables<Dim>::store(RestartData<Dim>& r) const {
    r.forces_csv = m_forces.text();
    r.history_csv = m_history.text();
    r.steps_csv = m_steps.text();
}

template <int Dim> void DualTimeTables<Dim>::flush() const {
    m_forces.flush();
    m_history.flush();
    m_steps.flush();
}

template <int Dim> std::vector<std::vector<double>>
DualTimeTables<Dim>::total_coefficients(const std::string& forces_text) const {
    const std::size_t leading = leading_forces_columns(Dim, m_free_roll).size();
    std::vector<std::vector<double>> rows;
    std::istringstream in(forces_text);
    std::string line;
    std::getline(in, line); // the header
    while (std::getline(in, line)) {
        std::vector<double> values;
        std::istringstream fields(line);
        std::string field;
        for (std::size_t k = 0;
             std::getline(fields, field, ',') && k < leading + m_coefficient_count; ++k)
            if (k >= leading) values.push_back(std::stod(field));
        if (values.size() == m_coefficient_count) rows.push_back(std::move(values));
    }
    return rows;
}

template class DualTimeTables<2>;
template class DualTimeTables<3>;

} // namespace cartwheel
