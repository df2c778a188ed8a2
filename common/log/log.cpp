#include "common/log/log.hpp"

#include <atomic>
#include <fstream>
#include <memory>
#include <string>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace cartwheel {

namespace {
std::atomic<Verbosity> current_verbosity{Verbosity::normal};
}

void init_logging(const std::string& program, Verbosity level) {
    current_verbosity = level;
    auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    auto logger = std::make_shared<spdlog::logger>(program, std::move(sink));
    logger->set_pattern(program + ": %^%l%$: %v");
    switch (level) {
    case Verbosity::quiet:
        logger->set_level(spdlog::level::warn);
        break;
    case Verbosity::normal:
        logger->set_level(spdlog::level::info);
        break;
    case Verbosity::verbose:
        logger->set_level(spdlog::level::debug);
        break;
    }
    spdlog::set_default_logger(logger);
}

Verbosity verbosity() { return current_verbosity; }

std::size_t peak_memory_bytes() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
    }
    return 0;
}

} // namespace cartwheel
