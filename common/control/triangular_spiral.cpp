#include "common/control/triangular_spiral.hpp"

#include <algorithm>
#include <cmath>

namespace concord::control::triangular_spiral {

Eigen::Vector2d triangle_point(double f) {
  static const double kHalfRoot3 = std::sqrt(3.0) / 2;
  const Eigen::Vector2d vertex[3] = {{0.0, 1.0}, {kHalfRoot3, -0.5}, {-kHalfRoot3, -0.5}};
  f -= std::floor(f);  // [0, 1)
  // The three edges are equally long: edge i holds the fractions [i/3, (i + 1)/3).
  const double s = 3 * f;
  const int edge = std::min(2, static_cast<int>(s));
  const double along = s - edge;
  return vertex[edge] + along * (vertex[(edge + 1) % 3] - vertex[edge]);
}

double radius(double tau) {
  return kRadiusStart + kRadiusGrowth * std::clamp(tau, 0.0, kDuration) / kDuration;
}

Eigen::Vector3d centre(const Eigen::Vector3d& trunk_origin_at_start) {
  return trunk_origin_at_start +
         Eigen::Vector3d(kCentreOffset[0], kCentreOffset[1], kCentreOffset[2]);
}

Eigen::Vector3d position(const Eigen::Vector3d& centre, double tau) {
  tau = std::clamp(tau, 0.0, kDuration);
  const Eigen::Vector2d yz = triangle_point(std::fmod(tau, kLap) / kLap);
  return centre + radius(tau) * Eigen::Vector3d(0, yz[0], yz[1]);
}

}  // namespace concord::control::triangular_spiral
