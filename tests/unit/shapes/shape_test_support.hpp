#pragma once
// Helpers shared by the shapes tests: recipes from TOML text, validity through check_surface,
// error messages of bad recipes.
#include "common/geometry/checks.hpp"
#include "common/shapes/recipe.hpp"
#include "tests/support/fpe.hpp"
#include "tests/support/input_error.hpp"

#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace cartwheel::test {

/// Parses `text` (one TOML document whose root table is the recipe) named `file`.
inline ShapeRecipe recipe_from(const std::string& text, const std::string& file = "r.toml") {
    toml::table doc = TomlTable::parse_text(text, file);
    TomlTable root(doc, "");
    return parse_shape_recipe(root);
}

/// check_surface passes, with `shells` closed shells, each of positive volume (outward).
/// CGAL's interval filters compute with infinities on purpose: traps off inside.
template <int Dim>
void expect_valid_surface(const Surface<Dim>& s, const std::string& source, std::size_t shells) {
    SurfaceReport report;
    {
        FpeTrapsOff traps_off;
        ASSERT_NO_THROW(report = check_surface(s, source)) << source;
    }
    EXPECT_EQ(report.shells.size(), shells) << source;
    for (const Shell& shell : report.shells) EXPECT_GT(shell.volume, 0.0) << source;
}

} // namespace cartwheel::test
