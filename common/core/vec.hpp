#pragma once
/// \file
/// Small fixed-size vectors used everywhere (Eigen).
///
/// Frame convention of cartwheel (3D): x along the body axis from the nose toward the base
/// (downstream at zero incidence), z up in the plane of the angle of attack, y completing a
/// right-handed frame (starboard). 2D cases use (x, y) with y up. Lengths are in the case's
/// geometry units (the reference length D for the rolling missile).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cartwheel {

template <int Dim> using Vec = Eigen::Matrix<double, Dim, 1>;
using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

} // namespace cartwheel
