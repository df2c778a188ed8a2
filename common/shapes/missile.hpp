#pragma once
/// \file
/// The composite missile: a body of revolution, an all-moving canard set and a fixed tail set,
/// each surface its own closed component, fin and canard roots embedded in the faceted body
/// (the mesher takes the union). Sign conventions of roll, deflection and cant: fins.hpp.
///
/// The default MissileSpec is RM-1 (reference/rolling-missile.md), in units of the body
/// diameter D:
/// - body: hemispherical nose (radius 0.5), cylinder, flat base, length 20;
///   192 vertices per ring, rings every 1/16 D on the cylinder;
/// - canards: a pair at roll 0 / 180 (canard_right spans +y, canard_left -y), hinge line at
///   x = 3.0 through 50 % of the root chord; root 1.0, tip 0.4, exposed span 0.6, leading edge
///   swept 45 deg, trailing edge unswept; 4 % double wedge; root embedded 0.1 D; facets about
///   1/64 D;
/// - tails: four at roll 45, 135, 225, 315 deg (tail_1 ... tail_4), root trailing edge at the
///   base before cant; root 1.5, tip 1.0, span 1.0, trailing edge unswept; 5 % wedged plate with
///   wedges 15 % of the chord; cant +1 deg about the root mid-chord (positive roll); root
///   embedded 0.1 D; facets about 1/32 D.
/// Components: body, canard_right, canard_left, tail_1 ... tail_4.

#include "common/shapes/fins.hpp"
#include "common/shapes/solids.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cartwheel {

/// A body with canards and tails. Fin and canard stations are measured from the nose tip.
struct MissileSpec {
    Vec3 nose_tip = Vec3::Zero(); ///< translates the whole missile
    BodySpec body;                ///< its nose_tip must stay at the origin
    CanardSetSpec canards;        ///< count 0: none
    FinSetSpec tails;             ///< count 0: none
};

/// RM-1 (see above).
MissileSpec rm1_missile();
/// RM-1's canard pair and tail set on their own (the defaults of the canards / fins recipes).
CanardSetSpec rm1_canards();
FinSetSpec rm1_tails();

/// Builds the missile: body, then canards, then tails. Throws InputError if a root leaves the
/// faceted body (missile_root_problem()).
Triangulation make_missile(const MissileSpec& spec);
/// Component names in build order.
std::vector<std::string> missile_component_names(const MissileSpec& spec);
/// Hinge lines of the canards, in the body frame (nose_tip applied).
std::vector<HingeLine> missile_hinge_lines(const MissileSpec& spec);

/// Why the union body + fins would not be closed, or nothing: every corner of every embedded
/// root section (at the spec's deflection and cant) must lie aft of the shoulder (on the
/// cylinder part of the body, not on the nose) and strictly inside the faceted cylinder, the
/// regular polygon of azimuthal_segments sides (inscribed radius R cos(pi / n)) continued past
/// the base; some corner must lie ahead of the base. The root sections are convex and so is
/// the faceted cylinder, so the corners decide: the root is buried where it is ahead of the
/// base, and a fin may overhang the base (the part of its root section behind the base is then
/// wetted). Axial comparisons allow 1e-12 of the body length (round-off of the construction: an
/// uncanted tail's trailing edge computed an ulp past the base). Names the component and
/// deflection.
std::optional<std::string> missile_root_problem(const MissileSpec& spec);

/// Smallest distance from a root corner of any canard or tail to the faceted cylinder wall
/// (positive inside), over the spec's current deflection; geometry units.
double missile_root_clearance(const MissileSpec& spec);

} // namespace cartwheel
