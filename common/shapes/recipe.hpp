#pragma once
/// \file
/// Shape recipes: the parametric geometry a case file (or `mesher shape`) asks for, parsed
/// and validated from TOML, then built into an outward-oriented, watertight surface.
///
/// A recipe is one TOML table with a `shape` key naming its kind and the kind's parameters
/// beside it, for example
///   { shape = "sphere", radius = 0.5, centre = [0, 0, 0], subdivisions = 4 }
/// A recipe yields one or more named components (the `missile` kind yields body,
/// canard_left, canard_right, tail_1 ... tail_4). 2D kinds (naca4, wedge, circle) yield a
/// Polyline, 3D kinds a Triangulation.

#include "common/config/toml_table.hpp"
#include "common/geometry/surface.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cartwheel {

/// A parsed, validated recipe (opaque; its parameters are defined in shapes/).
class ShapeRecipe {
  public:
    struct Impl;
    explicit ShapeRecipe(std::shared_ptr<const Impl> impl);

    const std::string& kind() const;
    int dimension() const; ///< 2 or 3
    /// Names of the components the recipe yields, in order.
    std::vector<std::string> component_names() const;
    const Impl& impl() const { return *m_impl; }

  private:
    std::shared_ptr<const Impl> m_impl;
};

/// Reads the recipe in `table` (its `shape` key and every parameter of that kind), consuming
/// every key; unknown keys, wrong types and out-of-range values throw an InputError naming
/// the key and line.
ShapeRecipe parse_shape_recipe(TomlTable& table);

/// Builds a 3D recipe. Throws std::logic_error if the recipe is 2D.
Triangulation build_surface_3d(const ShapeRecipe& recipe);
/// Builds a 2D recipe. Throws std::logic_error if the recipe is 3D.
Polyline build_surface_2d(const ShapeRecipe& recipe);

/// The recipe kinds with a one-line description of each, for --help.
std::vector<std::pair<std::string, std::string>> shape_kinds();

} // namespace cartwheel
