#include "tests/support/validation_table.hpp"

#include "tests/support/test_paths.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace cartwheel::test {

ValidationTable::ValidationTable(std::string test) : m_test(std::move(test)) {}

bool ValidationTable::record(const std::string& case_name, const std::string& quantity,
                             double reference, double value, double tolerance) {
    const bool pass = std::abs(value - reference) <= tolerance;
    m_rows.push_back({case_name, quantity, reference, value, tolerance, pass});
    return pass;
}

ValidationTable::~ValidationTable() {
    const std::filesystem::path dir = binary_dir() / "validation";
    std::filesystem::create_directories(dir);
    std::ofstream out(dir / (m_test + ".csv"));
    out << "test,case,quantity,reference,value,tolerance,pass\n";
    // Text fields are quoted: a case name may hold a comma.
    auto quoted = [](const std::string& text) {
        std::string q = "\"";
        for (char ch : text) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        return q + "\"";
    };
    for (const Row& r : m_rows)
        out << fmt::format("{},{},{},{:.10g},{:.10g},{:.3g},{}\n", m_test, quoted(r.case_name),
                           quoted(r.quantity), r.reference, r.value, r.tolerance,
                           r.pass ? "true" : "false");
}

} // namespace cartwheel::test
