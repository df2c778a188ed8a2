#include "tests/cli/pipeline_harness.hpp"

#include "common/core/error.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "common/mesh/mesh_difference.hpp"
#include "remap/operator/remap_operator.hpp"
#include "tests/support/test_paths.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace cartwheel::test {

Shell sh(const std::string& command) {
    Shell r;
    FILE* pipe = ::popen((command + " 2>&1 </dev/null").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        r.out.append(buffer, n);
    const int raw = ::pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return r;
}

pid_t start_group(const std::string& command) {
    // Children orphaned by a signal to their group come to this process, not to init (which in
    // a container may never reap them), so wait_until_group_gone can reap them.
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setpgid(0, 0);
        ::execl("/bin/sh", "sh", "-c", (command + " >/dev/null 2>&1").c_str(),
                static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::setpgid(pid, pid);
    return pid;
}

bool wait_until_group_gone(pid_t group, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    ::waitpid(group, &status, 0); // the leader, our child
    while (true) {
        // Reap the group's orphans (ours as the subreaper): a zombie still counts for kill().
        while (::waitpid(-group, &status, WNOHANG) > 0) continue;
        if (::kill(-group, 0) != 0) return true;
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> make_words(const fs::path& file, const std::string& name) {
    std::string text = slurp(file), joined;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
            joined += ' ';
            ++i;
        } else {
            joined += text[i];
        }
    }
    std::istringstream lines(joined);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(name + " := ", 0) != 0) continue;
        std::istringstream words(line.substr(name.size() + 4));
        std::vector<std::string> out;
        for (std::string w; words >> w;) out.push_back(w);
        return out;
    }
    ADD_FAILURE() << name << " not in " << file;
    return {};
}

fs::path source_dir() { return test_data_dir().parent_path().parent_path(); }

fs::path copy_case(const std::string& name, const std::string& scratch) {
    const fs::path root = scratch_dir(scratch) / "cases";
    fs::create_directories(root);
    for (const char* f : {"pipeline.mk", "pipeline-summary.sh", "solve-summary.sh"})
        fs::copy_file(source_dir() / "cases" / f, root / f);
    fs::copy(source_dir() / "cases" / name, root / name, fs::copy_options::recursive);
    fs::remove_all(root / name / "out"); // a developer's own run of the case, if any
    return root / name;
}

std::string make_in(const fs::path& dir, const std::string& args) {
    return "make -C " + dir.string() + " BIN=" + (binary_dir() / "bin").string() + " " + args;
}

fs::path plan_mesh(const fs::path& dir, const std::string& name) {
    return dir / "out/meshes" / (name + ".cwm");
}

template <int Dim>
std::vector<fs::path> expect_products_whole(const fs::path& dir, bool operators) {
    std::vector<fs::path> meshes;
    for (const std::string& m : make_words(dir / "out/steps.mk", "PLAN_MESHES")) {
        const fs::path p = plan_mesh(dir, m);
        meshes.push_back(p);
        EXPECT_NO_THROW({
            const StepMesh<Dim> step = read_step_mesh<Dim>(p);
            EXPECT_GT(step.mesh.cell_count(), 0u);
        }) << p;
    }
    for (const std::string& k : make_words(dir / "out/steps.mk", "PLAN_OPERATORS")) {
        if (!operators) break;
        const fs::path p = dir / "out/operators" / (k + ".cwo");
        EXPECT_TRUE(fs::is_regular_file(p) && fs::file_size(p) > 0) << p;
    }
    return meshes;
}

template <int Dim> PlanConservation check_plan_conservation(const fs::path& dir) {
    const fs::path plan = dir / "out/steps.mk";
    constexpr int vars = Dim + 2;
    std::map<std::string, StepMesh<Dim>> held; // the two meshes used last
    std::vector<std::string> order;            // their names, least recently used first
    const auto mesh = [&](const std::string& name) -> const StepMesh<Dim>& {
        if (auto it = held.find(name); it != held.end()) {
            if (order.front() == name) std::swap(order.front(), order.back());
            return it->second;
        }
        if (held.size() == 2) {
            held.erase(order.front());
            order.erase(order.begin());
        }
        order.push_back(name);
        return held.emplace(name, read_step_mesh<Dim>(plan_mesh(dir, name))).first->second;
    };
    PlanConservation result;
    for (const std::string& k : make_words(plan, "PLAN_OPERATORS")) {
        const std::string from = make_words(plan, "PLAN_OPERATOR_FROM." + k).at(0);
        const std::string to = make_words(plan, "PLAN_OPERATOR_TO." + k).at(0);
        const fs::path file = dir / "out/operators" / (k + ".cwo");
        const StepMesh<Dim>& a = mesh(from);
        const StepMesh<Dim>& b = mesh(to);
        try {
            (void)read_remap_operator(file, b.content_id, a.content_id);
        } catch (const InputError&) {
            ++result.refused_swapped;
        }
        const RemapOperator remap = read_remap_operator(file, a.content_id, b.content_id);
        std::vector<double> q(vars * a.mesh.cell_count());
        for (std::size_t i = 0; i < a.mesh.cell_count(); ++i) {
            const auto& x = a.mesh.centroid[i];
            for (int v = 0; v < vars; ++v)
                q[vars * i + static_cast<std::size_t>(v)] =
                    1.0 + 0.1 * (v + 1) * x[0] + 0.05 * x[1] * x[Dim - 1] + 0.01 * v * x[1];
        }
        for (const double d : conservation_defect(remap, a.mesh.volume, b.mesh.volume, q, vars))
            if (std::abs(d) > result.worst) {
                result.worst = std::abs(d);
                result.worst_operator = k;
            }
        ++result.operators;
    }
    return result;
}

template std::vector<fs::path> expect_products_whole<2>(const fs::path&, bool);
template std::vector<fs::path> expect_products_whole<3>(const fs::path&, bool);
template PlanConservation check_plan_conservation<2>(const fs::path&);
template PlanConservation check_plan_conservation<3>(const fs::path&);

} // namespace cartwheel::test
