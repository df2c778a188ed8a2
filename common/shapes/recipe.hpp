#pragma once
/// \file
/// Shape recipes: the parametric geometry a case file (or `mesher shape`) asks for, parsed
/// and validated from TOML, then built into an outward-oriented, watertight surface.
///
/// A recipe is one TOML table with a `shape` key naming its kind and the kind's parameters
/// beside it, for example
///   { shape = "sphere", radius = 0.5, centre = [0, 0, 0], subdivisions = 4 }
/// A recipe yields one or more named components (the `missile` kind yields body,
/// canard_right, canard_left, tail_1 ... tail_4). 2D kinds (naca4, wedge, circle) yield a
/// Polyline, 3D kinds a Triangulation.
///
/// Kinds (parameters, defaults and ranges: recipe_parse.cpp and the case-file reference):
///   3D: sphere, body_of_revolution, fins, canards, missile (RM-1 with no parameters);
///   2D: naca4, wedge, circle.
/// Frames and signs (roll, canard deflection, fin cant): fins.hpp; body frame: core/vec.hpp.
/// Angles are in degrees, lengths in the case's geometry units.

#include "common/config/toml_table.hpp"
#include "common/geometry/surface.hpp"
#include "common/shapes/fins.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cartwheel {

/// A parsed, validated recipe (opaque; its parameters are defined in shapes/). Cheap to copy
/// (shared, immutable parameters).
class ShapeRecipe {
  public:
    struct Impl; ///< the validated parameters (recipe_impl.hpp, internal to shapes/)
    /// Wraps parameters made by parse_shape_recipe(); `impl` must not be null.
    explicit ShapeRecipe(std::shared_ptr<const Impl> impl);

    /// The kind named by the recipe's `shape` key.
    const std::string& kind() const;
    int dimension() const; ///< 2 or 3
    /// Names of the components the recipe yields, in order.
    std::vector<std::string> component_names() const;
    /// The parameters, for the builders of shapes/.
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

/// True for kinds with all-moving canards (canards; missile with canards.count > 0).
bool has_canards(const ShapeRecipe& recipe);
/// The same recipe with the canards at `deflection_deg` (|deflection| < 90); what the mesher
/// builds at each step of a deflection schedule. Throws std::logic_error without canards and
/// InputError if a canard root would leave the faceted body at that deflection.
ShapeRecipe with_canard_deflection(const ShapeRecipe& recipe, double deflection_deg);
/// Hinge line of every canard (empty without canards), body frame; rotate_components() about
/// one of them by delta turns that canard as rebuilding at deflection + delta would.
std::vector<HingeLine> canard_hinge_lines(const ShapeRecipe& recipe);

} // namespace cartwheel
