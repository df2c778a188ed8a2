// One test per class of bad input: each edits the valid 3D case (tests/data/casefile), loads
// it and asserts that the one-line InputError names the file and line and the dotted key.
#include "common/casefile/case.hpp"
#include "common/core/error.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/test_paths.hpp"
#include "tests/unit/casefile/case_text.hpp"

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

using test::edited;
using test::line_of;
using test::read_text;
using test::test_data_dir;

/// Loads `text` (test::write_case) and returns the error message; fails the test if it loads.
std::string load_error(const std::string& test, const std::string& text) {
    return test::input_error_of([&] { (void)load_case(test::write_case(test, text)); });
}

/// Asserts "case.toml:LINE: KEY" and `reason` in the message.
void expect_names(const std::string& message, int line, const std::string& key,
                  const std::string& reason) {
    const std::string where = "case.toml:" + std::to_string(line) + ": " + key;
    EXPECT_NE(message.find(where), std::string::npos) << "want '" << where << "' in: " << message;
    EXPECT_NE(message.find(reason), std::string::npos) << "want '" << reason << "' in: " << message;
}

TEST(CaseErrors, UnknownKey) {
    const std::string text = edited("mach = 1.6\n", "mach = 1.6\nmachh = 2.0\n");
    expect_names(load_error("unknown_key", text), line_of(text, "machh"), "freestream.machh",
                 "unknown key");
}

TEST(CaseErrors, UnknownSection) {
    const std::string text = edited("[freestream]", "[freestrem]");
    expect_names(load_error("unknown_section", text), line_of(text, "[freestrem]"), "freestrem",
                 "unknown section");
}

TEST(CaseErrors, UnknownKeyInsideAShapeRecipe) {
    const std::string text = edited("shape = \"missile\"\n", "shape = \"missile\"\nwings = 3\n");
    expect_names(load_error("recipe_key", text), line_of(text, "wings"), "geometry.part[0].wings",
                 "unknown key");
}

TEST(CaseErrors, WrongType) {
    const std::string text = edited("mach = 1.6", "mach = \"fast\"");
    expect_names(load_error("wrong_type", text), line_of(text, "mach = "), "freestream.mach",
                 "expected a number");
}

TEST(CaseErrors, MachNotPositive) {
    const std::string text = edited("mach = 1.6", "mach = 0.0");
    expect_names(load_error("mach", text), line_of(text, "mach = "), "freestream.mach",
                 "must be > 0");
}

TEST(CaseErrors, PositivityFloorOutsideZeroToOne) {
    for (const char* value : {"1.0", "-0.1"}) {
        const std::string text = edited("[output]", std::string("[solver]\npositivity_floor = ") +
                                                        value + "\n\n[output]");
        expect_names(load_error("positivity_floor", text), line_of(text, "positivity_floor"),
                     "solver.positivity_floor", "must be");
    }
}

TEST(CaseErrors, CorrectionSmoothingOutsideZeroToTen) {
    for (const char* value : {"-0.5", "10.5"}) {
        const std::string text = edited(
            "[output]", std::string("[solver]\ncorrection_smoothing = ") + value + "\n\n[output]");
        expect_names(load_error("correction_smoothing", text),
                     line_of(text, "correction_smoothing"), "solver.correction_smoothing",
                     "must be");
    }
}

TEST(CaseErrors, DivergenceOrdersOutsideZeroTo300OrUnsteady) {
    std::string steady = read_text(test_data_dir() / "solver" / "naca0012_m08.toml");
    const std::string time = "[time]\n";
    const std::size_t at = steady.find(time);
    ASSERT_NE(at, std::string::npos);
    for (const char* value : {"0.0", "301"}) {
        std::string text = steady;
        text.insert(at + time.size(), std::string("divergence_orders = ") + value + "\n");
        expect_names(load_error("divergence_orders", text), line_of(text, "divergence_orders"),
                     "time.divergence_orders", "must be");
    }
    const std::string unsteady = edited(time, time + "divergence_orders = 8\n");
    expect_names(load_error("divergence_orders_unsteady", unsteady),
                 line_of(unsteady, "divergence_orders"), "time.divergence_orders",
                 "only with mode = \"steady\"");
}

