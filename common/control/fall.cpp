#include "common/control/fall.hpp"

#include <algorithm>
#include <cmath>

namespace concord::control {

void roll_pitch(double w, double x, double y, double z, double& roll, double& pitch) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (n > 0) {
    w /= n;
    x /= n;
    y /= n;
    z /= n;
  }
  // R(2,1), R(2,2) and R(2,0) of the rotation matrix.
  roll = std::atan2(2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y));
  pitch = std::asin(std::clamp(-2.0 * (x * z - w * y), -1.0, 1.0));
}

bool fallen(double height, const double* quaternion_wxyz, const FallRule& rule) {
  double roll = 0, pitch = 0;
  const double* q = quaternion_wxyz;
  roll_pitch(q[0], q[1], q[2], q[3], roll, pitch);
  const double limit = rule.max_tilt * M_PI / 180.0;
  return height < rule.min_height || std::abs(roll) > limit || std::abs(pitch) > limit;
}

bool fallen(const Eigen::VectorXd& q, const FallRule& rule) {
  return fallen(q[2], q.data() + 3, rule);
}

bool fallen(double height, const double* quaternion_wxyz, PlantMode mode, FloorContact floor,
            const FallRule& rule) {
  if (mode != PlantMode::kSafeStop) {
    return floor != FloorContact::kFeetOnly || fallen(height, quaternion_wxyz, rule);
  }
  FallRule at_rest = rule;
  at_rest.min_height = -1.0;
  at_rest.max_tilt = rule.rest_tilt;
  return floor == FloorContact::kLinks || fallen(height, quaternion_wxyz, at_rest);
}

bool fallen(const RobotState& s, const FallRule& rule) {
  return fallen(s.q[2], s.q.data() + 3, s.mode, s.floor_contact, rule);
}

}  // namespace concord::control
