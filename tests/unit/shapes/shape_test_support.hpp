#pragma once
// Helpers shared by the shapes tests: recipes from TOML text, validity through check_surface,
// error messages of bad recipes.
#include "common/geometry/checks.hpp"
#include "common/shapes/recipe.hpp"
#include "tests/support/fpe.hpp"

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

/// The InputError message `f` throws, or "(no error)".
inline std::string input_error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

/// Volume of component `c` alone, summed about one of its own vertices: enclosed_volume()
/// sums about the surface's first vertex, which for a fin 20 D from the nose costs digits.
inline double component_volume(const Triangulation& t, int c) {
    Triangulation part;
    part.vertices = t.vertices;
    part.components.push_back(t.components.at(static_cast<std::size_t>(c)));
    for (std::size_t f = 0; f < t.facet_count(); ++f)
        if (t.facet_component[f] == c) {
            part.facets.push_back(t.facets[f]);
            part.facet_component.push_back(0);
        }
    return enclosed_volume(part);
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