TEST(CaseErrors, LoadsWindowBelowTwoToleranceNotPositiveOrAloneOrUnsteady) {
    std::string steady = read_text(test_data_dir() / "solver" / "naca0012_m08.toml");
    const std::string time = "[time]\n";
    const std::size_t at = steady.find(time);
    ASSERT_NE(at, std::string::npos);
    auto with = [&](const std::string& lines) {
        std::string text = steady;
        text.insert(at + time.size(), lines);
        return text;
    };
    for (const char* value : {"1", "0"}) {
        const std::string text = with(std::string("loads_window = ") + value + "\n");
        expect_names(load_error("loads_window", text), line_of(text, "loads_window"),
                     "time.loads_window", "must be");
    }
    for (const char* value : {"0.0", "2.0"}) {
        const std::string text =
            with(std::string("loads_window = 50\nloads_tolerance = ") + value + "\n");
        expect_names(load_error("loads_tolerance", text), line_of(text, "loads_tolerance"),
                     "time.loads_tolerance", "must be");
    }
    const std::string alone = with("loads_tolerance = 1e-4\n");
    expect_names(load_error("loads_tolerance_alone", alone), line_of(alone, "loads_tolerance"),
                 "time.loads_tolerance", "needs loads_window");
    const std::string unsteady = edited(time, time + "loads_window = 50\n");
    expect_names(load_error("loads_window_unsteady", unsteady), line_of(unsteady, "loads_window"),
                 "time.loads_window", "only with mode = \"steady\"");
}

TEST(CaseErrors, TimeStaticOutOfRangeUnknownAloneOrSteady) {
    for (const char* line : {"cycles = 0", "residual_drop = 0.0", "loads_window = 1"}) {
        const std::string text = edited({}) + "\n[time.static]\n" + line + "\n";
        const std::string key = std::string(line).substr(0, std::string(line).find(' '));
        expect_names(load_error("time_static", text), line_of(text, line), "time.static." + key,
                     "must be");
    }
    const std::string unknown = edited({}) + "\n[time.static]\ninner_cycles = 5\n";
    expect_names(load_error("time_static_unknown", unknown), line_of(unknown, "inner_cycles = 5"),
                 "time.static.inner_cycles", "unknown key");
    const std::string alone = edited({}) + "\n[time.static]\nloads_tolerance = 1e-4\n";
    expect_names(load_error("time_static_alone", alone), line_of(alone, "loads_tolerance"),
                 "time.static.loads_tolerance", "needs loads_window");
    const std::string steady = read_text(test_data_dir() / "solver" / "naca0012_m08.toml") +
                               "\n[time.static]\ncycles = 10\n";
    expect_names(load_error("time_static_steady", steady), line_of(steady, "[time.static]"),
                 "time.static", "only with mode = \"unsteady\"");
}

TEST(CaseErrors, InnerLoadsWindowBelowTwoToleranceNotPositiveOrAloneOrSteady) {
    const std::string time = "[time]\n";
    for (const char* value : {"1", "0"}) {
        const std::string text =
            edited(time, time + std::string("inner_loads_window = ") + value + "\n");
        expect_names(load_error("inner_loads_window", text), line_of(text, "inner_loads_window"),
                     "time.inner_loads_window", "must be");
    }
    for (const char* value : {"0.0", "2.0"}) {
        const std::string text =
            edited(time, time + std::string("inner_loads_window = 3\ninner_loads_tolerance = ") +
                             value + "\n");
        expect_names(load_error("inner_loads_tolerance", text),
                     line_of(text, "inner_loads_tolerance"), "time.inner_loads_tolerance",
                     "must be");
    }
    const std::string alone = edited(time, time + "inner_loads_tolerance = 1e-4\n");
    expect_names(load_error("inner_loads_tolerance_alone", alone),
                 line_of(alone, "inner_loads_tolerance"), "time.inner_loads_tolerance",
                 "needs inner_loads_window");
    std::string steady = read_text(test_data_dir() / "solver" / "naca0012_m08.toml");
    const std::size_t at = steady.find(time);
    ASSERT_NE(at, std::string::npos);
    steady.insert(at + time.size(), "inner_loads_window = 3\n");
    expect_names(load_error("inner_loads_window_steady", steady),
                 line_of(steady, "inner_loads_window"), "time.inner_loads_window",
                 "only with mode = \"unsteady\"");
}

TEST(CaseErrors, GammaNotAboveOne) {
    const std::string text = edited("mach = 1.6\n", "mach = 1.6\ngamma = 1.0\n");
    expect_names(load_error("gamma", text), line_of(text, "gamma"), "freestream.gamma",
                 "must be > 1");
}

TEST(CaseErrors, NegativeSize) {
    const std::string text = edited("radius = 2.0", "radius = -2.0");
    expect_names(load_error("radius", text), line_of(text, "radius = -2.0"), "refine[2].radius",
                 "must be > 0");
    const std::string length = edited("length = 1.0 ", "length = -1.0 ");
    expect_names(load_error("length", length), line_of(length, "length = -1.0"), "reference.length",
                 "must be > 0");
}

TEST(CaseErrors, DeflectionBeyondActuatorLimit) {
    const std::string text = edited("{ roll_deg = 190.0, command_deg = 15.0 }",
                                    "{ roll_deg = 190.0, command_deg = 20.0 }");
    expect_names(load_error("deflection", text), line_of(text, "command_deg = 20.0"),
                 "motion.canards.events[1].command_deg", "beyond the actuator limit");
}

