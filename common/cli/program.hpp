#pragma once
/// \file
/// What every cartwheel executable shares on its command line: -q/--quiet, -v/--verbose,
/// --threads N, --version, and the error convention (one line "PROGRAM: error: REASON" on
/// stderr, exit status 1 for bad input, 2 for bad usage, 3 for a stage not built yet, 4 for a
/// computation that diverged (NaN or Inf), 70 for
/// an internal error).

#include "common/core/error.hpp"
#include "common/log/log.hpp"

#include <cstdio>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

namespace cartwheel {

inline constexpr const char* cartwheel_version = "0.1.0";

/// Exit codes of the executables.
enum ExitCode : int {
    exit_ok = 0,
    exit_input_error = 1,
    exit_usage_error = 2,
    exit_not_built = 3,
    exit_diverged = 4,
    exit_internal_error = 70
};

/// A stage or feature that a later issue builds; the message says so plainly.
class NotBuiltYet : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// A computation that failed numerically (a NaN or Inf in the solution): the message names
/// where and when, and what was saved.
class NumericalFailure : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct CommonOptions {
    bool quiet = false;
    bool verbose = false;
    int threads = 0; ///< 0: all hardware threads
};

inline void add_common_options(CLI::App& app, CommonOptions& options) {
    app.add_flag("-q,--quiet", options.quiet, "Warnings and errors only");
    app.add_flag("-v,--verbose", options.verbose, "Debug detail");
    app.add_option("--threads", options.threads, "Worker threads (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    app.set_version_flag("--version", std::string("cartwheel ") + cartwheel_version);
}

/// Parses the command line, sets up logging and threads, runs `body` and turns errors into
/// the one-line convention above. Returns the process exit status.
inline int run_program(const std::string& name, CLI::App& app, int argc, char** argv,
                       CommonOptions& options, const std::function<int()>& body) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: error: %s (see %s --help)\n", name.c_str(), e.what(),
                     name.c_str());
        return exit_usage_error;
    }
    init_logging(name, options.quiet     ? Verbosity::quiet
                       : options.verbose ? Verbosity::verbose
                                         : Verbosity::normal);
    const int threads =
        options.threads > 0 ? options.threads : static_cast<int>(tbb::info::default_concurrency());
    tbb::global_control threads_control(tbb::global_control::max_allowed_parallelism,
                                        static_cast<std::size_t>(threads));
    try {
        return body();
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
        return exit_input_error;
    } catch (const NotBuiltYet& e) {
        std::fprintf(stderr, "%s: not built yet: %s\n", name.c_str(), e.what());
        return exit_not_built;
    } catch (const NumericalFailure& e) {
        std::fprintf(stderr, "%s: diverged: %s\n", name.c_str(), e.what());
        return exit_diverged;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: internal error: %s\n", name.c_str(), e.what());
        return exit_internal_error;
    }
}

} // namespace cartwheel
