#pragma once
/// \file
/// Logging for every executable (spdlog): messages go to stderr, prefixed by the program
/// name; `quiet` shows warnings and errors only, `verbose` adds debug detail.
/// Libraries log through spdlog's default logger (spdlog::info, spdlog::warn, ...).

#include <string>

namespace cartwheel {

enum class Verbosity { quiet, normal, verbose };

/// Sets up the default logger for `program`. Safe to call more than once.
void init_logging(const std::string& program, Verbosity verbosity);

/// The verbosity set by init_logging (normal before it is called).
Verbosity verbosity();

/// Peak resident memory of this process so far, in bytes (from /proc/self/status, VmHWM).
std::size_t peak_memory_bytes();

} // namespace cartwheel
