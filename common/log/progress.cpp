#include "common/log/progress.hpp"

#include "common/log/log.hpp"

#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

namespace cartwheel {

Progress::Progress(std::string label, std::uint64_t total, std::FILE* stream)
    : m_label(std::move(label)), m_stream(stream), m_total(total),
      m_enabled(total > 0 && ::isatty(::fileno(stream)) != 0 && verbosity() != Verbosity::quiet),
      m_start(std::chrono::steady_clock::now()), m_last_draw(m_start) {}

Progress::~Progress() {
    if (m_enabled) {
        std::fputs("\r\033[K", m_stream);
        std::fflush(m_stream);
    }
}

void Progress::advance(std::uint64_t count) {
    const std::uint64_t done = m_done.fetch_add(count) + count;
    if (!m_enabled) return;
    std::unique_lock lock(m_draw_mutex, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < m_total && now - m_last_draw < std::chrono::milliseconds(100)) return;
    m_last_draw = now;
    draw(done);
}

void Progress::draw(std::uint64_t done) {
    const double elapsed = std::chrono::duration<double>(m_last_draw - m_start).count();
    const double fraction = static_cast<double>(done) / static_cast<double>(m_total);
    std::string eta;
    if (fraction > 0.0 && done < m_total) {
        const auto left = static_cast<long>(elapsed * (1.0 - fraction) / fraction);
        eta = fmt::format("  {}:{:02d} left", left / 60, left % 60);
    }
    fmt::print(m_stream, "\r\033[K{} {}/{}  {:.1f}%{}", m_label, done, m_total, 100.0 * fraction,
               eta);
    std::fflush(m_stream);
}

} // namespace cartwheel
