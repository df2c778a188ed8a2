#include "common/shapes/fins.hpp"

#include "common/shapes/mesh_builder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace cartwheel {

namespace {

using shapes_detail::MeshBuilder;

constexpr double deg = std::numbers::pi / 180.0;

/// A rigid rotation about an axis through `pivot`; the identity is applied as such so that a
/// surface built at zero angle is bit-identical to the unrotated construction, and the matrix
/// is the one rotate_components() uses, so a rotated surface equals a rebuilt one.
struct Placement {
    Vec3 pivot = Vec3::Zero();
    Vec3 axis = Vec3::UnitX();
    double angle_deg = 0.0;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();

    Placement(const Vec3& pivot_point, const Vec3& axis_direction, double angle)
        : pivot(pivot_point), axis(axis_direction), angle_deg(angle),
          rotation(shapes_detail::rotation_matrix(axis_direction, angle)) {}

    Vec3 apply(const Vec3& p) const {
        if (angle_deg == 0.0) return p;
        return shapes_detail::rotate_about(rotation, pivot, p);
    }
};

/// Maps the fin's planform coordinates (span coordinate sigma from the body radius, chord
/// fraction xi, thickness coordinate eta as a fraction of the local chord) to the body frame
/// before the cant or deflection.
struct FinFrame {
    const LiftingSurfaceSpec* spec;
    double root_le_x;
    Vec3 s; ///< span direction
    Vec3 n; ///< thickness direction, x cross s

    double chord(double sigma) const {
        const FinPlanform& p = spec->planform;
        return p.root_chord + (p.tip_chord - p.root_chord) * sigma / p.span;
    }
    Vec3 point(double sigma, double xi, double eta) const {
        const FinPlanform& p = spec->planform;
        const double c = chord(sigma);
        const double x_le = root_le_x + p.tip_le_offset * sigma / p.span;
        // The trailing edge from its own line, x_te(sigma) = root TE + TE offset * sigma / span:
        // an unswept one (TE offset exactly 0, the default) is then at one x at every station,
        // the base's for tails flush with it. (x_le + c can land an ulp aft, which put the
        // embedded root corner of issue 23's uncanted tails 1.78e-15 behind the base, and left
        // slivers below round-off in the union.) Bit-identical to x_le + c for RM-1.
        const double x = xi == 1.0
                             ? (root_le_x + p.root_chord) +
                                   (p.tip_le_offset - (p.root_chord - p.tip_chord)) * sigma / p.span
                             : x_le + xi * c;
        return Vec3(x, 0.0, 0.0) + (spec->root_radius + sigma) * s + eta * c * n;
    }
};

FinFrame make_frame(const LiftingSurfaceSpec& spec, double roll_deg, double root_le_x) {
    const Vec3 s = span_direction(roll_deg);
    return FinFrame{&spec, root_le_x, s, Vec3::UnitX().cross(s)};
}

/// Corner points (xi, eta) of the upper half of the section, leading edge to trailing edge.
std::vector<Vec2> section_corners(const FinSection& section) {
    const double h = section.thickness / 2.0;
    if (section.kind == FinSectionKind::double_wedge)
        return {Vec2(0.0, 0.0), Vec2(0.5, h), Vec2(1.0, 0.0)};
    const double w = section.wedge_fraction;
    return {Vec2(0.0, 0.0), Vec2(w, h), Vec2(1.0 - w, h), Vec2(1.0, 0.0)};
}

/// The upper chain LE..TE with about `segments` pieces shared among the corner-to-corner
/// edges by length; every corner is kept, so the section's sharp edges are exact.
std::vector<Vec2> upper_chain(const FinSection& section, int segments) {
    const std::vector<Vec2> corners = section_corners(section);
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < corners.size(); ++i)
        total += (corners[i + 1] - corners[i]).norm();
    std::vector<Vec2> chain{corners.front()};
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
        const double share = (corners[i + 1] - corners[i]).norm() / total;
        const int pieces = std::max(1, static_cast<int>(std::lround(segments * share)));
        for (int k = 1; k < pieces; ++k) {
            const double f = static_cast<double>(k) / pieces;
            chain.push_back((1.0 - f) * corners[i] + f * corners[i + 1]);
        }
        chain.push_back(corners[i + 1]);
    }
    return chain;
}

void check_surface_spec(const LiftingSurfaceSpec& spec) {
    const FinPlanform& p = spec.planform;
    const bool ok = p.root_chord > 0.0 && p.tip_chord > 0.0 && p.span > 0.0 &&
                    std::isfinite(p.tip_le_offset) && spec.section.thickness > 0.0 &&
                    spec.section.thickness < 0.5 && spec.section.wedge_fraction > 0.0 &&
                    spec.section.wedge_fraction < 0.5 && spec.root_radius >= 0.0 &&
                    spec.embed_depth >= 0.0 &&
                    (spec.embed_depth < spec.root_radius || spec.embed_depth == 0.0) &&
                    spec.count >= 1 && spec.count <= 16 && spec.spacing > 0.0;
    if (!ok) throw std::logic_error("fin: parameters out of range (the recipe checks them)");
    const double c0 = p.root_chord + (p.root_chord - p.tip_chord) * spec.embed_depth / p.span;
    if (!(c0 > 0.0)) throw std::logic_error("fin: the embedded root chord vanishes");
}

