// Runs build/bin/{mesher,remap,solver} as a user would and checks the contract of
// DESIGN.md: --help describes real options; bad input exits non-zero with one line on stderr
// naming what is wrong, and leaves no output file.
#include "common/io/container.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "tests/support/test_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace cartwheel;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

namespace {

/// A one-cell 3D mesh of case `name` (structurally valid, geometry trivial).
void write_one_cell_mesh(const fs::path& path, const std::string& name) {
    CartesianMesh<3> m;
    m.lo = {-4.0, -4.0, -4.0};
    m.hi = {4.0, 4.0, 4.0};
    m.root_cells = {1, 1, 1};
    m.morton = {0};
    m.level = {0};
    m.region = {0};
    m.flags = {0};
    m.volume = {512.0};
    m.centroid = {{{0.0, 0.0, 0.0}}};
    m.case_name = name;
    write_mesh(path, m);
}

struct Outcome {
    int status = -1;
    std::string out;
    std::string err;
    /// Lines of stderr (without the final newline).
    std::vector<std::string> err_lines() const {
        std::vector<std::string> lines;
        std::istringstream in(err);
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        return lines;
    }
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Outcome run(const std::string& program, const std::string& args, const fs::path& dir) {
    const fs::path out = dir / "stdout.txt";
    const fs::path err = dir / "stderr.txt";
    const std::string command = test::program(program).string() + " " + args + " >" + out.string() +
                                " 2>" + err.string() + " </dev/null";
    const int raw = std::system(command.c_str());
    Outcome r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
}

std::string data(const std::string& relative) {
    return (test::test_data_dir() / relative).string();
}

/// Files left in `dir` (the test's own scratch folder).
std::size_t files_in(const fs::path& dir) {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

/// The reason is one line, the last on stderr (progress messages may come before it), and it
/// is the only error line.
void expect_one_line_error(const Outcome& r, const std::string& program, int status) {
    EXPECT_EQ(r.status, status) << r.err;
    const std::vector<std::string> lines = r.err_lines();
    ASSERT_FALSE(lines.empty());
    EXPECT_THAT(lines.back(), StartsWith(program + ": error: ")) << r.err;
    const auto errors = std::count_if(lines.begin(), lines.end(), [](const std::string& l) {
        return l.find(": error: ") != std::string::npos;
    });
    EXPECT_EQ(errors, 1) << r.err;
}

} // namespace

TEST(Cli, HelpDescribesRealOptions) {
    const fs::path dir = test::scratch_dir("cli_help");
    Outcome m = run("mesher", "--help", dir);
    EXPECT_EQ(m.status, 0);
    for (const char* option : {"--step", "--output", "--vtk", "geometry", "check", "shape"})
        EXPECT_THAT(m.out, HasSubstr(option));
    Outcome r = run("remap", "--help", dir);
    EXPECT_EQ(r.status, 0);
    for (const char* option : {"mesh_n", "mesh_n1", "--output", "--paper-swept-cells"})
        EXPECT_THAT(r.out, HasSubstr(option));
    Outcome s = run("solver", "--help", dir);
    EXPECT_EQ(s.status, 0);
    for (const char* option : {"--mesh", "--restart", "--threads"})
        EXPECT_THAT(s.out, HasSubstr(option));
    Outcome c = run("mesher", "check --help", dir);
    EXPECT_EQ(c.status, 0);
    EXPECT_THAT(c.out, HasSubstr("--repair"));
}

TEST(Cli, UsageErrorsAreOneLine) {
    const fs::path dir = test::scratch_dir("cli_usage");
    expect_one_line_error(run("remap", "only_one_file", dir), "remap", 2);
    expect_one_line_error(run("solver", data("cli/sphere.toml"), dir), "solver", 2); // no --mesh
    expect_one_line_error(run("mesher", "--no-such-option", dir), "mesher", 2);
}

TEST(Cli, MesherCheckRefusesBadSurfacesWithoutOutput) {
    const fs::path dir = test::scratch_dir("cli_check_bad");
    const std::pair<const char*, const char*> cases[] = {
        {"geometry/bad_open.tri", "open"},
        {"geometry/bad_inward.tri", "inward"},
        {"geometry/bad_nonfinite.tri", "finite"},
        {"geometry/bad_truncated.tri", "bad_truncated.tri"},
        {"geometry/bad_index_zero.tri", "triangle"},
    };
    for (const auto& [file, word] : cases) {
        const fs::path out = dir / "out.tri";
        Outcome r = run("mesher", "check " + data(file) + " -o " + out.string(), dir);
        SCOPED_TRACE(file);
        expect_one_line_error(r, "mesher", 1);
        EXPECT_THAT(r.err, HasSubstr(word));
        EXPECT_EQ(files_in(dir), 0u) << "an output file was left behind";
    }
}

TEST(Cli, MesherCheckReadsRealCart3dFiles) {
    const fs::path dir = test::scratch_dir("cli_check_real");
    Outcome r = run("mesher",
                    "check " + (test::shared_dir() / "data/cart3d/bullet.tri").string() +
                        " --vtp " + (dir / "bullet.vtp").string(),
                    dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr("4890 triangles"));
    EXPECT_THAT(r.err, HasSubstr("enclosed volume: 24.04"));
    EXPECT_TRUE(fs::exists(dir / "bullet.vtp"));
}

TEST(Cli, MesherShapeBuildsAndReports) {
    const fs::path dir = test::scratch_dir("cli_shape");
    Outcome r =
        run("mesher", "shape sphere radius=0.5 subdivisions=2 -o " + (dir / "s.tri").string(), dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr("320 triangles"));
    Outcome again = run("mesher", "check " + (dir / "s.tri").string(), dir);
    EXPECT_EQ(again.status, 0) << again.err;

    Outcome list = run("mesher", "shape --list", dir);
    EXPECT_EQ(list.status, 0);
    EXPECT_THAT(list.out, HasSubstr("missile"));
    EXPECT_THAT(list.out, HasSubstr("naca4"));

    Outcome bad = run("mesher", "shape sphere radius=-1 -o " + (dir / "bad.tri").string(), dir);
    expect_one_line_error(bad, "mesher", 1);
    EXPECT_THAT(bad.err, HasSubstr("radius"));
    EXPECT_FALSE(fs::exists(dir / "bad.tri"));
}

TEST(Cli, MesherGeometryNamesTheBadKeyAndLine) {
    const fs::path dir = test::scratch_dir("cli_geometry_bad");
    Outcome r =
        run("mesher", "geometry " + data("cli/typo.toml") + " -o " + (dir / "g.tri").string(), dir);
    expect_one_line_error(r, "mesher", 1);
    EXPECT_THAT(r.err, HasSubstr("typo.toml:14: freestream.alpah_deg: unknown key"));
    EXPECT_EQ(files_in(dir), 0u);
}

TEST(Cli, MesherMeshesACase) {
    const fs::path dir = test::scratch_dir("cli_mesh_mode");
    Outcome r = run("mesher",
                    data("cli/sphere.toml") + " -o " + (dir / "m.cwm").string() + " --vtk " +
                        (dir / "m.vtu").string(),
                    dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr("relative error"));
    EXPECT_TRUE(fs::exists(dir / "m.cwm"));
    EXPECT_TRUE(fs::exists(dir / "m.vtu"));
    EXPECT_TRUE(fs::exists(dir / "m_surface.vtp"));
    // The mesh is what the solver reads: a few steady cycles on it write the loads, the
    // history and a restart file.
    Outcome s = run("solver",
                    data("cli/sphere.toml") + " --mesh " + (dir / "m.cwm").string() + " -o " +
                        (dir / "out").string() + " --cycles 4",
                    dir);
    EXPECT_EQ(s.status, 0) << s.err;
    EXPECT_THAT(s.err, HasSubstr("4 cycles"));
    for (const char* name : {"forces.csv", "history.csv", "restart.cwr"})
        EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
    std::ifstream forces(dir / "out" / "forces.csv");
    std::string header;
    std::getline(forces, header);
    EXPECT_THAT(header, HasSubstr("step,time,phi_deg,delta_deg,CA,CN,CY,Cl,Cm,Cn"));

    Outcome bad = run("mesher", data("cli/typo.toml") + " -o " + (dir / "bad.cwm").string(), dir);
    expect_one_line_error(bad, "mesher", 1);
    EXPECT_FALSE(fs::exists(dir / "bad.cwm"));
}

TEST(Cli, SolverMarksLeavesAndMesherRefinesThem) {
    const fs::path dir = test::scratch_dir("cli_adaptation");
    const std::string c = data("cli/sphere.toml");
    ASSERT_EQ(run("mesher", c + " -o " + (dir / "m0.cwm").string(), dir).status, 0);
    // A few cycles leave some numerical vorticity about the sphere; a tiny threshold marks it.
    Outcome s = run("solver",
                    c + " --mesh " + (dir / "m0.cwm").string() + " -o " + (dir / "out").string() +
                        " --cycles 3 --refine-marks " + (dir / "marks.cwk").string() +
                        " --mark-threshold 1e-4",
                    dir);
    EXPECT_EQ(s.status, 0) << s.err;
    EXPECT_THAT(s.err, HasSubstr("leaves marked"));
    EXPECT_THAT(s.err, HasSubstr("undivided vorticity"));
    ASSERT_TRUE(fs::exists(dir / "marks.cwk"));
    Outcome m = run("mesher",
                    c + " -o " + (dir / "m1.cwm").string() + " --refine-marks " +
                        (dir / "marks.cwk").string(),
                    dir);
    EXPECT_EQ(m.status, 0) << m.err;
    EXPECT_THAT(m.err, HasSubstr("refining refinement marks of level"));
    EXPECT_GT(fs::file_size(dir / "m1.cwm"), fs::file_size(dir / "m0.cwm"));
    // Marks belong to their case; the marking options need a marks file.
    {
        std::ifstream in(c);
        std::stringstream text;
        text << in.rdbuf();
        std::string other = text.str();
        other.replace(other.find("name = \"sphere\""), 15, "name = \"sphere-2\"");
        std::ofstream(dir / "other.toml") << other;
    }
    Outcome foreign = run("mesher",
                          (dir / "other.toml").string() + " -o " + (dir / "m2.cwm").string() +
                              " --refine-marks " + (dir / "marks.cwk").string(),
                          dir);
    expect_one_line_error(foreign, "mesher", 1);
    EXPECT_THAT(foreign.err, HasSubstr("marks of case 'sphere', not of 'sphere-2'"));
    EXPECT_FALSE(fs::exists(dir / "m2.cwm"));
    expect_one_line_error(run("solver",
                              c + " --mesh " + (dir / "m0.cwm").string() + " -o " +
                                  (dir / "out2").string() + " --cycles 1 --mark-wall-layers 1",
                              dir),
                          "solver", 1);
    expect_one_line_error(run("solver",
                              c + " --mesh " + (dir / "m0.cwm").string() + " -o " +
                                  (dir / "out2").string() + " --cycles 1 --mark-vortex-cores",
                              dir),
                          "solver", 1);
    // Marks of a finished run, recomputed from its restart without a cycle, where Q > 0 only.
    Outcome cores = run(
        "solver",
        c + " --mesh " + (dir / "m0.cwm").string() + " -o " + (dir / "out5").string() +
            " --restart " + (dir / "out" / "restart.cwr").string() + " --cycles 0 --refine-marks " +
            (dir / "cores.cwk").string() + " --mark-threshold 1e-4 --mark-vortex-cores",
        dir);
    EXPECT_EQ(cores.status, 0) << cores.err;
    EXPECT_THAT(cores.err, HasSubstr("where Q > 0"));
    EXPECT_THAT(cores.err, HasSubstr("no cycle run"));
    EXPECT_THAT(cores.err, HasSubstr("after its 3 cycles, its residual (evaluated at that state)"));
    EXPECT_THAT(cores.err, Not(HasSubstr("asked for")));
    EXPECT_TRUE(fs::exists(dir / "cores.cwk"));
    Outcome reversed = run("solver",
                           c + " --mesh " + (dir / "m0.cwm").string() + " -o " +
                               (dir / "out3").string() + " --cycles 1 --refine-marks " +
                               (dir / "m3.cwk").string() + " --mark-box 1 0 0 -1 1 1",
                           dir);
    expect_one_line_error(reversed, "solver", 1);
    EXPECT_THAT(reversed.err, HasSubstr("--mark-box"));
    // A marks file in a folder that does not exist yet: the folder is made.
    Outcome nested =
        run("solver",
            c + " --mesh " + (dir / "m0.cwm").string() + " -o " + (dir / "out4").string() +
                " --cycles 1 --refine-marks " + (dir / "new" / "folder" / "marks.cwk").string(),
            dir);
    EXPECT_EQ(nested.status, 0) << nested.err;
    EXPECT_TRUE(fs::exists(dir / "new" / "folder" / "marks.cwk"));
}

// Ctrl-C (SIGINT) ends a long steady run after its current cycle, with its restart file and
// tables written; the run exits with 130 and names the restart to go on from, and going on
// from it works. (A bounded wait for the first cycle's log line, then the signal.)
TEST(Cli, SolverInterruptedBySigintWritesItsFilesAndResumes) {
    const fs::path dir = test::scratch_dir("cli_interrupt");
    // The sphere case with a residual drop it never reaches, so only the signal ends the run.
    const std::string c = (dir / "case.toml").string();
    std::ofstream(c) << slurp(data("cli/sphere.toml")) << "\n[time]\nresidual_drop = 16\n";
    ASSERT_EQ(run("mesher", c + " -o " + (dir / "m.cwm").string(), dir).status, 0);
    const fs::path err = dir / "interrupted_stderr.txt";
    const std::string solve = test::program("solver").string() + " " + c + " --mesh " +
                              (dir / "m.cwm").string() + " -o " + (dir / "out").string() +
                              " --cycles 1000000 --threads 1";
    // Job control on (set -m): a background job of a shell without it ignores SIGINT.
    const fs::path script = dir / "interrupt.sh";
    std::ofstream(script) << "set -m\n"
                          << solve << " 2>" << err.string() << " >/dev/null </dev/null &\n"
                          << "pid=$!\n"
                          << "for i in $(seq 600); do\n"
                          << "  grep -q 'cycle     1 ' " << err.string() << " && break\n"
                          << "  kill -0 $pid 2>/dev/null || break\n"
                          << "  sleep 0.1\n"
                          << "done\n"
                          << "kill -INT $pid\n"
                          << "wait $pid\n";
    const int raw = std::system(("bash " + script.string()).c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    const std::string log = slurp(err);
    EXPECT_EQ(WEXITSTATUS(raw), 130) << log;
    EXPECT_THAT(log, HasSubstr("stop requested after cycle"));
    EXPECT_THAT(log, HasSubstr("interrupted by SIGINT after cycle"));
    EXPECT_THAT(log, HasSubstr("--restart " + (dir / "out" / "restart.cwr").string()));
    for (const char* name : {"forces.csv", "history.csv", "restart.cwr", "solution.vtu"})
        EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
    // Going on from the restart for two more cycles (--cycles counts the restart's too).
    std::ifstream history(dir / "out" / "history.csv");
    std::size_t rows = 0;
    for (std::string line; std::getline(history, line);) ++rows;
    ASSERT_GE(rows, 2u); // the header and at least one cycle
    const std::size_t done = rows - 1;
    Outcome more =
        run("solver",
            c + " --mesh " + (dir / "m.cwm").string() + " -o " + (dir / "out2").string() +
                " --restart " + (dir / "out" / "restart.cwr").string() + " --cycles " +
                std::to_string(done + 2) + " --threads 1",
            dir);
    EXPECT_EQ(more.status, 0) << more.err;
    EXPECT_THAT(more.err, HasSubstr("resuming from"));
    EXPECT_THAT(more.err, HasSubstr(std::to_string(done + 2) + " cycles"));
}

TEST(Cli, MesherRefusesBadGeometryWithoutOutput) {
    const fs::path dir = test::scratch_dir("cli_mesh_bad_geometry");
    const std::pair<const char*, const char*> cases[] = {
        {"cli/mesh_bad_open.toml", "bad_open.tri: component 'component_3': triangle 3"},
        {"cli/mesh_bad_inward.toml", "faces inward"},
        {"cli/mesh_bad_self_intersecting.toml", "triangles 3 and 18 intersect"},
        {"cli/mesh_outside.toml", "must lie strictly inside the domain"},
    };
    for (const auto& [file, words] : cases) {
        SCOPED_TRACE(file);
        Outcome r = run("mesher",
                        data(file) + " -o " + (dir / "m.cwm").string() + " --vtk " +
                            (dir / "m.vtu").string(),
                        dir);
        expect_one_line_error(r, "mesher", 1);
        EXPECT_THAT(r.err, HasSubstr(words));
        EXPECT_EQ(files_in(dir), 0u) << "an output file was left behind";
    }
}

TEST(Cli, SolverRefusesNoFreestreamAForeignOrTruncatedMeshAndAMeshAsRestart) {
    const fs::path dir = test::scratch_dir("cli_solver");
    write_one_cell_mesh(dir / "mesh.cwm", "sphere");
    Outcome r = run("solver",
                    data("cli/no_freestream.toml") + " --mesh " + (dir / "mesh.cwm").string(), dir);
    expect_one_line_error(r, "solver", 1);
    EXPECT_THAT(r.err, HasSubstr("freestream"));

    Outcome other =
        run("solver",
            data("casefile/rm1_schedule1.toml") + " --mesh " + (dir / "mesh.cwm").string(), dir);
    expect_one_line_error(other, "solver", 1);
    EXPECT_THAT(other.err, HasSubstr("is a mesh of case 'sphere'"));

    // A truncated mesh: one line naming the file, nothing written.
    const fs::path cut = test::scratch_dir("cli_solver_truncated") / "mesh.cwm";
    fs::copy_file(dir / "mesh.cwm", cut);
    fs::resize_file(cut, fs::file_size(cut) - 100);
    Outcome truncated = run(
        "solver",
        data("cli/sphere.toml") + " --mesh " + cut.string() + " -o " + (dir / "out").string(), dir);
    expect_one_line_error(truncated, "solver", 1);
    EXPECT_THAT(truncated.err, HasSubstr("truncated"));

    EXPECT_EQ(files_in(dir), 1u); // only the mesh we wrote

    Outcome mesh_as_restart =
        run("solver",
            data("cli/sphere.toml") + " --mesh " + (dir / "mesh.cwm").string() + " --restart " +
                (dir / "mesh.cwm").string() + " -o " + (dir / "out").string(),
            dir);
    expect_one_line_error(mesh_as_restart, "solver", 1);
    EXPECT_THAT(mesh_as_restart.err, HasSubstr("restart"));
}

TEST(Cli, RemapRefusesTruncatedAndForeignFilesAndWritesAnOperator) {
    const fs::path dir = test::scratch_dir("cli_remap");
    write_one_cell_mesh(dir / "a.cwm", "sphere");
    fs::copy_file(dir / "a.cwm", dir / "b.cwm");
    fs::resize_file(dir / "b.cwm", fs::file_size(dir / "b.cwm") - 100);
    const fs::path op = dir / "op.cwo";
    Outcome r =
        run("remap",
            (dir / "a.cwm").string() + " " + (dir / "b.cwm").string() + " -o " + op.string(), dir);
    expect_one_line_error(r, "remap", 1);
    EXPECT_THAT(r.err, HasSubstr("truncated"));
    Outcome foreign =
        run("remap",
            (dir / "a.cwm").string() + " " + data("geometry/cube.tri") + " -o " + op.string(), dir);
    expect_one_line_error(foreign, "remap", 1);
    EXPECT_THAT(foreign.err, HasSubstr("not a cartwheel container"));
    EXPECT_FALSE(fs::exists(op));

    write_one_cell_mesh(dir / "c.cwm", "sphere");
    Outcome valid =
        run("remap",
            (dir / "a.cwm").string() + " " + (dir / "c.cwm").string() + " -o " + op.string(), dir);
    // Two valid meshes of the same grid: the operator is written (identical meshes: the
    // identity, stored without a matrix).
    EXPECT_EQ(valid.status, 0) << valid.err;
    EXPECT_TRUE(fs::exists(op));
}

namespace {

/// The last row of a forces.csv, by column name.
std::map<std::string, double> last_forces_row(const fs::path& forces) {
    std::ifstream in(forces);
    std::string header, line, last;
    std::getline(in, header);
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    std::map<std::string, double> row;
    std::istringstream names(header), values(last);
    for (std::string name, value;
         std::getline(names, name, ',') && std::getline(values, value, ',');)
        row[name] = std::stod(value);
    return row;
}

} // namespace

// The sequential-static solve of a rolling case at a step holds the body at the step's roll by
// turning the freestream into the mesh axes, and reports its loads in the non-rolling frame, as
// the dynamic run does. A body of revolution on a mesh symmetric under a quarter turn then has
// the same loads at every quarter turn: a turn the wrong way round would give -C_N at 90 and
// 270 deg; loads left in the mesh axes would show C_N as C_Y.
TEST(Cli, SolverStaticStepsOfARollingBodyOfRevolutionHaveTheSameLoadsAtEveryQuarterTurn) {
    const fs::path dir = test::scratch_dir("cli_static_step");
    const std::string c = data("cli/rolling_body.toml");
    const fs::path mesh = dir / "mesh.cwm";
    ASSERT_EQ(run("mesher", c + " -o " + mesh.string(), dir).status, 0);
    std::map<int, std::map<std::string, double>> at;
    for (int step : {0, 1, 3}) {
        const fs::path out = dir / ("step_" + std::to_string(step));
        Outcome s = run("solver",
                        c + " --mesh " + mesh.string() + " --static-step " + std::to_string(step) +
                            " --vtk surface -o " + out.string(),
                        dir);
        ASSERT_EQ(s.status, 0) << s.err;
        EXPECT_THAT(s.err, HasSubstr("converged"));
        EXPECT_TRUE(fs::exists(out / "surface.vtp"));
        EXPECT_FALSE(fs::exists(out / "solution.vtu"));
        at[step] = last_forces_row(out / "forces.csv");
    }
    EXPECT_NEAR(at[1]["phi_deg"], 90.0, 1e-9);
    EXPECT_NEAR(at[3]["phi_deg"], 270.0, 1e-9);
    EXPECT_NEAR(at[1]["time"], 0.005, 1e-15); // a quarter of 1/50 s
    const double cn = at[0]["CN"];
    EXPECT_GT(cn, 0.1); // alpha 3 deg: a normal force, no side force
    EXPECT_LT(std::abs(at[0]["CY"]), 1e-4);
    for (int step : {1, 3})
        for (const char* name : {"CA", "CN", "CY", "Cl", "Cm", "Cn"})
            EXPECT_NEAR(at[step][name], at[0][name], 1e-5) << name << " at step " << step;

    // Refused, one line each: a steady case (static already); a premeshed case on one mesh (the
    // step's own mesh comes from --plan); --vtk on a dual-time run.
    write_one_cell_mesh(dir / "sphere.cwm", "sphere");
    Outcome steady = run("solver",
                         data("cli/sphere.toml") + " --mesh " + (dir / "sphere.cwm").string() +
                             " --static-step 1",
                         dir);
    expect_one_line_error(steady, "solver", 1);
    EXPECT_THAT(steady.err, HasSubstr("steady already"));
    write_one_cell_mesh(dir / "rm1.cwm", "rm1-schedule1-8.75Hz");
    Outcome premeshed = run("solver",
                            data("casefile/rm1_schedule1.toml") + " --mesh " +
                                (dir / "rm1.cwm").string() + " --static-step 3",
                            dir);
    expect_one_line_error(premeshed, "solver", 1);
    EXPECT_THAT(premeshed.err, HasSubstr("give --plan"));
    Outcome vtk = run("solver", c + " --mesh " + mesh.string() + " --vtk none", dir);
    expect_one_line_error(vtk, "solver", 1);
    EXPECT_THAT(vtk.err, HasSubstr("--vtk is for steady and static-step runs"));
}
