#include "solver/unsteady/premeshed_plan.hpp"

#include "common/core/error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>

namespace cartwheel {

namespace {

std::vector<std::string> words(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

} // namespace

std::size_t PremeshedPlan::planned_step(std::int64_t step) const {
    const auto planned = static_cast<std::int64_t>(step_mesh.size());
    if (step < 0 || planned == 0) throw InputError("no planned step " + std::to_string(step));
    if (periodic) return static_cast<std::size_t>(step % planned);
    if (planned == 1 && pair_operator.empty()) return 0; // nothing moves relative to the mesh
    if (step >= planned)
        throw InputError(
            fmt::format("{}: plans steps 0..{}, the run needs step {}: re-plan the case "
                        "(mesher plan)",
                        (folder / "steps.mk").string(), planned - 1, step));
    return static_cast<std::size_t>(step);
}

const std::string& PremeshedPlan::operator_into(std::int64_t step) const {
    const std::size_t pair = planned_step(step - 1); // the pair (step - 1, step)
    if (pair >= pair_operator.size())
        throw InputError(fmt::format("{}: no operator planned from step {}",
                                     (folder / "steps.mk").string(), step - 1));
    return pair_operator[pair];
}

PremeshedPlan read_premeshed_plan(const std::filesystem::path& steps_mk) {
    std::ifstream in(steps_mk);
    if (!in) throw InputError(steps_mk.string() + ": cannot be read (run `mesher plan`, or make)");
    std::map<std::string, std::string> values;
    for (std::string line; std::getline(in, line);) {
        // Long lists continue over lines ending in a backslash, as make reads them.
        while (!line.empty() && line.back() == '\\') {
            line.back() = ' ';
            std::string more;
            if (!std::getline(in, more)) break;
            line += more;
        }
        const auto at = line.find(" := ");
        if (line.empty() || line[0] == '#' || at == std::string::npos) continue;
        values[line.substr(0, at)] = line.substr(at + 4);
    }
    auto value = [&](const std::string& key) -> const std::string& {
        const auto it = values.find(key);
        if (it == values.end())
            throw InputError(fmt::format("{}: no {} (not a step plan of `mesher plan`?)",
                                         steps_mk.string(), key));
        return it->second;
    };
    PremeshedPlan plan;
    plan.folder = steps_mk.parent_path();
    plan.case_name = value("PLAN_CASE");
    try {
        plan.dimension = std::stoi(value("PLAN_DIMENSION"));
        plan.run_steps = std::stoll(value("PLAN_RUN_STEPS"));
    } catch (const std::logic_error&) {
        throw InputError(steps_mk.string() + ": malformed PLAN_DIMENSION or PLAN_RUN_STEPS");
    }
    plan.periodic = value("PLAN_PERIODIC") == "yes";
    plan.step_mesh = words(value("PLAN_STEP_MESH"));
    plan.pair_operator = words(value("PLAN_PAIR_OPERATOR"));
    if (plan.step_mesh.empty() ||
        plan.pair_operator.size() + (plan.periodic ? 0 : 1) != plan.step_mesh.size())
        throw InputError(fmt::format("{}: {} planned steps but {} pairs", steps_mk.string(),
                                     plan.step_mesh.size(), plan.pair_operator.size()));

    // Step times from the summary: the lines after the header "step  time_s ...".
    const std::filesystem::path summary = plan.folder / "plan.txt";
    std::ifstream text(summary);
    if (!text) throw InputError(summary.string() + ": cannot be read (written by `mesher plan`)");
    bool table = false;
    for (std::string line; std::getline(text, line);) {
        const auto w = words(line);
        if (!table) {
            table = w.size() >= 2 && w[0] == "step" && w[1] == "time_s";
            continue;
        }
        if (w.size() < 2) continue;
        try {
            plan.step_time_s.push_back(std::stod(w[1]));
        } catch (const std::logic_error&) {
            throw InputError(summary.string() + ": malformed step line: " + line);
        }
    }
    if (plan.step_time_s.size() != plan.step_mesh.size())
        throw InputError(fmt::format("{}: lists {} steps, {} plans {}", summary.string(),
                                     plan.step_time_s.size(), steps_mk.string(),
                                     plan.step_mesh.size()));
    return plan;
}

} // namespace cartwheel
