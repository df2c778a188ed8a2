#include "common/config/toml_table.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

namespace cartwheel {

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (min_open ? !(v > min) : !(v >= min)) return false;
    if (max_open ? !(v < max) : !(v <= max)) return false;
    return true;
}

std::string Range::describe() const {
    const bool has_min = std::isfinite(min);
    const bool has_max = std::isfinite(max);
    if (has_min && has_max)
        return fmt::format("must be in {}{}, {}{}", min_open ? "(" : "[", min, max,
                           max_open ? ")" : "]");
    if (has_min) return fmt::format("must be {} {}", min_open ? ">" : ">=", min);
    if (has_max) return fmt::format("must be {} {}", max_open ? "<" : "<=", max);
    return "must be finite";
}

namespace {

std::string render(const toml::node& node) {
    // Floats as the shortest text that reads back the same (0.6, not 0.59999999999999998).
    if (auto d = node.value_exact<double>()) return fmt::format("{}", *d);
    std::ostringstream out;
    node.visit([&](auto&& v) { out << v; });
    std::string s = out.str();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

const char* type_name(const toml::node& node) {
    switch (node.type()) {
    case toml::node_type::table:
        return "table";
    case toml::node_type::array:
        return "array";
    case toml::node_type::string:
        return "string";
    case toml::node_type::integer:
        return "integer";
    case toml::node_type::floating_point:
        return "float";
    case toml::node_type::boolean:
        return "boolean";
    case toml::node_type::date:
        return "date";
    case toml::node_type::time:
        return "time";
    case toml::node_type::date_time:
        return "date-time";
    default:
        return "nothing";
    }
}

} // namespace

TomlTable::TomlTable(const toml::table& table, std::string path)
    : m_table(&table), m_path(std::move(path)) {}

toml::table TomlTable::parse_file(const std::string& filename) {
    try {
        return toml::parse_file(filename);
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        if (where.line == 0) throw InputError(fmt::format("{}: {}", filename, e.description()));
        throw InputError(
            fmt::format("{}:{}:{}: {}", filename, where.line, where.column, e.description()));
    }
}

toml::table TomlTable::parse_text(std::string_view text, const std::string& name) {
    try {
        return toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}:{}: {}", name, e.source().begin.line,
                                     e.source().begin.column, e.description()));
    }
}

std::string TomlTable::key_path(std::string_view key) const {
    if (m_path.empty()) return std::string(key);
    if (key.empty()) return m_path;
    return m_path + "." + std::string(key);
}

std::string TomlTable::location(const toml::node& node) const {
    const toml::source_region& src = node.source();
    std::string file = src.path ? *src.path : std::string("<input>");
    if (src.begin.line == 0) return file;
    return fmt::format("{}:{}", file, src.begin.line);
}

std::string TomlTable::where(std::string_view key) const {
    const toml::node* node = key.empty() ? m_table : m_table->get(key);
    return fmt::format("{}: {}", location(node ? *node : *m_table), key_path(key));
}

void TomlTable::fail(std::string_view key, std::string_view message) const {
    const toml::node* node = key.empty() ? m_table : m_table->get(key);
    if (node && !node->is_table() && !node->is_array())
        throw InputError(
            fmt::format("{}: {} = {}: {}", location(*node), key_path(key), render(*node), message));
    throw InputError(fmt::format("{}: {}: {}", location(node ? *node : *m_table),
                                 key_path(key).empty() ? "(top level)" : key_path(key), message));
}

bool TomlTable::has(std::string_view key) const { return m_table->contains(key); }

bool TomlTable::is_table(std::string_view key) const {
    const toml::node* node = m_table->get(key);
    return node && node->is_table();
}

bool TomlTable::is_array(std::string_view key) const {
    const toml::node* node = m_table->get(key);
    return node && node->is_array();
}

std::vector<std::string> TomlTable::keys() const {
    std::vector<std::string> out;
    for (auto&& [k, v] : *m_table) out.emplace_back(k.str());
    return out;
}

const toml::node* TomlTable::find(std::string_view key) {
    const toml::node* node = m_table->get(key);
    if (node) m_used.emplace(key);
    return node;
}

const toml::node& TomlTable::require(std::string_view key) {
    const toml::node* node = find(key);
    if (!node) fail("", fmt::format("missing key '{}'", key));
    return *node;
}

double TomlTable::to_number(std::string_view key, const toml::node& node, Range range) const {
    double v = 0.0;
    if (auto i = node.value_exact<std::int64_t>()) {
        v = static_cast<double>(*i);
    } else if (auto d = node.value_exact<double>()) {
        v = *d;
    } else {
        fail(key, fmt::format("expected a number, got a {}", type_name(node)));
    }
    if (!range.contains(v)) fail(key, range.describe());
    return v;
}

double TomlTable::number(std::string_view key, Range range) {
    return to_number(key, require(key), range);
}

double TomlTable::number_or(std::string_view key, double fallback, Range range) {
    const toml::node* node = find(key);
    return node ? to_number(key, *node, range) : fallback;
}

std::optional<double> TomlTable::optional_number(std::string_view key, Range range) {
    const toml::node* node = find(key);
    if (!node) return std::nullopt;
    return to_number(key, *node, range);
}

std::int64_t TomlTable::integer(std::string_view key, Range range) {
    const toml::node& node = require(key);
    auto i = node.value_exact<std::int64_t>();
    if (!i) fail(key, fmt::format("expected an integer, got a {}", type_name(node)));
    if (!range.contains(static_cast<double>(*i))) fail(key, range.describe());
    return *i;
}

