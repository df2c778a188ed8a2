#pragma once
/// \file
/// How the faces of a flow level move: the swept volume rate s |A| (s = u_Omega . n, the face's
/// normal speed) of every interior face, domain-box face and wall piece, which the ALE fluxes
/// (solver/flux/ale_flux.hpp) and the slip-wall ghost (solver/boundary/boundary_states.hpp)
/// take.
///
/// Every motion here is a rigid rotation (the roll of the whole domain, a pitching domain, a
/// canard turning about its hinge, an airfoil pitching through a fixed mesh): the velocity
/// u(x) = omega x (x - p) is linear in x, so the volume a flat face sweeps per unit time is
/// exactly omega . (M - p x A), M its area moment about the origin (flow_level.hpp). Merged
/// and coarse faces sum the moments of the faces they gather, so the rule is exact on every
/// level, and each closed cell sweeps no net volume (the discrete geometric conservation law:
/// a uniform flow stays uniform to round-off).
///
/// Units: the solver's (lengths in geometry units, time in geometry units / a_inf, so omega in
/// radians per that time). Frame: the body (mesh) frame. 2D: omega is the z component
/// (counter-clockwise positive in the (x, y) plane).

#include "solver/mesh/flow_level.hpp"

#include <optional>
#include <vector>

namespace cartwheel {

/// A rigid rotation: angular velocity `angular_velocity` about the point `pivot`.
template <int Dim> struct RigidRotation {
    AreaMoment<Dim> angular_velocity = AreaMoment<Dim>::Zero();
    Vec<Dim> pivot = Vec<Dim>::Zero();

    /// The volume swept per unit time by a face of area moment `moment` and area vector
    /// `area` (positive along the area vector).
    double volume_rate(const AreaMoment<Dim>& moment, const Vec<Dim>& area) const {
        return angular_velocity.dot(moment - area_moment<Dim>(pivot, area));
    }
    /// The velocity omega x (x - pivot) of the point x.
    Vec<Dim> velocity(const Vec<Dim>& x) const {
        const Vec<Dim> r = x - pivot;
        if constexpr (Dim == 3) {
            return angular_velocity.cross(r);
        } else {
            return Vec<2>(-angular_velocity[0] * r.y(), angular_velocity[0] * r.x());
        }
    }
    bool at_rest() const { return (angular_velocity.array() == 0.0).all(); }
};

/// Swept volume rates s |A| per piece of one level; all three empty: the level is at rest.
template <int Dim> struct FaceMotion {
    std::vector<double> face;     ///< per interior face, along its area vector (owner -> neighbour)
    std::vector<double> boundary; ///< per domain-box face, outward
    std::vector<double> wall;     ///< per wall piece, out of the fluid
    bool moving() const { return !face.empty() || !boundary.empty() || !wall.empty(); }
};

/// The face motion of `level` when the whole domain turns with `domain` and, in addition, the
/// wall pieces of mesh component c turn with `components[c]` relative to the domain (absent or
/// empty optional: the component moves with the domain only). An at-rest domain with no moving
/// component gives an empty FaceMotion. Throws std::invalid_argument if the level lacks its area
/// moments (a level assembled by hand).
template <int Dim> FaceMotion<Dim>
face_motion_of(const FlowLevel<Dim>& level, const RigidRotation<Dim>& domain,
               const std::vector<std::optional<RigidRotation<Dim>>>& components = {});

/// Largest |sum of the swept volume rates of a cell's pieces| over the cells of `level`, divided
/// by the largest |rate| of its pieces: 0 up to round-off (the geometric conservation law).
template <int Dim>
double worst_swept_volume_balance(const FlowLevel<Dim>& level, const FaceMotion<Dim>& motion);

} // namespace cartwheel
