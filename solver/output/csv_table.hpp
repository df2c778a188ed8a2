#pragma once
/// \file
/// A CSV table kept in memory and rewritten atomically (temporary file + rename) whenever
/// flushed, so the file on disk is always complete: forces.csv and history.csv.

#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

class CsvTable {
  public:
    CsvTable(std::filesystem::path path, std::vector<std::string> columns);
    /// Appends a row (as many values as columns); numbers with 10 significant digits.
    void add_row(const std::vector<double>& values);
    /// Writes the whole table now.
    void flush() const;
    /// The table as text (header and rows), for restart files.
    std::string text() const;
    /// Replaces the rows with those of `text` (as produced by text(); same header required).
    /// Returns false if the header differs.
    bool restore(const std::string& text);
    std::size_t rows() const { return m_rows.size(); }
    const std::filesystem::path& path() const { return m_path; }

  private:
    std::filesystem::path m_path;
    std::string m_header;
    std::size_t m_columns;
    std::vector<std::string> m_rows;
};

} // namespace cartwheel
