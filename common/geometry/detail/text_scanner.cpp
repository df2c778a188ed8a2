#include "common/geometry/detail/text_scanner.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>

#include <fmt/format.h>

namespace cartwheel::detail {

namespace {

/// ASCII white space without std::isspace's locale lookup (the readers' inner loop).
bool is_space(char c) {
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

} // namespace

std::string read_file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open for reading", path.string()));
    std::string bytes;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) throw InputError(fmt::format("{}: cannot determine its size", path.string()));
    bytes.resize(static_cast<std::size_t>(size));
    in.seekg(0, std::ios::beg);
    in.read(bytes.data(), size);
    if (!in) throw InputError(fmt::format("{}: read failed", path.string()));
    return bytes;
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

TextScanner::TextScanner(std::string_view text, std::string source)
    : m_text(text), m_source(std::move(source)) {}

void TextScanner::skip_space() {
    while (m_pos < m_text.size() && is_space(m_text[m_pos])) {
        if (m_text[m_pos] == '\n') ++m_line;
        ++m_pos;
    }
}

bool TextScanner::at_end() {
    skip_space();
    return m_pos >= m_text.size();
}

bool TextScanner::token_on_current_line() {
    std::size_t p = m_pos;
    while (p < m_text.size() && is_space(m_text[p])) {
        if (m_text[p] == '\n') return false;
        ++p;
    }
    return p < m_text.size();
}

std::string_view TextScanner::next_token() {
    skip_space();
    m_token_line = m_line;
    const std::size_t begin = m_pos;
    while (m_pos < m_text.size() && !is_space(m_text[m_pos])) ++m_pos;
    return m_text.substr(begin, m_pos - begin);
}

std::string_view TextScanner::rest_of_line() {
    const std::size_t begin = m_pos;
    while (m_pos < m_text.size() && m_text[m_pos] != '\n') ++m_pos;
    std::string_view line = m_text.substr(begin, m_pos - begin);
    while (!line.empty() && is_space(line.front())) line.remove_prefix(1);
    while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
    return line;
}

void TextScanner::fail(const std::string& message) const {
    throw InputError(fmt::format("{}: line {}: {}", m_source, m_token_line, message));
}

namespace {

std::string name_of(std::string_view what, std::int64_t number) {
    return number < 0 ? std::string(what) : fmt::format("{} {}", what, number);
}

} // namespace

double TextScanner::read_double(std::string_view what_text, std::int64_t number) {
    std::string_view token = next_token();
    auto what = [&] { return name_of(what_text, number); };
    if (token.empty()) fail(fmt::format("file ends where {} was expected", what()));
    std::string_view digits = token;
    // from_chars rejects a leading '+', which Cart3D's Fortran writers emit.
    if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
    // Fortran double-precision exponents (1.0D+00): only copy the token when one is present.
    std::string buffer;
    if (digits.find_first_of("dD") != std::string_view::npos &&
        digits.find_first_of("nN") == std::string_view::npos) {
        buffer.assign(digits);
        std::replace_if(
            buffer.begin(), buffer.end(), [](char c) { return c == 'd' || c == 'D'; }, 'e');
        digits = buffer;
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range)
        fail(fmt::format("{} '{}' is out of the range of a double", what(), token));
    if (ec != std::errc() || end != digits.data() + digits.size())
        fail(fmt::format("expected {}, found '{}'", what(), token));
    return value;
}

std::int64_t TextScanner::read_integer(std::string_view what_text, std::int64_t lo, std::int64_t hi,
                                       std::int64_t number) {
    std::string_view token = next_token();
    auto what = [&] { return name_of(what_text, number); };
    if (token.empty()) fail(fmt::format("file ends where {} was expected", what()));
    std::string_view digits = token;
    if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size())
        fail(fmt::format("expected {} (an integer), found '{}'", what(), token));
    if (value < lo || value > hi)
        fail(fmt::format("{} {} is out of range {}..{}", what(), value, lo, hi));
    return value;
}

void TextScanner::expect_keyword(std::string_view keyword) {
    const std::string_view token = next_token();
    if (token.empty()) fail(fmt::format("file ends where '{}' was expected", keyword));
    if (!equal_ignoring_case(token, keyword))
        fail(fmt::format("expected '{}', found '{}'", keyword, token));
}

} // namespace cartwheel::detail
