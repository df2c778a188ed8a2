#pragma once
/// \file
/// Output files that appear whole or not at all.
///
/// Every product of cartwheel (surfaces, meshes, operators, solutions, tables) is written
/// through AtomicOutput: the bytes go to a temporary file beside the target, which is renamed
/// over the target only by commit(). If the writer throws, or the process dies, the target is
/// untouched (an interrupted `make` never leaves a partial file that looks up to date); the
/// destructor removes the temporary file of an uncommitted output.

#include <filesystem>
#include <fstream>

namespace cartwheel {

class AtomicOutput {
  public:
    /// Opens a temporary file in the target's directory (created if missing). Throws
    /// InputError naming the path if it cannot be opened.
    explicit AtomicOutput(std::filesystem::path target, bool binary = true);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    std::ostream& stream() { return m_stream; }
    const std::filesystem::path& target() const { return m_target; }
    /// Path of the temporary file (for libraries that write by file name, such as VTK).
    const std::filesystem::path& temporary() const { return m_temporary; }

    /// Flushes, checks that every write succeeded, fsyncs and renames onto the target.
    void commit();

  private:
    std::filesystem::path m_target;
    std::filesystem::path m_temporary;
    std::ofstream m_stream;
    bool m_committed = false;
};

/// For writers that produce the file themselves (VTK): calls write(temporary_path), then
/// renames onto `target`; removes the temporary file if write throws or returns false.
template <class Writer> void write_atomically(const std::filesystem::path& target, Writer&& write);

void rename_into_place(const std::filesystem::path& temporary, const std::filesystem::path& target);
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

template <class Writer> void write_atomically(const std::filesystem::path& target, Writer&& write) {
    const std::filesystem::path tmp = temporary_path_for(target);
    try {
        write(tmp);
        rename_into_place(tmp, target);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
}

} // namespace cartwheel
