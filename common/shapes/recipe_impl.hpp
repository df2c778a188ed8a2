#pragma once
/// \file
/// Internal to common/shapes: what a ShapeRecipe holds, and the per-kind readers of
/// recipe_parse.cpp.

#include "common/shapes/airfoils.hpp"
#include "common/shapes/missile.hpp"
#include "common/shapes/recipe.hpp"
#include "common/shapes/solids.hpp"

#include <string>
#include <variant>

namespace cartwheel {

/// The validated parameters of one recipe.
struct ShapeRecipe::Impl {
    using Spec = std::variant<SphereSpec, BodySpec, FinSetSpec, CanardSetSpec, MissileSpec,
                              Naca4Spec, WedgeSpec, CircleSpec>;
    std::string kind;
    int dimension = 3;
    Spec spec;
};

namespace shapes_detail {

// Each reader consumes every key of `table` that belongs to its kind (the caller has read
// `shape`), applies the defaults, checks ranges and consistency, and calls table.finish().
SphereSpec parse_sphere(TomlTable& table);
BodySpec parse_body(TomlTable& table, bool in_missile);
FinSetSpec parse_fins(TomlTable& table, FinSetSpec defaults, bool in_missile, double base_x);
CanardSetSpec parse_canards(TomlTable& table, CanardSetSpec defaults, bool in_missile);
MissileSpec parse_missile(TomlTable& table);
Naca4Spec parse_naca4(TomlTable& table);
WedgeSpec parse_wedge(TomlTable& table);
CircleSpec parse_circle(TomlTable& table);

} // namespace shapes_detail
} // namespace cartwheel