std::int64_t TomlTable::integer_or(std::string_view key, std::int64_t fallback, Range range) {
    return has(key) ? integer(key, range) : fallback;
}

bool TomlTable::boolean_or(std::string_view key, bool fallback) {
    const toml::node* node = find(key);
    if (!node) return fallback;
    auto b = node->value_exact<bool>();
    if (!b) fail(key, fmt::format("expected true or false, got a {}", type_name(*node)));
    return *b;
}

std::string TomlTable::string(std::string_view key) {
    const toml::node& node = require(key);
    auto s = node.value_exact<std::string>();
    if (!s) fail(key, fmt::format("expected a string, got a {}", type_name(node)));
    return *s;
}

std::string TomlTable::string_or(std::string_view key, std::string fallback) {
    return has(key) ? string(key) : fallback;
}

std::optional<std::string> TomlTable::optional_string(std::string_view key) {
    if (!has(key)) return std::nullopt;
    return string(key);
}

std::string TomlTable::choice(std::string_view key,
                              std::initializer_list<std::string_view> choices) {
    std::string s = string(key);
    for (std::string_view c : choices)
        if (s == c) return s;
    fail(key, fmt::format("must be one of: {}", fmt::join(choices, ", ")));
}

std::string TomlTable::choice_or(std::string_view key, std::string fallback,
                                 std::initializer_list<std::string_view> choices) {
    return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> TomlTable::numbers(std::string_view key, std::size_t size, Range range) {
    const toml::node& node = require(key);
    const toml::array* array = node.as_array();
    if (!array) fail(key, fmt::format("expected an array of numbers, got a {}", type_name(node)));
    if (size != 0 && array->size() != size)
        fail(key, fmt::format("expected {} numbers, got {}", size, array->size()));
    if (array->empty()) fail(key, "expected at least one number");
    std::vector<double> out;
    out.reserve(array->size());
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& item = *array->get(i);
        std::string item_key = fmt::format("{}[{}]", key, i);
        double v = 0.0;
        if (auto n = item.value_exact<std::int64_t>())
            v = static_cast<double>(*n);
        else if (auto d = item.value_exact<double>())
            v = *d;
        else
            throw InputError(fmt::format("{}: {}: expected a number, got a {}", location(item),
                                         key_path(item_key), type_name(item)));
        if (!range.contains(v))
            throw InputError(fmt::format("{}: {} = {}: {}", location(item), key_path(item_key),
                                         render(item), range.describe()));
        out.push_back(v);
    }
    return out;
}

std::vector<std::int64_t> TomlTable::integers(std::string_view key, std::size_t size, Range range) {
    const toml::node& node = require(key);
    const toml::array* array = node.as_array();
    if (!array) fail(key, fmt::format("expected an array of integers, got a {}", type_name(node)));
    if (size != 0 && array->size() != size)
        fail(key, fmt::format("expected {} integers, got {}", size, array->size()));
    if (array->empty()) fail(key, "expected at least one integer");
    std::vector<std::int64_t> out;
    out.reserve(array->size());
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& item = *array->get(i);
        std::string item_key = fmt::format("{}[{}]", key, i);
        auto n = item.value_exact<std::int64_t>();
        if (!n)
            throw InputError(fmt::format("{}: {}: expected an integer, got a {}", location(item),
                                         key_path(item_key), type_name(item)));
        if (!range.contains(static_cast<double>(*n)))
            throw InputError(fmt::format("{}: {} = {}: {}", location(item), key_path(item_key),
                                         render(item), range.describe()));
        out.push_back(*n);
    }
    return out;
}

std::vector<std::string> TomlTable::strings(std::string_view key, std::size_t size) {
    const toml::node& node = require(key);
    const toml::array* array = node.as_array();
    if (!array) fail(key, fmt::format("expected an array of strings, got a {}", type_name(node)));
    if (size != 0 && array->size() != size)
        fail(key, fmt::format("expected {} strings, got {}", size, array->size()));
    if (array->empty()) fail(key, "expected at least one string");
    std::vector<std::string> out;
    out.reserve(array->size());
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& item = *array->get(i);
        auto s = item.value_exact<std::string>();
        if (!s)
            throw InputError(fmt::format("{}: {}: expected a string, got a {}", location(item),
                                         key_path(fmt::format("{}[{}]", key, i)), type_name(item)));
        out.push_back(*s);
    }
    return out;
}

TomlTable TomlTable::table(std::string_view key) {
    const toml::node& node = require(key);
    const toml::table* t = node.as_table();
    if (!t) fail(key, fmt::format("expected a table, got a {}", type_name(node)));
    return TomlTable(*t, key_path(key));
}

std::optional<TomlTable> TomlTable::optional_table(std::string_view key) {
    if (!has(key)) return std::nullopt;
    return table(key);
}

std::vector<TomlTable> TomlTable::tables(std::string_view key) {
    std::vector<TomlTable> out;
    const toml::node* node = find(key);
    if (!node) return out;
    const toml::array* array = node->as_array();
    if (!array || !array->is_array_of_tables())
        fail(key, fmt::format("expected an array of tables ([[{}]])", key));
    for (std::size_t i = 0; i < array->size(); ++i)
        out.emplace_back(*array->get(i)->as_table(), fmt::format("{}[{}]", key_path(key), i));
    return out;
}

void TomlTable::finish() const {
    for (auto&& [k, v] : *m_table) {
        if (m_used.find(k.str()) == m_used.end()) {
            throw InputError(fmt::format("{}: {}: unknown key", location(v), key_path(k.str())));
        }
    }
}

} // namespace cartwheel
