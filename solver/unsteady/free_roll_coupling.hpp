#pragma once
/// \file
/// The free roll of a dual-time run (`[motion.roll] free = true`), coupled loosely to the flow:
/// per physical step n -> n+1
/// 1. predict(): the roll at t_{n+1} from the levels n and n-1 (common/motion/free_roll.hpp:
///    Adams-Bashforth 2 for the rate, the trapezoidal rule for the angle);
/// 2. the flow step is solved with that motion (the domain turned by the predicted angle, its
///    faces and walls moving at the predicted rate);
/// 3. correct(): the rolling moment of the flow reached gives the acceleration at t_{n+1}, and
///    the trapezoidal rule the rate and angle of level n+1, which the run carries on (the
///    state's body axes, forces.csv, the next prediction, the restart).
/// One flow solve a step, second order in time (docs/unsteady.md, "Free roll").
///
/// Units and signs: solver time units (geometry units / a_inf; the rate handed to CaseMotion
/// in deg/s), angles in degrees, phi and its rate positive in the roll sense (counter-clockwise
/// seen from the nose, right-handed about -x: common/motion/frames.hpp). The driving moment is
/// M_phi = -M_x about the roll axis (the body x axis through motion.roll.axis_point), the
/// sense of C_l (solver/loads/loads.hpp); the wall loads come about the case's moment centre
/// and are moved to the axis. The inertia in solver units is I_nd L^5 (I_nd = I_xx /
/// (rho_inf L_ref^5), L = reference.length in geometry units), so dp/dt = M_phi / (I_nd L^5).

#include "common/casefile/case.hpp"
#include "common/motion/free_roll.hpp"
#include "solver/loads/loads.hpp"
#include "solver/unsteady/case_motion.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cartwheel {

class FreeRollCoupling {
  public:
    /// For case `c` (c.motion.free_roll and c.motion.roll set; std::logic_error otherwise),
    /// `seconds_per_unit` seconds per solver time unit (CaseMotion::seconds_per_unit). Level 0
    /// is the case's roll at t = 0 with an acceleration still unknown: start() sets it.
    FreeRollCoupling(const Case& c, double seconds_per_unit);

    /// Level 0 gets the acceleration of the initial state's wall loads `loads` (total, mesh
    /// frame, solver units, about the moment centre), evaluated with the motion at t = 0.
    void start(const ForceMoment& loads);
    /// The levels of a restart's record (record()); throws InputError naming `file` if it is
    /// malformed.
    void resume(const std::vector<double>& record, const std::string& file);
    /// Levels n and n-1 as stored in a restart: time, phi, rate, acceleration of level n, then
    /// (if there is one) of level n-1.
    std::vector<double> record() const;

    /// The roll to solve the step to t_n + dt with (dt > 0, solver units); kept for
    /// predicted_rate_hz().
    RollState predict(double dt);
    /// Completes the step to `time` with the total wall loads `loads` of the flow solved there
    /// (mesh frame, solver units, about the moment centre).
    void correct(double time, const ForceMoment& loads);

    /// The roll of level n and of level n-1 (none before the first step).
    RollState now() const { return state_of(m_roll.now()); }
    std::optional<RollState> before() const;
    /// The rate of the last prediction, Hz (0 before the first step).
    double predicted_rate_hz() const { return m_predicted_rate_hz; }
    /// C_l about the roll axis (positive in the roll sense) of the last loads given.
    double rolling_moment_coefficient() const { return m_rolling_moment_coefficient; }

  private:
    /// M_phi of `loads` divided by the inertia, deg per solver time unit squared; keeps C_l.
    double acceleration_of(const ForceMoment& loads);
    RollState state_of(const FreeRollLevel& level) const;

    Vec3 m_moment_centre;
    Vec3 m_axis_point;
    double m_inertia;          ///< solver units, I_nd L^5
    double m_seconds_per_unit; ///< seconds per solver time unit
    double m_moment_scale;     ///< q_inf S_ref L_ref, solver units: M_phi / this is C_l
    FreeRollIntegrator m_roll;
    double m_predicted_rate_hz = 0.0;
    double m_rolling_moment_coefficient = 0.0;
};

} // namespace cartwheel