TEST(CaseErrors, ScheduleThatCannotBePeriodic) {
    // Schedule 1 ends on +15 (reached at 256 deg): starting at -15 is not periodic.
    const std::string text = edited("initial_deg = 15.0", "initial_deg = -15.0");
    expect_names(load_error("periodic", text), line_of(text, "initial_deg"),
                 "motion.canards.initial_deg", "cannot be periodic");
}

TEST(CaseErrors, DomainLoNotBelowHi) {
    const std::string text = edited("hi = [44.0, 16.0, 16.0]", "hi = [44.0, 16.0, -16.0]");
    expect_names(load_error("lo_hi", text), line_of(text, "hi = [44.0"), "domain.hi",
                 "hi[2] = -16 must be > lo[2] = -16");
}

TEST(CaseErrors, MissingFreestream) {
    std::string text = read_text(test::casefile_data() / "rm1_schedule1.toml");
    const std::size_t a = text.find("[freestream]"), b = text.find("[reference]");
    text.erase(a, b - a);
    // A missing section has no line of its own: the document's (line 1) is named.
    expect_names(load_error("no_freestream", text), 1, "(top level)",
                 "missing section [freestream]");
}

TEST(CaseErrors, ComponentSettingForUnknownName) {
    const std::string text = edited("[geometry.component.sting]", "[geometry.component.stinger]");
    expect_names(load_error("component", text), line_of(text, "stinger"),
                 "geometry.component.stinger", "no part produces a component named 'stinger'");
}

TEST(CaseErrors, CanardComponentUnknown) {
    const std::string text = edited("components = [\"canard_left\", \"canard_right\"]",
                                    "components = [\"canard_left\", \"canard_centre\"]");
    expect_names(load_error("canard_component", text), line_of(text, "canard_centre"),
                 "motion.canards.components", "'canard_centre'");
}

TEST(CaseErrors, DuplicateComponentName) {
    const std::string text = edited("names = { 1 = \"sting\" }", "names = { 1 = \"body\" }");
    expect_names(load_error("duplicate", text), line_of(text, "file = \"sting.tri\""),
                 "geometry.part[1].file", "component 'body' is also produced by geometry.part[0]");
}

TEST(CaseErrors, VectorSizeVersusDimension) {
    const std::string text =
        edited("moment_centre = [10.0, 0.0, 0.0]", "moment_centre = [10.0, 0.0]");
    expect_names(load_error("vector_size", text), line_of(text, "moment_centre"),
                 "reference.moment_centre", "expected 3 numbers");
}

TEST(CaseErrors, MissingSurfaceFile) {
    const std::string text = edited("file = \"sting.tri\"", "file = \"stinger.tri\"");
    expect_names(load_error("no_file", text), line_of(text, "stinger.tri"), "geometry.part[1].file",
                 "no such file");
}

TEST(CaseErrors, MotionNeedsUnsteadyTime) {
    const std::string text = edited("mode = \"unsteady\"", "mode = \"steady\"");
    expect_names(load_error("steady", text), line_of(text, "mode = \"steady\""), "time.mode",
                 "needs mode = \"unsteady\"");
}

TEST(CaseErrors, MotionNeedsTheTimeScale) {
    const std::string text = edited("length_m = 0.08613", "");
    // The speed of sound alone (from temperature_k) is not a time scale: [reference] is named.
    expect_names(load_error("time_scale", text), line_of(text, "[reference]"), "reference",
                 "missing key 'length_m'");
}

TEST(CaseErrors, TomlSyntax) {
    const std::string text = edited("mach = 1.6", "mach = = 1.6");
    const std::string message = load_error("syntax", text);
    EXPECT_NE(message.find("case.toml:" + std::to_string(line_of(text, "mach = ="))),
              std::string::npos)
        << message;
}

TEST(CaseErrors, MeshRefinementSettingsAreChecked) {
    const std::string levels = edited("max_level = 9\n", "max_level = 9\nfeature_levels = 7\n");
    expect_names(load_error("feature_levels", levels), line_of(levels, "feature_levels"),
                 "geometry.feature_levels", "must be in [0, 4]");
    const std::string angle = edited("max_level = 9\n", "max_level = 9\nfeature_angle_deg = 0\n");
    expect_names(load_error("feature_angle", angle), line_of(angle, "feature_angle_deg"),
                 "geometry.feature_angle_deg", "must be in (0, 180)");
    const std::string buffers = edited("max_level = 9\n", "max_level = 9\nbuffer_layers = 2.5\n");
    expect_names(load_error("buffer_layers", buffers), line_of(buffers, "buffer_layers"),
                 "geometry.buffer_layers", "expected an integer");
}

} // namespace
} // namespace cartwheel
