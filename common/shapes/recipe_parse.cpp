// Readers of every recipe kind: names, defaults and ranges of the parameters. The lead's
// case-file reference documents them from here; keep the two in step.
#include "common/shapes/recipe_impl.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace cartwheel::shapes_detail {

namespace {

Range open_interval(double lo, double hi) { return Range{lo, hi, true, true}; }

Vec3 read_vec3(TomlTable& t, std::string_view key, const Vec3& fallback) {
    if (!t.has(key)) return fallback;
    const auto a = t.vector<3>(key);
    return Vec3(a[0], a[1], a[2]);
}

Vec2 read_vec2(TomlTable& t, std::string_view key, const Vec2& fallback) {
    if (!t.has(key)) return fallback;
    const auto a = t.vector<2>(key);
    return Vec2(a[0], a[1]);
}

int read_int(TomlTable& t, std::string_view key, int fallback, int lo, int hi) {
    return static_cast<int>(t.integer_or(key, fallback, Range::between(lo, hi)));
}

std::string read_name(TomlTable& t, const std::string& fallback) {
    std::string name = t.string_or("name", fallback);
    if (name.empty()) t.fail("name", "must not be empty");
    return name;
}

/// Rejects giving both of two alternative keys.
void exclusive(TomlTable& t, std::string_view a, std::string_view b) {
    if (t.has(a) && t.has(b)) t.fail(b, fmt::format("give either {} or {}, not both", a, b));
}

/// Planform, section, root and resolution of fins and canards.
void parse_lifting_surface(TomlTable& t, LiftingSurfaceSpec& s, bool in_missile) {
    s.count = read_int(t, "count", s.count, in_missile ? 0 : 1, 16);
    s.roll = t.number_or("roll", s.roll, Range::between(-360.0, 360.0));
    FinPlanform& p = s.planform;
    p.root_chord = t.number_or("root_chord", p.root_chord, Range::positive());
    p.tip_chord = t.number_or("tip_chord", p.tip_chord, Range::positive());
    p.span = t.number_or("span", p.span, Range::positive());
    exclusive(t, "le_sweep", "tip_le_offset");
    if (auto sweep = t.optional_number("le_sweep", open_interval(-80.0, 80.0)))
        p.tip_le_offset = p.span * std::tan(*sweep * std::numbers::pi / 180.0);
    else // default: trailing edge unswept
        p.tip_le_offset = t.number_or("tip_le_offset", p.root_chord - p.tip_chord);

    const std::string section = t.choice_or(
        "section", s.section.kind == FinSectionKind::double_wedge ? "double_wedge" : "wedged_plate",
        {"double_wedge", "wedged_plate"});
    s.section.kind =
        section == "double_wedge" ? FinSectionKind::double_wedge : FinSectionKind::wedged_plate;
    s.section.thickness = t.number_or("thickness", s.section.thickness, open_interval(0.0, 0.5));
    if (s.section.kind == FinSectionKind::wedged_plate)
        s.section.wedge_fraction =
            t.number_or("wedge_fraction", s.section.wedge_fraction, open_interval(0.0, 0.5));
    else if (t.has("wedge_fraction"))
        t.fail("wedge_fraction", "only a wedged_plate section has wedges");

    if (in_missile && t.has("root_radius"))
        t.fail("root_radius", "set by the body diameter in a missile");
    s.root_radius = t.number_or("root_radius", s.root_radius, Range::non_negative());
    s.embed_depth = t.number_or("embed_depth", s.embed_depth, Range::non_negative());
    if (s.embed_depth > 0.0 && !(s.embed_depth < s.root_radius))
        t.fail("embed_depth", fmt::format("must be < root_radius = {}", s.root_radius));
    const double c0 = p.root_chord + (p.root_chord - p.tip_chord) * s.embed_depth / p.span;
    if (!(c0 > 0.0))
        t.fail("embed_depth", "the chord extrapolated to the embedded root would vanish");

    s.spacing = t.number_or("spacing", s.spacing, Range::positive());
    const double chord_pieces = (c0 + p.tip_chord) / 2.0 / s.spacing;
    const double span_pieces = (p.span + s.embed_depth) / s.spacing;
    if (chord_pieces > 4096 || span_pieces > 4096)
        t.fail("spacing", "too small: more than 4096 facets along the chord or the span");
}

NoseKind nose_kind(const std::string& s) {
    if (s == "cone") return NoseKind::cone;
    if (s == "tangent_ogive") return NoseKind::tangent_ogive;
    return NoseKind::hemisphere;
}

} // namespace

SphereSpec parse_sphere(TomlTable& t) {
    SphereSpec s;
    s.name = read_name(t, s.name);
    s.centre = read_vec3(t, "centre", s.centre);
    s.radius = t.number_or("radius", s.radius, Range::positive());
    s.subdivisions = read_int(t, "subdivisions", s.subdivisions, 0, 8);
    t.finish();
    return s;
}

