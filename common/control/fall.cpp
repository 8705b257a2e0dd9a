#include "common/control/fall.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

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

double sideways_tilt(double w, double x, double y, double z) {
  const double n2 = w * w + x * x + y * y + z * z;
  const double r21 = n2 > 0 ? 2.0 * (y * z + w * x) / n2 : 0.0;  // R(2,1): the y axis's height
  return std::asin(std::clamp(r21, -1.0, 1.0));
}

bool fallen(double height, const double* quaternion_wxyz, const FallRule& rule) {
  double roll = 0, pitch = 0;
  const double* q = quaternion_wxyz;
  roll_pitch(q[0], q[1], q[2], q[3], roll, pitch);
  constexpr double kRad = M_PI / 180.0;
  return height < rule.min_height ||
         std::abs(sideways_tilt(q[0], q[1], q[2], q[3])) > rule.max_roll * kRad ||
         std::abs(pitch) > rule.max_pitch * kRad;
}

void check_fall_rule(const FallRule& rule) {
  auto angle = [](double a) { return a > 0 && a <= 90; };
  if (!std::isfinite(rule.min_height) || !angle(rule.max_roll) || !angle(rule.max_pitch)) {
    throw std::invalid_argument("fall rule '" + to_string(rule) +
                                "': min_height must be finite, max_roll and max_pitch in (0, 90] "
                                "degrees");
  }
}

FallRule parse_fall_rule(const std::string& text) {
  FallRule rule;
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  std::string rest;
  if (!(in >> rule.min_height >> c1 >> rule.max_roll >> c2 >> rule.max_pitch) || c1 != ',' ||
      c2 != ',' || (in >> rest)) {
    throw std::invalid_argument("fall rule '" + text +
                                "': expected MIN_HEIGHT,MAX_ROLL,MAX_PITCH (m, deg, deg)");
  }
  check_fall_rule(rule);
  return rule;
}

std::string fall_rule_help() {
  return "a fall: trunk below H m, roll beyond ROLL or pitch beyond PITCH degrees, or\n"
         "a link on the floor (default " +
         to_string(FallRule{}) +
         ", docs/conventions.md's; a scenario's own:\n"
         "concord_coordinator --scenario S --print-scenario, fall_rule)";
}

std::string to_string(const FallRule& rule) {
  char text[96];
  std::snprintf(text, sizeof text, "%g,%g,%g", rule.min_height, rule.max_roll, rule.max_pitch);
  return text;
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
  at_rest.max_roll = at_rest.max_pitch = rule.rest_tilt;
  return floor == FloorContact::kLinks || fallen(height, quaternion_wxyz, at_rest);
}

bool fallen(const RobotState& s, const FallRule& rule) {
  return fallen(s.q[2], s.q.data() + 3, s.mode, s.floor_contact, rule);
}

}  // namespace concord::control
