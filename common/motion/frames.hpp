#pragma once
/// \file
/// Frames, signs and units of prescribed motion. Owned here; every header of common/motion
/// follows them.
///
/// Frames (common/core/vec.hpp): the body frame has x along the body axis from the nose to
/// the base, z up in the plane of the angle of attack, y starboard (right-handed). The mesh
/// is built in the body frame. The inertial frame coincides with the body frame at zero roll
/// and zero pitch. 2D cases use (x, y) with y up: a 2D point (x, y) is the 3D point (x, 0, y)
/// of the same frame, so 2D y is 3D z.
///
/// Time: t in seconds, t = 0 at the start of the simulation. Where a non-dimensional time is
/// used it is t* = t V_inf / L_ref (L_ref the case's reference length: the body diameter D
/// of the rolling missile, the chord c of an airfoil); see time_scale.hpp.
///
/// Angles: degrees in every user-facing value (roll angle phi, deflection delta, incidence
/// alpha, their rates in deg/s); radians only inside rotation matrices and in angular
/// velocity vectors (rad/s).
///
/// Signs:
/// - Roll phi: positive counter-clockwise seen from the nose (looking aft, along +x), i.e. a
///   right-handed rotation about -x. The angular velocity of a body rolling at f Hz is
///   omega = -2 pi f e_x.
/// - Canard deflection delta: positive nose (leading edge) up at phi = 0, i.e. a right-handed
///   rotation about +y through the hinge point (about the case's hinge axis in general).
/// - Pitch alpha(t): positive nose up, a right-handed rotation about +y through the pitch
///   point; in 2D a clockwise turn of the (x, y) plane.
///
/// Rigid motion of a point: x_inertial = p + R (x_body - p), R the body->inertial rotation
/// and p a point of the rotation axis. The frame velocity of the moving domain is
/// u_Omega(x) = omega x (x - p); for a rotation about a fixed axis the same formula holds
/// with x and u expressed in either frame.

#include "common/core/vec.hpp"

#include <numbers>

#include <Eigen/Geometry>

namespace cartwheel {

using Mat3 = Eigen::Matrix3d;
using Mat2 = Eigen::Matrix2d;

/// Degrees to radians.
constexpr double deg_to_rad(double deg) { return deg * (std::numbers::pi / 180.0); }
/// Radians to degrees.
constexpr double rad_to_deg(double rad) { return rad * (180.0 / std::numbers::pi); }

/// Right-handed rotation by `angle_rad` about the unit vector `axis` (Rodrigues' formula);
/// `axis` must have unit length (not checked).
Mat3 rotation_about(const Vec3& axis, double angle_rad);

/// `angle_deg` reduced to [0, 360): keeps sin/cos accurate after many revolutions.
double wrap_degrees(double angle_deg);

} // namespace cartwheel
