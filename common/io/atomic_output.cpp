#include "common/io/atomic_output.hpp"

#include "common/core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

namespace cartwheel {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
    std::filesystem::path dir = target.parent_path();
    if (!dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec)
            throw InputError(
                fmt::format("{}: cannot create directory: {}", dir.string(), ec.message()));
    }
    // Hidden, unique per process, same directory (so the rename is atomic).
    return dir / fmt::format(".{}.tmp{}", target.filename().string(), ::getpid());
}

void rename_into_place(const std::filesystem::path& temporary,
                       const std::filesystem::path& target) {
    const int fd = ::open(temporary.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
    std::error_code ec;
    std::filesystem::rename(temporary, target, ec);
    if (ec) throw InputError(fmt::format("{}: cannot write: {}", target.string(), ec.message()));
}

AtomicOutput::AtomicOutput(std::filesystem::path target, bool binary)
    : m_target(std::move(target)), m_temporary(temporary_path_for(m_target)) {
    m_stream.open(m_temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!m_stream)
        throw InputError(fmt::format("{}: cannot open for writing: {}", m_target.string(),
                                     std::strerror(errno)));
}

AtomicOutput::~AtomicOutput() {
    if (!m_committed) {
        m_stream.close();
        std::error_code ignored;
        std::filesystem::remove(m_temporary, ignored);
    }
}

void AtomicOutput::commit() {
    m_stream.flush();
    if (!m_stream)
        throw InputError(fmt::format("{}: write failed (disk full?)", m_target.string()));
    m_stream.close();
    rename_into_place(m_temporary, m_target);
    m_committed = true;
}

} // namespace cartwheel
