#include "common/config/toml_table.hpp"
#include "tests/support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace cartwheel;
using ::testing::HasSubstr;

namespace {} // namespace

TEST(TomlTable, ReadsTypedValuesWithDefaults) {
    toml::table doc =
        TomlTable::parse_text("[a]\nx = 2\ny = 1.5\nname = 'n'\nv = [1, 2.5, 3]\n", "t.toml");
    TomlTable root(doc, "");
    TomlTable a = root.table("a");
    EXPECT_EQ(a.number("x"), 2.0); // integers are numbers too
    EXPECT_EQ(a.number("y", Range::positive()), 1.5);
    EXPECT_EQ(a.string("name"), "n");
    EXPECT_EQ(a.number_or("missing", 7.0), 7.0);
    auto v = a.vector<3>("v");
    EXPECT_EQ(v[1], 2.5);
    EXPECT_NO_THROW(a.finish());
    EXPECT_NO_THROW(root.finish());
}

TEST(TomlTable, UnknownKeyNamesKeyAndLine) {
    toml::table doc = TomlTable::parse_text("[a]\nx = 2\n\ntypo = 3\n", "case.toml");
    TomlTable root(doc, "");
    TomlTable a = root.table("a");
    a.number("x");
    EXPECT_EQ(test::input_error_of([&] { a.finish(); }), "case.toml:4: a.typo: unknown key");
}

TEST(TomlTable, RangeAndTypeErrorsNameKeyAndLine) {
    toml::table doc =
        TomlTable::parse_text("[freestream]\nmach = -1\ngamma = 'air'\n", "case.toml");
    TomlTable root(doc, "");
    TomlTable f = root.table("freestream");
    EXPECT_EQ(test::input_error_of([&] { f.number("mach", Range::positive()); }),
              "case.toml:2: freestream.mach = -1: must be > 0");
    EXPECT_EQ(test::input_error_of([&] { f.number("gamma"); }),
              "case.toml:3: freestream.gamma = 'air': expected a number, got a string");
    EXPECT_THAT(test::input_error_of([&] { f.number("missing"); }),
                HasSubstr("missing key 'missing'"));
}

TEST(TomlTable, ArrayElementsAreChecked) {
    toml::table doc = TomlTable::parse_text("lo = [0, -1, 'x']\nhi = [1, 2]\n", "c.toml");
    TomlTable root(doc, "");
    EXPECT_EQ(test::input_error_of([&] { root.numbers("lo"); }),
              "c.toml:1: lo[2]: expected a number, got a string");
    EXPECT_EQ(test::input_error_of([&] { root.numbers("hi", 3); }),
              "c.toml:2: hi: expected 3 numbers, got 2");
    EXPECT_EQ(test::input_error_of([&] { root.numbers("hi", 2, Range::at_least(1.5)); }),
              "c.toml:2: hi[0] = 1: must be >= 1.5");
}

TEST(TomlTable, ChoicesAndIntegers) {
    toml::table doc = TomlTable::parse_text("mode = 'fast'\nn = 2.5\nm = 30\n", "c.toml");
    TomlTable root(doc, "");
    EXPECT_THAT(test::input_error_of([&] {
                    root.choice("mode", {"steady", "unsteady"});
                }),
                HasSubstr("must be one of: steady, unsteady"));
    EXPECT_THAT(test::input_error_of([&] { root.integer("n"); }), HasSubstr("expected an integer"));
    EXPECT_THAT(test::input_error_of([&] { root.integer("m", Range::between(0, 24)); }),
                HasSubstr("c.toml:3: m = 30: must be in [0, 24]"));
}

TEST(TomlTable, ArrayOfTablesHaveIndexedPaths) {
    toml::table doc = TomlTable::parse_text("[[part]]\nx = 1\n[[part]]\nx = 2\ny = 0\n", "c.toml");
    TomlTable root(doc, "");
    auto parts = root.tables("part");
    ASSERT_EQ(parts.size(), 2u);
    parts[1].number("x");
    EXPECT_EQ(test::input_error_of([&] { parts[1].finish(); }), "c.toml:5: part[1].y: unknown key");
}

TEST(TomlTable, SyntaxErrorNamesLine) {
    EXPECT_THAT(test::input_error_of([] { TomlTable::parse_text("a = 1\nb = = 2\n", "bad.toml"); }),
                HasSubstr("bad.toml:2:"));
}

TEST(Range, Describe) {
    EXPECT_EQ(Range::positive().describe(), "must be > 0");
    EXPECT_EQ(Range::greater_than(1).describe(), "must be > 1");
    EXPECT_TRUE(Range::greater_than(1).contains(1.0000001));
    EXPECT_FALSE(Range::greater_than(1).contains(1.0));
    EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
}