BodySpec parse_body(TomlTable& t, bool in_missile) {
    BodySpec b;
    b.name = read_name(t, b.name);
    if (in_missile && t.has("nose_tip"))
        t.fail("nose_tip", "place a missile with its own top-level nose_tip");
    b.nose_tip = read_vec3(t, "nose_tip", b.nose_tip);
    b.nose = nose_kind(t.choice_or("nose", "hemisphere", {"hemisphere", "cone", "tangent_ogive"}));
    b.diameter = t.number_or("diameter", b.diameter, Range::positive());
    const double radius = b.diameter / 2.0;
    switch (b.nose) {
    case NoseKind::hemisphere:
        for (const char* key : {"nose_length", "half_angle"})
            if (t.has(key)) t.fail(key, "a hemispherical nose is diameter / 2 long");
        b.nose_length = radius;
        break;
    case NoseKind::cone:
        exclusive(t, "nose_length", "half_angle");
        if (auto angle = t.optional_number("half_angle", open_interval(0.0, 90.0)))
            b.nose_length = radius / std::tan(*angle * std::numbers::pi / 180.0);
        else
            b.nose_length = t.number_or("nose_length", b.nose_length, Range::positive());
        break;
    case NoseKind::tangent_ogive:
        if (t.has("half_angle")) t.fail("half_angle", "only a cone nose has a half-angle");
        // Shorter than the radius the arc would bulge ahead of its own tip.
        b.nose_length = t.number_or("nose_length", b.nose_length, Range::at_least(radius));
        break;
    }
    b.length = t.number_or("length", b.length, Range::greater_than(b.nose_length));
    b.azimuthal_segments = read_int(t, "azimuthal_segments", b.azimuthal_segments, 8, 4096);
    b.axial_spacing = t.number_or("axial_spacing", b.axial_spacing, Range::positive());
    if ((b.length - b.nose_length) / b.axial_spacing > 100000)
        t.fail("axial_spacing", "too small: more than 100000 rings on the cylinder");
    b.nose_segments = read_int(t, "nose_segments", 0, 1, 100000);
    t.finish();
    return b;
}

FinSetSpec parse_fins(TomlTable& t, FinSetSpec f, bool in_missile, double base_x) {
    f.name = read_name(t, f.name);
    parse_lifting_surface(t, f.surface, in_missile);
    exclusive(t, "root_le_x", "root_te_x");
    if (auto le = t.optional_number("root_le_x"))
        f.root_le_x = *le;
    else // default: root trailing edge at the base
        f.root_le_x = t.number_or("root_te_x", base_x) - f.surface.planform.root_chord;
    f.cant = t.number_or("cant", f.cant, open_interval(-45.0, 45.0));
    f.cant_axis = t.number_or("cant_axis", f.cant_axis, Range::between(0.0, 1.0));
    t.finish();
    return f;
}

CanardSetSpec parse_canards(TomlTable& t, CanardSetSpec c, bool in_missile) {
    c.name = read_name(t, c.name);
    parse_lifting_surface(t, c.surface, in_missile);
    c.hinge_x = t.number_or("hinge_x", c.hinge_x);
    c.hinge_fraction = t.number_or("hinge_fraction", c.hinge_fraction, Range::between(0.0, 1.0));
    c.deflection = t.number_or("deflection", c.deflection, open_interval(-90.0, 90.0));
    t.finish();
    return c;
}

MissileSpec parse_missile(TomlTable& t) {
    MissileSpec m = rm1_missile();
    m.nose_tip = read_vec3(t, "nose_tip", m.nose_tip);
    if (auto body = t.optional_table("body")) m.body = parse_body(*body, true);
    const double radius = m.body.diameter / 2.0;
    m.canards.surface.root_radius = radius;
    m.tails.surface.root_radius = radius;
    if (auto canards = t.optional_table("canards"))
        m.canards = parse_canards(*canards, m.canards, true);
    if (auto tails = t.optional_table("tails"))
        m.tails = parse_fins(*tails, m.tails, true, m.body.length);
    else
        m.tails.root_le_x = m.body.length - m.tails.surface.planform.root_chord;
    t.finish();

    // The union of body and fins is closed only if every embedded root stays inside.
    MissileSpec canards_only = m;
    canards_only.tails.surface.count = 0;
    if (auto problem = missile_root_problem(canards_only))
        t.fail(t.has("canards") ? "canards" : "", *problem);
    if (auto problem = missile_root_problem(m)) t.fail(t.has("tails") ? "tails" : "", *problem);
    return m;
}

Naca4Spec parse_naca4(TomlTable& t) {
    Naca4Spec a;
    a.name = read_name(t, a.name);
    if (t.has("digits")) {
        const std::string problem = set_naca4_digits(a, t.string("digits"));
        if (!problem.empty()) t.fail("digits", problem);
    }
    a.closure = t.choice_or("closure", "extended", {"extended", "modified"}) == "modified"
                    ? NacaClosure::modified
                    : NacaClosure::extended;
    a.chord = t.number_or("chord", a.chord, Range::positive());
    a.leading_edge = read_vec2(t, "leading_edge", a.leading_edge);
    a.pitch = t.number_or("pitch", a.pitch, open_interval(-90.0, 90.0));
    a.pitch_axis = t.number_or("pitch_axis", a.pitch_axis, Range::between(0.0, 1.0));
    a.points_per_side = read_int(t, "points_per_side", a.points_per_side, 9, 100001);
    t.finish();
    return a;
}

WedgeSpec parse_wedge(TomlTable& t) {
    WedgeSpec w;
    w.name = read_name(t, w.name);
    w.apex = read_vec2(t, "apex", w.apex);
    w.half_angle = t.number_or("half_angle", w.half_angle, Range{0.0, 80.0, true, false});
    w.length = t.number_or("length", w.length, Range::positive());
    w.segments = read_int(t, "segments", w.segments, 1, 100000);
    t.finish();
    return w;
}

CircleSpec parse_circle(TomlTable& t) {
    CircleSpec c;
    c.name = read_name(t, c.name);
    c.centre = read_vec2(t, "centre", c.centre);
    c.radius = t.number_or("radius", c.radius, Range::positive());
    c.segments = read_int(t, "segments", c.segments, 3, 1000000);
    t.finish();
    return c;
}

} // namespace cartwheel::shapes_detail