/// Builds one closed fin: the section loop swept over span stations (planar faces, every
/// quad on one face of the frustum), closed by flat caps at the embedded root and the tip.
Triangulation build_fin(const LiftingSurfaceSpec& spec, const FinFrame& frame,
                        const Placement& placement, const std::string& name) {
    const FinPlanform& p = spec.planform;
    const double height = p.span + spec.embed_depth;
    const double c0 = frame.chord(-spec.embed_depth);
    const int chord_segments =
        std::max(2, static_cast<int>(std::ceil((c0 + p.tip_chord) / 2.0 / spec.spacing)));
    const int span_segments = std::max(1, static_cast<int>(std::ceil(height / spec.spacing)));
    if (chord_segments > 4096 || span_segments > 4096)
        throw std::logic_error("fin: spacing too small (the recipe limits it)");

    const std::vector<Vec2> upper = upper_chain(spec.section, chord_segments);
    const int m = static_cast<int>(upper.size()) - 1; // upper points 0 (LE) .. m (TE)
    const int loop = 2 * m;                           // LE, upper, TE, lower back toward LE
    auto section_point = [&](int q) {
        return q <= m ? upper[q] : Vec2(upper[loop - q].x(), -upper[loop - q].y());
    };

    MeshBuilder mesh;
    for (int k = 0; k <= span_segments; ++k) {
        const double sigma = -spec.embed_depth + height * k / span_segments;
        for (int q = 0; q < loop; ++q) {
            const Vec2 xe = section_point(q);
            mesh.add_vertex(placement.apply(frame.point(sigma, xe.x(), xe.y())));
        }
    }
    auto v = [&](int k, int q) { return static_cast<std::int32_t>(k * loop + (q % loop)); };
    // Sides: with (x, s, n) right-handed and the loop running over the upper side toward +x,
    // (P[k][q], P[k][q+1], P[k+1][q]) faces outward.
    for (int k = 0; k < span_segments; ++k)
        for (int q = 0; q < loop; ++q) {
            mesh.add_triangle(v(k, q), v(k, q + 1), v(k + 1, q));
            mesh.add_triangle(v(k, q + 1), v(k + 1, q + 1), v(k + 1, q));
        }
    // Caps: a strip between the upper and lower chains, (LE, U1, L1) facing +s at the tip.
    auto cap = [&](int k, bool tip) {
        auto tri = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
            if (tip)
                mesh.add_triangle(a, b, c);
            else
                mesh.add_triangle(a, c, b);
        };
        auto up = [&](int i) { return v(k, i); };
        auto low = [&](int i) { return v(k, loop - i); };
        tri(up(0), up(1), low(1));
        for (int i = 1; i + 1 < m; ++i) {
            tri(up(i), up(i + 1), low(i + 1));
            tri(up(i), low(i + 1), low(i));
        }
        tri(up(m - 1), up(m), low(m - 1));
    };
    cap(span_segments, true);
    cap(0, false);
    return mesh.finish(name);
}

std::vector<Vec3> root_corners(const LiftingSurfaceSpec& spec, const FinFrame& frame,
                               const Placement& placement) {
    std::vector<Vec3> out;
    for (const Vec2& c : section_corners(spec.section)) {
        out.push_back(placement.apply(frame.point(-spec.embed_depth, c.x(), c.y())));
        if (c.y() != 0.0)
            out.push_back(placement.apply(frame.point(-spec.embed_depth, c.x(), -c.y())));
    }
    return out;
}

double fin_roll(const LiftingSurfaceSpec& spec, int i) {
    return spec.roll + 360.0 * i / spec.count;
}

Placement cant_placement(const FinSetSpec& spec, const FinFrame& frame) {
    const LiftingSurfaceSpec& s = spec.surface;
    const Vec3 pivot = Vec3(spec.root_le_x + spec.cant_axis * s.planform.root_chord, 0.0, 0.0) +
                       s.root_radius * frame.s;
    return Placement{pivot, -frame.s, spec.cant};
}

double canard_root_le_x(const CanardSetSpec& spec) {
    return spec.hinge_x - spec.hinge_fraction * spec.surface.planform.root_chord;
}

Vec3 hinge_direction(double roll_deg) {
    double r = std::fmod(roll_deg, 180.0);
    if (r < 0.0) r += 180.0;
    return span_direction(r);
}

