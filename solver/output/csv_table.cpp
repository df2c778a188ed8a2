#include "solver/output/csv_table.hpp"

#include "common/core/error.hpp"
#include "common/io/atomic_output.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cartwheel {

CsvTable::CsvTable(std::filesystem::path path, std::vector<std::string> columns)
    : m_path(std::move(path)), m_header(fmt::format("{}", fmt::join(columns, ","))),
      m_columns(columns.size()) {}

void CsvTable::add_row(const std::vector<double>& values) {
    if (values.size() != m_columns)
        throw std::logic_error(fmt::format("{}: row of {} values for {} columns", m_path.string(),
                                           values.size(), m_columns));
    std::string row;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) row += ',';
        row += fmt::format("{:.10g}", values[i]);
    }
    m_rows.push_back(std::move(row));
}

std::string CsvTable::text() const {
    std::string out = m_header + '\n';
    for (const auto& row : m_rows) out += row + '\n';
    return out;
}

void CsvTable::flush() const {
    write_atomically(m_path, [&](const std::filesystem::path& tmp) {
        std::ofstream file(tmp);
        file << text();
        if (!file.flush()) throw InputError(fmt::format("{}: cannot write", m_path.string()));
    });
}

bool CsvTable::restore(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line) || line != m_header) return false;
    m_rows.clear();
    while (std::getline(in, line))
        if (!line.empty()) m_rows.push_back(line);
    return true;
}

} // namespace cartwheel
