#include "common/shapes/missile.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace cartwheel {

CanardSetSpec rm1_canards() {
    CanardSetSpec c;
    c.name = "canard";
    c.surface.count = 2;
    c.surface.roll = 0.0;
    c.surface.planform = FinPlanform{1.0, 0.4, 0.6, 0.6}; // LE swept 45 deg, TE unswept
    c.surface.section = FinSection{FinSectionKind::double_wedge, 0.04, 0.15};
    c.surface.root_radius = 0.5;
    // At |deflection| 15 deg the root's leading edge, 0.6 D ahead of the hinge, rises 0.16 D;
    // a root plane 0.1 D inside the wall keeps it 0.07 D clear of the 192-gon.
    c.surface.embed_depth = 0.1;
    c.surface.spacing = 1.0 / 64.0;
    c.hinge_x = 3.0;
    c.hinge_fraction = 0.5;
    c.deflection = 0.0;
    return c;
}

FinSetSpec rm1_tails() {
    FinSetSpec t;
    t.name = "tail";
    t.surface.count = 4;
    t.surface.roll = 45.0;
    t.surface.planform = FinPlanform{1.5, 1.0, 1.0, 0.5}; // TE unswept
    t.surface.section = FinSection{FinSectionKind::wedged_plate, 0.05, 0.15};
    t.surface.root_radius = 0.5;
    t.surface.embed_depth = 0.1;
    t.surface.spacing = 1.0 / 32.0;
    t.root_le_x = 20.0 - 1.5; // root trailing edge at the base
    t.cant = 1.0;
    t.cant_axis = 0.5;
    return t;
}

MissileSpec rm1_missile() {
    MissileSpec m;
    m.body = BodySpec{};
    m.body.name = "body";
    m.body.nose = NoseKind::hemisphere;
    m.body.diameter = 1.0;
    m.body.length = 20.0;
    m.body.azimuthal_segments = 192;
    m.body.axial_spacing = 1.0 / 16.0;
    m.canards = rm1_canards();
    m.tails = rm1_tails();
    return m;
}

std::vector<std::string> missile_component_names(const MissileSpec& spec) {
    std::vector<std::string> names{spec.body.name};
    if (spec.canards.surface.count > 0)
        for (auto& n : canard_set_names(spec.canards)) names.push_back(n);
    if (spec.tails.surface.count > 0)
        for (auto& n : fin_set_names(spec.tails)) names.push_back(n);
    return names;
}

namespace {

/// Distance of p from the wall of the faceted cylinder, positive inside: the regular polygon
/// whose facet j spans roll angles 2 pi j / n .. 2 pi (j + 1) / n, outward normal
/// (0, cos t, -sin t) at the middle angle t.
double radial_clearance(const BodySpec& body, const Vec3& p) {
    const int n = body.azimuthal_segments;
    const double inscribed = faceted_radius(body.diameter / 2.0, n);
    double clearance = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
        const double t = 2.0 * std::numbers::pi * (j + 0.5) / n;
        clearance = std::min(clearance, inscribed - (p.y() * std::cos(t) - p.z() * std::sin(t)));
    }
    return clearance;
}

struct RootCheck {
    std::string component;
    double clearance;
    double ahead;   ///< > 0 if a corner is ahead of the shoulder (on the nose)
    double first_x; ///< smallest x of a corner
};

/// Axial comparisons allow the round-off of the root's construction (an uncanted tail's
/// embedded trailing edge is x_le + chord, which can land an ulp past the base: 1.78e-15 at a
/// base of 10).
double axial_tolerance(const BodySpec& body) { return 1e-12 * std::max(body.length, 1.0); }

std::vector<RootCheck> root_checks(const MissileSpec& spec) {
    std::vector<RootCheck> out;
    auto check = [&](const std::string& name, const std::vector<Vec3>& corners) {
        RootCheck c{name, std::numeric_limits<double>::infinity(), 0.0,
                    std::numeric_limits<double>::infinity()};
        for (const Vec3& p : corners) {
            c.clearance = std::min(c.clearance, radial_clearance(spec.body, p));
            c.ahead = std::max(c.ahead, shoulder_x(spec.body) - p.x());
            c.first_x = std::min(c.first_x, p.x());
        }
        out.push_back(c);
    };
    if (spec.canards.surface.count > 0) {
        const auto names = canard_set_names(spec.canards);
        for (int i = 0; i < spec.canards.surface.count; ++i)
            check(names[static_cast<std::size_t>(i)], canard_root_corners(spec.canards, i));
    }
    if (spec.tails.surface.count > 0) {
        const auto names = fin_set_names(spec.tails);
        for (int i = 0; i < spec.tails.surface.count; ++i)
            check(names[static_cast<std::size_t>(i)], fin_root_corners(spec.tails, i));
    }
    return out;
}

} // namespace

std::optional<std::string> missile_root_problem(const MissileSpec& spec) {
    const double tolerance = axial_tolerance(spec.body);
    for (const RootCheck& c : root_checks(spec)) {
        if (c.ahead > tolerance)
            return fmt::format("the root of '{}' reaches {:.3g} ahead of the cylinder part of the "
                               "body (fins must root aft of x = {})",
                               c.component, c.ahead, shoulder_x(spec.body));
        // A root overhanging the base is allowed (the part behind the base is wetted), but
        // some of it must be inside the body, or the fin would not be attached.
        if (!(c.first_x < spec.body.length - tolerance))
            return fmt::format("the root of '{}' lies behind the base (its foremost root corner "
                               "at x = {}, the base at x = {}): fins must root on the body",
                               c.component, c.first_x, spec.body.length);
        if (!(c.clearance > 1e-9 * spec.body.diameter))
            return fmt::format("the embedded root of '{}' is not inside the faceted body "
                               "(clearance {:.3g} at canard deflection {} deg): embed it deeper",
                               c.component, c.clearance, spec.canards.deflection);
    }
    return std::nullopt;
}

double missile_root_clearance(const MissileSpec& spec) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const RootCheck& c : root_checks(spec)) clearance = std::min(clearance, c.clearance);
    return clearance;
}

Triangulation make_missile(const MissileSpec& spec) {
    if (spec.body.nose_tip != Vec3::Zero())
        throw std::logic_error("make_missile: place the missile with MissileSpec::nose_tip");
    if (auto problem = missile_root_problem(spec)) throw InputError("missile: " + *problem);
    Triangulation all = make_body_of_revolution(spec.body);
    if (spec.canards.surface.count > 0) all.append(make_canard_set(spec.canards));
    if (spec.tails.surface.count > 0) all.append(make_fin_set(spec.tails));
    for (std::size_t c = 0; c < all.components.size(); ++c)
        all.components[c].tag = static_cast<std::int32_t>(c + 1);
    if (spec.nose_tip != Vec3::Zero())
        for (Vec3& v : all.vertices) v += spec.nose_tip;
    return all;
}

std::vector<HingeLine> missile_hinge_lines(const MissileSpec& spec) {
    if (spec.canards.surface.count == 0) return {};
    std::vector<HingeLine> lines = canard_hinge_lines(spec.canards);
    for (HingeLine& h : lines) h.point += spec.nose_tip;
    return lines;
}

} // namespace cartwheel
