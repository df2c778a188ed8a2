#include "common/shapes/recipe.hpp"

#include "common/shapes/recipe_impl.hpp"

#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

namespace cartwheel {

namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

std::vector<std::string> single(const std::string& name) { return {name}; }

} // namespace

ShapeRecipe::ShapeRecipe(std::shared_ptr<const Impl> impl) : m_impl(std::move(impl)) {
    if (!m_impl) throw std::logic_error("ShapeRecipe: null parameters");
}

const std::string& ShapeRecipe::kind() const { return m_impl->kind; }

int ShapeRecipe::dimension() const { return m_impl->dimension; }

std::vector<std::string> ShapeRecipe::component_names() const {
    return std::visit(Overloaded{
                          [](const SphereSpec& s) { return single(s.name); },
                          [](const BodySpec& s) { return single(s.name); },
                          [](const FinSetSpec& s) { return fin_set_names(s); },
                          [](const CanardSetSpec& s) { return canard_set_names(s); },
                          [](const MissileSpec& s) { return missile_component_names(s); },
                          [](const Naca4Spec& s) { return single(s.name); },
                          [](const WedgeSpec& s) { return single(s.name); },
                          [](const CircleSpec& s) { return single(s.name); },
                      },
                      m_impl->spec);
}

std::vector<std::pair<std::string, std::string>> shape_kinds() {
    return {
        {"sphere", "3D sphere: subdivided icosahedron, vertices on the sphere"},
        {"body_of_revolution",
         "3D nose (hemisphere, cone, tangent_ogive) + cylinder + flat base, axis along +x"},
        {"fins", "3D fin set of similar double-wedge or wedged-plate sections, canted, embedded"},
        {"canards", "3D all-moving canards (a pair by default) deflected about their hinge line"},
        {"missile", "3D body + canards + tails; with no parameters the RM-1 rolling missile"},
        {"naca4", "2D NACA 4-digit airfoil, sharp closed trailing edge, cosine spacing"},
        {"wedge", "2D wedge of a given half-angle and length, closed by its base"},
        {"circle", "2D circle as the inscribed regular polygon"},
    };
}

ShapeRecipe parse_shape_recipe(TomlTable& table) {
    auto impl = std::make_shared<ShapeRecipe::Impl>();
    impl->kind = table.choice("shape", {"sphere", "body_of_revolution", "fins", "canards",
                                        "missile", "naca4", "wedge", "circle"});
    const std::string& k = impl->kind;
    using namespace shapes_detail;
    if (k == "sphere")
        impl->spec = parse_sphere(table);
    else if (k == "body_of_revolution")
        impl->spec = parse_body(table, false);
    else if (k == "fins")
        impl->spec = parse_fins(table, rm1_tails(), false, 20.0);
    else if (k == "canards")
        impl->spec = parse_canards(table, rm1_canards(), false);
    else if (k == "missile")
        impl->spec = parse_missile(table);
    else if (k == "naca4")
        impl->spec = parse_naca4(table);
    else if (k == "wedge")
        impl->spec = parse_wedge(table);
    else
        impl->spec = parse_circle(table);
    impl->dimension = (k == "naca4" || k == "wedge" || k == "circle") ? 2 : 3;
    return ShapeRecipe(std::move(impl));
}

Triangulation build_surface_3d(const ShapeRecipe& recipe) {
    if (recipe.dimension() != 3)
        throw std::logic_error("build_surface_3d: '" + recipe.kind() + "' is a 2D recipe");
    return std::visit(
        Overloaded{
            [](const SphereSpec& s) { return make_sphere(s); },
            [](const BodySpec& s) { return make_body_of_revolution(s); },
            [](const FinSetSpec& s) { return make_fin_set(s); },
            [](const CanardSetSpec& s) { return make_canard_set(s); },
            [](const MissileSpec& s) { return make_missile(s); },
            [](const auto&) -> Triangulation { throw std::logic_error("unreachable"); },
        },
        recipe.impl().spec);
}

Polyline build_surface_2d(const ShapeRecipe& recipe) {
    if (recipe.dimension() != 2)
        throw std::logic_error("build_surface_2d: '" + recipe.kind() + "' is a 3D recipe");
    return std::visit(Overloaded{
                          [](const Naca4Spec& s) { return make_naca4(s); },
                          [](const WedgeSpec& s) { return make_wedge(s); },
                          [](const CircleSpec& s) { return make_circle(s); },
                          [](const auto&) -> Polyline { throw std::logic_error("unreachable"); },
                      },
                      recipe.impl().spec);
}

bool has_canards(const ShapeRecipe& recipe) {
    const auto& spec = recipe.impl().spec;
    if (std::holds_alternative<CanardSetSpec>(spec)) return true;
    if (const auto* m = std::get_if<MissileSpec>(&spec)) return m->canards.surface.count > 0;
    return false;
}

ShapeRecipe with_canard_deflection(const ShapeRecipe& recipe, double deflection_deg) {
    if (!has_canards(recipe))
        throw std::logic_error("with_canard_deflection: '" + recipe.kind() + "' has no canards");
    if (!(std::abs(deflection_deg) < 90.0))
        throw InputError(
            fmt::format("canard deflection {} deg: must be in (-90, 90)", deflection_deg));
    auto impl = std::make_shared<ShapeRecipe::Impl>(recipe.impl());
    if (auto* c = std::get_if<CanardSetSpec>(&impl->spec)) {
        c->deflection = deflection_deg;
    } else {
        auto& m = std::get<MissileSpec>(impl->spec);
        m.canards.deflection = deflection_deg;
        if (auto problem = missile_root_problem(m)) throw InputError("missile: " + *problem);
    }
    return ShapeRecipe(std::move(impl));
}

std::vector<HingeLine> canard_hinge_lines(const ShapeRecipe& recipe) {
    const auto& spec = recipe.impl().spec;
    if (const auto* c = std::get_if<CanardSetSpec>(&spec)) return canard_hinge_lines(*c);
    if (const auto* m = std::get_if<MissileSpec>(&spec)) return missile_hinge_lines(*m);
    return {};
}

} // namespace cartwheel
