#pragma once
// Rows of build/validation/<test>.csv (DESIGN.md): one per checked figure, rewritten at each
// run, so anyone can see where the project stands without reading logs.
#include <string>
#include <vector>

namespace cartwheel::test {

class ValidationTable {
  public:
    explicit ValidationTable(std::string test);
    ~ValidationTable(); ///< writes the file
    ValidationTable(const ValidationTable&) = delete;
    ValidationTable& operator=(const ValidationTable&) = delete;

    /// Records a figure; returns pass (|value - reference| <= tolerance) so a test can assert it.
    bool record(const std::string& case_name, const std::string& quantity, double reference,
                double value, double tolerance);

  private:
    struct Row {
        std::string case_name, quantity;
        double reference, value, tolerance;
        bool pass;
    };
    std::string m_test;
    std::vector<Row> m_rows;
};

} // namespace cartwheel::test
