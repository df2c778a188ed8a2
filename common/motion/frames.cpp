#include "common/motion/frames.hpp"

#include <cmath>

namespace cartwheel {

Mat3 rotation_about(const Vec3& axis, double angle_rad) {
    return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

double wrap_degrees(double angle_deg) {
    double r = std::fmod(angle_deg, 360.0);
    if (r < 0.0) r += 360.0;
    // fmod of a tiny negative number plus 360 can round to 360 itself.
    if (r >= 360.0) r -= 360.0;
    return r;
}

} // namespace cartwheel
