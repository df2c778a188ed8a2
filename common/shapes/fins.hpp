#pragma once
/// \file
/// Fin sets and all-moving canards: thin lifting surfaces of similar sections rooted on a body
/// of revolution whose axis is the x axis.
///
/// Conventions (owned here; the missile, the recipes and the motion code follow them):
/// - Frame: x along the body axis from the nose toward the base, z up, y starboard
///   (core/vec.hpp). Angles are in degrees in every spec and recipe.
/// - Roll: positive roll, and roll positions, are counter-clockwise seen from the nose
///   (looking aft, along +x): a right-handed rotation about -x. Geometry: turning +y by +90 deg
///   of roll gives -z, so the span direction at roll phi is s(phi) = (0, cos phi, -sin phi).
/// - Roll position 0 is a span along +y: canard_right spans +y, canard_left (roll 180) -y.
/// - Local fin frame: chord along +x, span s(phi), thickness n = x cross s (so (x, s, n) is
///   right-handed; n = +z at roll 0). Sections are symmetric in n.
/// - Canard deflection: positive delta is leading edge up at roll 0, which pushes the nose up:
///   a right-handed rotation by delta about +y through the hinge point (x_hinge, 0, 0) for both
///   canards of the pair. Geometry: the leading edge, ahead of the hinge at (-a, 0, 0), goes to
///   (-a cos delta, 0, +a sin delta). In general the canards at phi and phi + 180 deg form one
///   all-moving surface turning about the hinge direction s(phi mod 180) (+y for 0 and 180).
/// - Fin cant: a positive cant produces positive roll. Each fin turns by the cant about its own
///   span line through the root mid-chord point (fraction `cant_axis` of the exposed root chord
///   at the body radius), right-handed about -s, which moves its leading edge toward
///   t = -x cross s, the direction the fin moves in positive roll. Geometry: at roll 0,
///   t = -z; the leading edge goes down, the trailing edge up, the axial flow (+x) strikes the
///   upper (+z) face, the load on the fin points along -z = t: a moment about -x, positive.
/// - Planform: exposed root chord c_r at the body radius r_b, tip chord c_t at r_b + span, the
///   leading edge moving aft by `tip_le_offset` from root to tip (span tan(LE sweep)). The
///   root is embedded: the planform continues, chord and leading edge linear in the span
///   coordinate, down to r_b - embed_depth, so every section is the same shape scaled by its
///   chord; a fin is a frustum of a pyramid (a prism if c_t = c_r) with the exact volume
///   V = k h (c0^2 + c0 c_t + c_t^2) / 3, h = span + embed_depth, c0 the chord at the embedded
///   root, k = section area / chord^2 (fin_section_area_ratio()).
/// - Sections: `double_wedge` (sharp LE and TE, ridge at mid-chord, k = t / 2) or
///   `wedged_plate` (flat plate of thickness t with wedges of length w c at LE and TE,
///   k = t (1 - w)); t is the thickness as a fraction of the chord.

#include "common/geometry/surface.hpp"

#include <string>
#include <vector>

namespace cartwheel {

/// The section shape of a fin.
enum class FinSectionKind { double_wedge, wedged_plate };

/// Section: shape, thickness / chord in (0, 0.5), wedge length / chord in (0, 0.5).
struct FinSection {
    FinSectionKind kind = FinSectionKind::double_wedge;
    double thickness = 0.05;
    double wedge_fraction = 0.15; ///< wedged_plate only
};

/// Planform of one fin (geometry units).
struct FinPlanform {
    double root_chord = 1.0;    ///< exposed root chord at the body radius, > 0
    double tip_chord = 0.5;     ///< > 0
    double span = 1.0;          ///< exposed span, body radius to tip, > 0
    double tip_le_offset = 0.5; ///< x(tip LE) - x(root LE) = span tan(LE sweep)
};

/// What fins and canards share: planform, section, root, resolution.
struct LiftingSurfaceSpec {
    FinPlanform planform;
    FinSection section;
    double root_radius = 0.5; ///< body radius where the exposed span starts, >= 0
    double embed_depth = 0.1; ///< root continued this far inside the body, in [0, root_radius)
    int count = 4;            ///< surfaces evenly spaced in roll, [1, 16]
    double roll = 0.0;        ///< roll position of the first surface, deg
    /// Target edge length of the facets (geometry units): each face is a structured grid of
    /// about mean chord / spacing by (span + embed_depth) / spacing quads.
    double spacing = 1.0 / 32.0;
};

/// A fixed fin set (tails).
struct FinSetSpec {
    std::string name = "fin"; ///< components are name_1 ... name_count
    LiftingSurfaceSpec surface;
    double root_le_x = 0.0; ///< x of the exposed root leading edge before cant
    double cant = 0.0;      ///< deg, (-45, 45); positive produces positive roll
    double cant_axis = 0.5; ///< cant axis at this fraction of the exposed root chord, [0, 1]
};

/// An all-moving canard set (a pair by default).
struct CanardSetSpec {
    /// Components: name_right and name_left for a pair, else name_1 ... name_count.
    std::string name = "canard";
    LiftingSurfaceSpec surface;
    double hinge_x = 0.0;        ///< x of the hinge line (it crosses the body axis)
    double hinge_fraction = 0.5; ///< hinge at this fraction of the exposed root chord, [0, 1]
    double deflection = 0.0;     ///< deg, (-90, 90); positive: leading edge up at roll 0
};

/// A rigid rotation axis of a moving component: point, unit direction (right-handed).
struct HingeLine {
    std::string component;
    Vec3 point;
    Vec3 direction;
};

/// Section area / chord^2 of `section` (k in the volume formula above).
double fin_section_area_ratio(const FinSection& section);
/// Exact volume of one fin of `surface` (frustum formula above).
double fin_volume(const LiftingSurfaceSpec& surface);

/// Builds the fin set: `count` closed components, one per fin.
Triangulation make_fin_set(const FinSetSpec& spec);
/// Builds the canards at spec.deflection: `count` closed components.
Triangulation make_canard_set(const CanardSetSpec& spec);
/// Component names of the set, in build order.
std::vector<std::string> fin_set_names(const FinSetSpec& spec);
std::vector<std::string> canard_set_names(const CanardSetSpec& spec);
/// Hinge line of every canard: through (hinge_x, 0, 0) along s(phi mod 180 deg).
std::vector<HingeLine> canard_hinge_lines(const CanardSetSpec& spec);

/// The corners of a surface's embedded root section (its end cap inside the body), after cant
/// or deflection, in the body frame: what must lie inside the body for the union to be closed.
std::vector<Vec3> fin_root_corners(const FinSetSpec& spec, int fin);
std::vector<Vec3> canard_root_corners(const CanardSetSpec& spec, int canard);

/// Unit span direction at roll position `roll_deg`: (0, cos phi, -sin phi).
Vec3 span_direction(double roll_deg);

} // namespace cartwheel
