// Recipes: every kind from its defaults, RM-1 from `shape = "missile"` alone, and bad recipes
// rejected with one line naming the key and its line. (Bad values are binary fractions: the
// reader echoes a float with all 17 digits, -0.6 as -0.59999999999999998.)
#include "common/shapes/missile.hpp"
#include "common/shapes/transform.hpp"
#include "shape_test_support.hpp"

using namespace cartwheel;
using cartwheel::test::expect_valid_surface;
using cartwheel::test::input_error_of;
using cartwheel::test::recipe_from;
using ::testing::HasSubstr;

TEST(Recipes, EveryKindBuildsFromItsDefaults) {
    const auto kinds = shape_kinds();
    ASSERT_EQ(kinds.size(), 8u);
    for (const auto& [kind, description] : kinds) {
        SCOPED_TRACE(kind);
        EXPECT_FALSE(description.empty());
        const ShapeRecipe r = recipe_from("shape = \"" + kind + "\"\n");
        EXPECT_EQ(r.kind(), kind);
        const std::vector<std::string> names = r.component_names();
        if (r.dimension() == 3) {
            const Triangulation t = build_surface_3d(r);
            ASSERT_EQ(t.components.size(), names.size());
            for (std::size_t i = 0; i < names.size(); ++i)
                EXPECT_EQ(t.components[i].name, names[i]);
            expect_valid_surface(t, kind, names.size());
            EXPECT_THROW(build_surface_2d(r), std::logic_error);
        } else {
            const Polyline p = build_surface_2d(r);
            ASSERT_EQ(p.components.size(), 1u);
            EXPECT_EQ(p.components[0].name, names[0]);
            expect_valid_surface(p, kind, 1);
            EXPECT_THROW(build_surface_3d(r), std::logic_error);
        }
    }
}

TEST(Recipes, MissileWithoutParametersIsRm1) {
    const ShapeRecipe r = recipe_from("shape = 'missile'\n");
    const Triangulation a = build_surface_3d(r);
    const Triangulation b = make_missile(rm1_missile());
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.facets, b.facets);
    EXPECT_TRUE(has_canards(r));
    EXPECT_EQ(canard_hinge_lines(r).size(), 2u);
}

TEST(Recipes, ParametersReachTheShapes) {
    const ShapeRecipe r = recipe_from(R"(shape = "missile"
nose_tip = [1, 0, 0]
[body]
nose = "tangent_ogive"
nose_length = 2.5
length = 12
azimuthal_segments = 64
[canards]
hinge_x = 4.0
deflection = -5
le_sweep = 30
[tails]
count = 3
roll = 0
section = "double_wedge"
cant = 0
root_le_x = 10
)");
    EXPECT_EQ(r.component_names(), (std::vector<std::string>{"body", "canard_right", "canard_left",
                                                             "tail_1", "tail_2", "tail_3"}));
    const Triangulation t = build_surface_3d(r);
    expect_valid_surface(t, "custom missile", 6);
    const Bounds<3> box = bounds(t);
    EXPECT_EQ(box.lo.x(), 1.0);
    EXPECT_EQ(box.hi.x(), 13.0);
    const auto hinges = canard_hinge_lines(r);
    EXPECT_EQ(hinges.at(0).point, Vec3(5.0, 0.0, 0.0));

    // with_canard_deflection rebuilds what rotating about the hinge lines gives.
    const ShapeRecipe up = with_canard_deflection(r, 7.0);
    Triangulation turned = t;
    for (const HingeLine& h : hinges)
        rotate_components(turned, {h.component}, h.point, h.direction, 12.0);
    const Triangulation rebuilt = build_surface_3d(up);
    for (std::size_t v = 0; v < turned.vertex_count(); ++v)
        ASSERT_LT((turned.vertices[v] - rebuilt.vertices[v]).norm(), 1e-13);
    EXPECT_THROW(with_canard_deflection(recipe_from("shape='sphere'"), 1.0), std::logic_error);
    EXPECT_THROW(with_canard_deflection(r, 90.0), InputError);

    // No canards at all: a cone-cylinder with four rectangular fins.
    const ShapeRecipe plain = recipe_from(R"(shape = "missile"
body = { nose = "cone", half_angle = 20 }
canards = { count = 0 }
tails = { root_chord = 1, tip_chord = 1, tip_le_offset = 0, roll = 0, cant = 0 }
)");
    EXPECT_FALSE(has_canards(plain));
    expect_valid_surface(build_surface_3d(plain), "cone-cylinder", 5);
}

