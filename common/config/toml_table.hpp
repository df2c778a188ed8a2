#pragma once
/// \file
/// Strict, self-describing access to TOML tables (toml++).
///
/// Every key a reader does not consume is an error (finish()), every value is type- and
/// range-checked, and every error is one line of the form
///   `case.toml:12: freestream.mach = -1: must be > 0`
/// naming the file, the line and the dotted key path. Case files and shape recipes are read
/// through this class only, so all of them reject bad input in the same way.

#include "common/core/error.hpp"

#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace cartwheel {

/// An admissible interval for a number; bounds are inclusive unless stated.
struct Range {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false; ///< true: value must be > min
    bool max_open = false; ///< true: value must be < max

    static Range any() { return {}; }
    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
    static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity()}; }
    static Range at_least(double v) { return {v, std::numeric_limits<double>::infinity()}; }
    static Range greater_than(double v) {
        return {v, std::numeric_limits<double>::infinity(), true, false};
    }
    static Range between(double lo, double hi) { return {lo, hi}; }

    bool contains(double v) const;
    std::string describe() const; ///< for example "must be > 0" or "must be in [1, 24]"
};

/// Read-only view of one TOML table that records which keys were read.
/// The referenced toml::table must outlive this object.
class TomlTable {
  public:
    /// \param path dotted key path of the table itself ("" for the document root).
    TomlTable(const toml::table& table, std::string path);

    /// Parse a whole file; a syntax error becomes an InputError naming file and line.
    static toml::table parse_file(const std::string& filename);
    /// Parse TOML text (used for recipes given on a command line); `name` stands for the file.
    static toml::table parse_text(std::string_view text, const std::string& name);

    bool has(std::string_view key) const;
    /// True if `key` is present and holds a table (inline or not) / an array.
    bool is_table(std::string_view key) const;
    bool is_array(std::string_view key) const;
    /// The keys of this table, in the order toml++ iterates them (sorted).
    std::vector<std::string> keys() const;
    const std::string& path() const { return m_path; }

    double number(std::string_view key, Range range = Range::any());
    double number_or(std::string_view key, double fallback, Range range = Range::any());
    std::optional<double> optional_number(std::string_view key, Range range = Range::any());

    std::int64_t integer(std::string_view key, Range range = Range::any());
    std::int64_t integer_or(std::string_view key, std::int64_t fallback,
                            Range range = Range::any());

    bool boolean_or(std::string_view key, bool fallback);

    std::string string(std::string_view key);
    std::string string_or(std::string_view key, std::string fallback);
    std::optional<std::string> optional_string(std::string_view key);
    /// A string that must be one of `choices`.
    std::string choice(std::string_view key, std::initializer_list<std::string_view> choices);
    std::string choice_or(std::string_view key, std::string fallback,
                          std::initializer_list<std::string_view> choices);

    /// An array of numbers; `size` 0 accepts any length (at least one element).
    std::vector<double> numbers(std::string_view key, std::size_t size = 0,
                                Range range = Range::any());
    /// An array of integers; `size` 0 accepts any length (at least one element).
    std::vector<std::int64_t> integers(std::string_view key, std::size_t size = 0,
                                       Range range = Range::any());
    /// An array of strings; `size` 0 accepts any length (at least one element).
    std::vector<std::string> strings(std::string_view key, std::size_t size = 0);
    template <std::size_t N> std::array<double, N> vector(std::string_view key) {
        std::vector<double> v = numbers(key, N);
        std::array<double, N> a{};
        for (std::size_t i = 0; i < N; ++i) a[i] = v[i];
        return a;
    }

    TomlTable table(std::string_view key);
    std::optional<TomlTable> optional_table(std::string_view key);
    /// An array of tables (`[[key]]`); an absent key gives an empty list.
    std::vector<TomlTable> tables(std::string_view key);

    /// Throws an InputError for the first key present but never read.
    void finish() const;

    /// One-line error about `key` of this table (or the table itself if key is empty).
    [[noreturn]] void fail(std::string_view key, std::string_view message) const;
    /// "file:line: path.key" for messages built elsewhere.
    std::string where(std::string_view key) const;

  private:
    const toml::node& require(std::string_view key);
    const toml::node* find(std::string_view key);
    double to_number(std::string_view key, const toml::node& node, Range range) const;
    std::string key_path(std::string_view key) const;
    std::string location(const toml::node& node) const;

    const toml::table* m_table;
    std::string m_path;
    std::set<std::string, std::less<>> m_used;
};

} // namespace cartwheel
