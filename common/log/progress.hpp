#pragma once
/// \file
/// A progress line for long loops: "meshing step 12/360  3.3%  0:41 left", redrawn at most ten
/// times a second on stderr, and only when stderr is a terminal and logging is not quiet
/// (logs and CI output stay clean). advance() may be called from any thread.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace cartwheel {

class Progress {
  public:
    /// \param stream where to draw (stderr by default); drawn only if it is a terminal.
    Progress(std::string label, std::uint64_t total, std::FILE* stream = stderr);
    ~Progress(); ///< clears the line
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void advance(std::uint64_t count = 1);
    bool shown() const { return m_enabled; }

  private:
    void draw(std::uint64_t done);
    std::string m_label;
    std::FILE* m_stream;
    std::uint64_t m_total;
    std::atomic<std::uint64_t> m_done{0};
    bool m_enabled;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_last_draw;
    std::mutex m_draw_mutex;
};

} // namespace cartwheel