TEST(Recipes, BadRecipesNameTheKeyAndLine) {
    auto error = [](const std::string& text) {
        return input_error_of([&] { recipe_from(text, "case.toml"); });
    };
    auto nested = [](const std::string& text) {
        return input_error_of([&] {
            toml::table doc = TomlTable::parse_text(text, "case.toml");
            TomlTable root(doc, "");
            TomlTable g = root.table("geometry");
            parse_shape_recipe(g);
        });
    };
    EXPECT_EQ(nested("[geometry]\nshape = 'sphere'\nradiuss = 1\n"),
              "case.toml:3: geometry.radiuss: unknown key");
    EXPECT_EQ(nested("[geometry]\nshape = 'sphere'\nradius = -1\n"),
              "case.toml:3: geometry.radius = -1: must be > 0");
    EXPECT_EQ(nested("[geometry]\nshape = 'sphere'\n\nradius = 'big'\n"),
              "case.toml:4: geometry.radius = 'big': expected a number, got a string");
    EXPECT_EQ(nested("[geometry]\nshape = 'sphere'\nsubdivisions = 2.5\n"),
              "case.toml:3: geometry.subdivisions = 2.5: expected an integer, got a float");
    EXPECT_EQ(nested("[geometry]\nshape = 'sphere'\nsubdivisions = 9\n"),
              "case.toml:3: geometry.subdivisions = 9: must be in [0, 8]");
    EXPECT_EQ(nested("[geometry]\nshape = 'missile'\n[geometry.canards]\nspan = -0.5\n"),
              "case.toml:4: geometry.canards.span = -0.5: must be > 0");
    EXPECT_EQ(nested("[geometry]\nshape = 'missile'\n[geometry.canards]\ndeflection = 95\n"),
              "case.toml:4: geometry.canards.deflection = 95: must be in (-90, 90)");
    EXPECT_EQ(nested("[geometry]\nshape = 'missile'\n[geometry.tails]\nthickness = 0.5\n"),
              "case.toml:4: geometry.tails.thickness = 0.5: must be in (0, 0.5)");
    EXPECT_EQ(nested("[geometry]\nshape = 'missile'\n[geometry.body]\nlenght = 20\n"),
              "case.toml:4: geometry.body.lenght: unknown key");

    EXPECT_THAT(error("radius = 1\n"), HasSubstr("missing key 'shape'"));
    EXPECT_THAT(error("shape = 'cube'\n"),
                HasSubstr("case.toml:1: shape = 'cube': must be one of"));
    EXPECT_THAT(error("shape = 'fins'\nle_sweep = 30\ntip_le_offset = 0.25\n"),
                HasSubstr("case.toml:3: tip_le_offset = 0.25: give either le_sweep or"));
    EXPECT_THAT(error("shape = 'fins'\nsection = 'double_wedge'\nwedge_fraction = 0.125\n"),
                HasSubstr("case.toml:3: wedge_fraction = 0.125: only a wedged_plate"));
    EXPECT_THAT(error("shape = 'fins'\nsection = 'ellipse'\n"),
                HasSubstr("case.toml:2: section = 'ellipse': must be one of"));
    EXPECT_THAT(error("shape = 'body_of_revolution'\nnose_length = 2\n"),
                HasSubstr("case.toml:2: nose_length = 2: a hemispherical nose"));
    EXPECT_THAT(
        error("shape = 'body_of_revolution'\nnose = 'tangent_ogive'\nnose_length = 0.375\n"),
        HasSubstr("case.toml:3: nose_length = 0.375: must be >= 0.5"));
    EXPECT_THAT(error("shape = 'body_of_revolution'\nnose = 'cone'\nnose_length = 3\nlength = 2\n"),
                HasSubstr("case.toml:4: length = 2: must be > 3"));
    EXPECT_THAT(error("shape = 'naca4'\ndigits = '0000'\n"),
                HasSubstr("case.toml:2: digits = '0000': thickness digits"));
    EXPECT_THAT(error("shape = 'naca4'\ndigits = 12\n"),
                HasSubstr("case.toml:2: digits = 12: expected a string"));
    EXPECT_THAT(error("shape = 'circle'\ncentre = [0, 0, 0]\n"),
                HasSubstr("case.toml:2: centre: expected 2 numbers, got 3"));
    EXPECT_THAT(error("shape = 'missile'\n[body]\nnose_tip = [1, 0, 0]\n"),
                HasSubstr("body.nose_tip"));
    EXPECT_THAT(error("shape = 'missile'\n[canards]\nroot_radius = 0.75\n"),
                HasSubstr("canards.root_radius = 0.75: set by the body diameter"));
    EXPECT_THAT(error("shape = 'canards'\nembed_depth = 0.75\n"),
                HasSubstr("case.toml:2: embed_depth = 0.75: must be < root_radius"));
    EXPECT_THAT(error("shape = 'fins'\nspacing = 1e-5\n"), HasSubstr("case.toml:2: spacing"));
    // A root too shallow for the recipe's deflection leaves the body: refused at parse time.
    EXPECT_THAT(error("shape = 'missile'\n[canards]\nembed_depth = 0.005\ndeflection = 15\n"),
                HasSubstr("canards: the embedded root of 'canard_right' is not inside"));
    // A root wholly behind the base, or reaching onto the nose, is refused.
    EXPECT_THAT(error("shape = 'missile'\n[tails]\nroot_le_x = 21\n"),
                HasSubstr("tails: the root of 'tail_1' lies behind the base"));
    EXPECT_THAT(error("shape = 'missile'\n[tails]\nroot_le_x = 0.2\n"),
                HasSubstr("ahead of the cylinder part"));
}

