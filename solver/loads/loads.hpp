#pragma once
/// \file
/// Forces and moments on the walls, as coefficients.
///
/// The force on the body through a wall piece is the momentum flux the discretisation sends
/// through it (the wall's numerical flux: the reconstructed wall pressure times the area
/// vector, which points into the body), minus p_inf times the area vector (so a component that
/// is not closed on its own gets its gauge loads). Moments about the case's moment centre.
///
/// Coefficients divide by q_inf S_ref (forces) and q_inf S_ref L_ref (moments), q_inf = M^2/2
/// in solver units (physics/gas.hpp). Signs, in the body frame (x nose -> base, z up, y
/// starboard; 2D: x aft, y up):
/// - 3D: C_A = F_x (axial, toward the base), C_Y = F_y (starboard), C_N = F_z (up);
///   C_l = -M_x (positive in the positive roll sense: counter-clockwise seen from the nose),
///   C_m = M_y (nose up), C_n = -M_z (nose to starboard).
/// - 2D: C_A = F_x, C_N = F_y, C_m = -M_z (nose up); wind axes: C_D = C_A cos a + C_N sin a,
///   C_L = C_N cos a - C_A sin a, a the angle of attack.

#include "common/casefile/case.hpp"
#include "solver/discretization/level_residual.hpp"

#include <string>
#include <vector>

namespace cartwheel {

/// Force and moment (3 components; in 2D only z of the moment is used).
struct ForceMoment {
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero();
    ForceMoment& operator+=(const ForceMoment& o) {
        force += o.force;
        moment += o.moment;
        return *this;
    }
};

/// `l` turned into another frame: `frame` times its force and its moment (the rotation from the
/// mesh frame to the frame the loads are reported in).
inline ForceMoment turned(const Eigen::Matrix3d& frame, const ForceMoment& l) {
    ForceMoment out;
    out.force = frame * l.force;
    out.moment = frame * l.moment;
    return out;
}

/// Per component (mesh component order), dimensional in solver units.
template <int Dim>
std::vector<ForceMoment> integrate_wall_loads(const LevelResidual<Dim>& fine, double p_inf,
                                              const Vec3& moment_centre, std::size_t components);

/// Reference quantities of the coefficients.
struct LoadReference {
    double dynamic_pressure = 0.0; ///< q_inf, solver units
    double area = 1.0;
    double length = 1.0;
    double alpha_deg = 0.0; ///< for the 2D wind axes
};

/// The reference of case `c`'s coefficients (q_inf of its Mach number, its reference area and
/// length) at incidence `alpha_deg` (the 2D wind axes).
LoadReference load_reference(const Case& c, double alpha_deg);

/// Coefficients of one force-moment pair: 3D {CA, CN, CY, Cl, Cm, Cn}; 2D {CN, CA, Cm, CL, CD}
/// (the column order of forces.csv, DESIGN.md).
std::vector<double> load_coefficients(int dimension, const ForceMoment& loads,
                                      const LoadReference& reference);
/// The matching column names.
std::vector<std::string> load_coefficient_names(int dimension);

} // namespace cartwheel
