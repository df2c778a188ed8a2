#pragma once
/// \file
/// Whitespace-separated tokens of a text file with line numbers, for the ASCII readers (.tri,
/// STL). Internal to the geometry module.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace cartwheel::detail {

/// The whole content of `path` as bytes. Throws InputError naming the file if it cannot be read.
std::string read_file_bytes(const std::filesystem::path& path);

/// Reads tokens from a text held in memory (not owned: the text must outlive the scanner).
/// Every error is an InputError "<source>: line <n>: <what>".
class TextScanner {
  public:
    TextScanner(std::string_view text, std::string source);

    /// True when only whitespace is left.
    bool at_end();
    /// True if another token follows on the current line (before the next line break).
    bool token_on_current_line();
    /// The next token; empty at the end of the text.
    std::string_view next_token();
    /// The rest of the current line without leading/trailing whitespace; moves past it.
    std::string_view rest_of_line();
    /// The next token as a finite or non-finite double (accepts a leading '+', Fortran 'D'
    /// exponents, "nan", "inf"). `what` (followed by `number` if it is not negative) names the
    /// expected value in the error message; it is only formatted on error, so that reading
    /// millions of values costs no string formatting.
    double read_double(std::string_view what, std::int64_t number = -1);
    /// The next token as an integer within [lo, hi]; `what` and `number` as for read_double.
    std::int64_t read_integer(std::string_view what, std::int64_t lo, std::int64_t hi,
                              std::int64_t number = -1);
    /// Throws if the next token is not `keyword` (compared without letter case).
    void expect_keyword(std::string_view keyword);

    /// Line (1-based) of the last token read, or of the current position before any token.
    long line() const { return m_token_line; }
    const std::string& source() const { return m_source; }
    /// Throws InputError "<source>: line <n>: <message>".
    [[noreturn]] void fail(const std::string& message) const;

  private:
    void skip_space();

    std::string_view m_text;
    std::string m_source;
    std::size_t m_pos = 0;
    long m_line = 1;
    long m_token_line = 1;
};

/// Case-insensitive equality of ASCII words (STL keywords).
bool equal_ignoring_case(std::string_view a, std::string_view b);

} // namespace cartwheel::detail