TEST(Recipes, FinsMayOverhangTheBaseAndRoundOffIsNoOvershoot) {
    // Tails overhanging the base by 0.5 D (their root section partly behind the base).
    const Triangulation overhang =
        build_surface_3d(recipe_from("shape = 'missile'\n[tails]\nroot_le_x = 19\n"));
    EXPECT_EQ(overhang.components.size(), 7u);
    // Issue 23: the embedded trailing edge of these uncanted tails, computed as x_le + chord,
    // was 10 + 1.78e-15, an ulp past the base; it is now on the trailing-edge line, at the base.
    const ShapeRecipe r = recipe_from("shape = 'missile'\nbody = { length = 10 }\n"
                                      "tails = { root_chord = 0.6, tip_chord = 0.3, cant = 0 }\n");
    const Triangulation t = build_surface_3d(r);
    double aft = -1e300;
    for (const Vec3& v : t.vertices) aft = std::max(aft, v.x());
    EXPECT_EQ(aft, 10.0);
    // Axial comparisons allow round-off: an embedded root corner 1e-15 ahead of the shoulder
    // (x = 0.5 for the hemisphere) is on the cylinder; 1e-6 ahead is not.
    MissileSpec m = rm1_missile();
    m.canards.surface.count = 0;
    m.tails.cant = 0.0;
    const double embedded_le = m.tails.surface.planform.tip_le_offset *
                               m.tails.surface.embed_depth / m.tails.surface.planform.span;
    m.tails.root_le_x = 0.5 + embedded_le - 1e-15;
    EXPECT_FALSE(missile_root_problem(m).has_value()) << *missile_root_problem(m);
    m.tails.root_le_x = 0.5 + embedded_le - 1e-6;
    ASSERT_TRUE(missile_root_problem(m).has_value());
    EXPECT_THAT(*missile_root_problem(m), HasSubstr("ahead of the cylinder part"));
}
