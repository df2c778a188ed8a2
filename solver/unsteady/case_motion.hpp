#pragma once
/// \file
/// A case's prescribed motion as the dual-time solver needs it at a time level: where the
/// domain is (its rotation body -> inertial), how its faces move (the rigid rotation of the
/// whole domain: roll, or a pitching with treatment = "domain"), how the wall pieces of moving
/// components move relative to the domain (canards about their hinge, components pitching
/// through a fixed mesh with treatment = "relative"), and the frame the loads are reported in.
///
/// Frames and signs: common/motion/frames.hpp; the mesh is the body frame. Units: times are
/// the solver's (geometry units / a_inf) here, converted to seconds for common/motion with the
/// case's time scale; angular velocities in radians per solver time unit. 2D: the 3D motions'
/// rotations about y restricted to the (x, z) plane, which is the 2D (x, y) plane (2D omega is
/// -omega_y: the plane's normal is -y).

#include "common/casefile/case.hpp"
#include "common/mesh/cartesian_mesh.hpp"
#include "solver/motion/face_motion.hpp"
#include "solver/physics/gas.hpp"

#include <optional>
#include <vector>

namespace cartwheel {

template <int Dim> using Rotation = Eigen::Matrix<double, Dim, Dim>;

/// The motion at one time level.
template <int Dim> struct MotionState {
    double time = 0.0;                                          ///< solver units
    Rotation<Dim> body_to_inertial = Rotation<Dim>::Identity(); ///< the domain's rotation
    RigidRotation<Dim> domain;                                  ///< face motion of the whole domain
    /// Per mesh component: its motion relative to the domain (empty: none).
    std::vector<std::optional<RigidRotation<Dim>>> components;
    /// Turns mesh-frame forces and moments into the reporting frame: the non-rolling body frame
    /// of a rolling airframe (the roll undone), the pitching body's own axes when it pitches
    /// through a fixed mesh, else the identity (3D rotation, for the 3D embedding of loads).
    Eigen::Matrix3d loads_frame = Eigen::Matrix3d::Identity();
    double roll_deg = 0.0;       ///< phi(t), 0 without roll
    double roll_rate_hz = 0.0;   ///< dphi/dt in revolutions per second, 0 without roll
    double deflection_deg = 0.0; ///< canard delta(t), 0 without canards
    double pitch_deg = 0.0;      ///< pitching alpha(t), 0 without pitching
    double incidence_deg = 0.0;  ///< freestream alpha + pitching alpha(t): 2D wind axes
};

/// The roll of a free-rolling airframe at a time level: the dual-time run's state, not a
/// function of time (solver/unsteady/free_roll_coupling.hpp).
struct RollState {
    double phi_deg = 0.0;    ///< roll angle, not wrapped
    double rate_deg_s = 0.0; ///< dphi/dt
};

/// The case's motion for a mesh with components `components` (the mesh's order).
template <int Dim> class CaseMotion {
  public:
    /// Throws InputError if the case moves and has no time scale.
    CaseMotion(const Case& c, const std::vector<Component>& components);
    /// The motion at solver time t, reached by a step `dt` (> 0: components moving relative to
    /// the mesh take the step's mean rate, which carries their walls from their place at t - dt
    /// to that at t; <= 0: the instantaneous rate). A free roll (motion.free_roll) takes its
    /// angle and rate from `roll`, which it needs (std::logic_error without); a prescribed
    /// roll ignores it.
    MotionState<Dim> at(double t, double dt = 0.0, const RollState* roll = nullptr) const;
    /// Seconds per solver time unit (1 if the case has no time scale: nothing moves then).
    double seconds_per_unit() const { return m_seconds_per_unit; }

  private:
    const Case& m_case;
    std::vector<int> m_canard;   ///< per mesh component: 1 if it is a canard
    std::vector<int> m_pitching; ///< per mesh component: 1 if it pitches relative to the mesh
    double m_seconds_per_unit = 1.0;
};

/// The state `q` (conserved, momentum in the body axes of time level a) with its momentum turned
/// into the body axes of time level b: u_b = R_b^T R_a u_a (R body -> inertial).
template <int Dim> void turn_momentum(std::vector<Conserved<Dim>>& q,
                                      const Rotation<Dim>& from_body_to_inertial,
                                      const Rotation<Dim>& to_body_to_inertial);

} // namespace cartwheel