Placement deflection_placement(const CanardSetSpec& spec, int i) {
    return Placement{Vec3(spec.hinge_x, 0.0, 0.0), hinge_direction(fin_roll(spec.surface, i)),
                     spec.deflection};
}

} // namespace

Vec3 span_direction(double roll_deg) {
    // Exact at multiples of 90 deg, so that opposite components are mirror images bit for bit.
    const double quarter = roll_deg / 90.0;
    if (quarter == std::floor(quarter) && std::abs(quarter) < 1e9) {
        const Vec2 cs = shapes_detail::turn_cos_sin(static_cast<long>(quarter), 4);
        return Vec3(0.0, cs.x(), -cs.y());
    }
    return Vec3(0.0, std::cos(roll_deg * deg), -std::sin(roll_deg * deg));
}

double fin_section_area_ratio(const FinSection& section) {
    if (section.kind == FinSectionKind::double_wedge) return section.thickness / 2.0;
    return section.thickness * (1.0 - section.wedge_fraction);
}

double fin_volume(const LiftingSurfaceSpec& spec) {
    const FinPlanform& p = spec.planform;
    const double c0 = p.root_chord + (p.root_chord - p.tip_chord) * spec.embed_depth / p.span;
    const double ct = p.tip_chord;
    return fin_section_area_ratio(spec.section) * (p.span + spec.embed_depth) *
           (c0 * c0 + c0 * ct + ct * ct) / 3.0;
}

std::vector<std::string> fin_set_names(const FinSetSpec& spec) {
    std::vector<std::string> names;
    names.reserve(static_cast<std::size_t>(spec.surface.count));
    for (int i = 0; i < spec.surface.count; ++i)
        names.push_back(fmt::format("{}_{}", spec.name, i + 1));
    return names;
}

std::vector<std::string> canard_set_names(const CanardSetSpec& spec) {
    if (spec.surface.count == 2) return {spec.name + "_right", spec.name + "_left"};
    std::vector<std::string> names;
    names.reserve(static_cast<std::size_t>(spec.surface.count));
    for (int i = 0; i < spec.surface.count; ++i)
        names.push_back(fmt::format("{}_{}", spec.name, i + 1));
    return names;
}

Triangulation make_fin_set(const FinSetSpec& spec) {
    check_surface_spec(spec.surface);
    if (!(std::abs(spec.cant) < 45.0) || spec.cant_axis < 0.0 || spec.cant_axis > 1.0)
        throw std::logic_error("fin set: cant out of range");
    const std::vector<std::string> names = fin_set_names(spec);
    Triangulation all;
    for (int i = 0; i < spec.surface.count; ++i) {
        const FinFrame frame = make_frame(spec.surface, fin_roll(spec.surface, i), spec.root_le_x);
        all.append(build_fin(spec.surface, frame, cant_placement(spec, frame), names[i]));
    }
    for (std::size_t c = 0; c < all.components.size(); ++c)
        all.components[c].tag = static_cast<std::int32_t>(c + 1);
    return all;
}

Triangulation make_canard_set(const CanardSetSpec& spec) {
    check_surface_spec(spec.surface);
    if (!(std::abs(spec.deflection) < 90.0) || spec.hinge_fraction < 0.0 ||
        spec.hinge_fraction > 1.0)
        throw std::logic_error("canard set: deflection out of range");
    const std::vector<std::string> names = canard_set_names(spec);
    Triangulation all;
    for (int i = 0; i < spec.surface.count; ++i) {
        const FinFrame frame =
            make_frame(spec.surface, fin_roll(spec.surface, i), canard_root_le_x(spec));
        all.append(build_fin(spec.surface, frame, deflection_placement(spec, i), names[i]));
    }
    for (std::size_t c = 0; c < all.components.size(); ++c)
        all.components[c].tag = static_cast<std::int32_t>(c + 1);
    return all;
}

std::vector<HingeLine> canard_hinge_lines(const CanardSetSpec& spec) {
    std::vector<HingeLine> lines;
    const std::vector<std::string> names = canard_set_names(spec);
    for (int i = 0; i < spec.surface.count; ++i) {
        const Placement p = deflection_placement(spec, i);
        lines.push_back(HingeLine{names[i], p.pivot, p.axis});
    }
    return lines;
}

std::vector<Vec3> fin_root_corners(const FinSetSpec& spec, int fin) {
    const FinFrame frame = make_frame(spec.surface, fin_roll(spec.surface, fin), spec.root_le_x);
    return root_corners(spec.surface, frame, cant_placement(spec, frame));
}

std::vector<Vec3> canard_root_corners(const CanardSetSpec& spec, int canard) {
    const FinFrame frame =
        make_frame(spec.surface, fin_roll(spec.surface, canard), canard_root_le_x(spec));
    return root_corners(spec.surface, frame, deflection_placement(spec, canard));
}

} // namespace cartwheel
