#pragma once
// The fall rule (docs/conventions.md), written once: the simulator's counter, the in-process loops
// and the log summary all ask this.

#include <Eigen/Core>

namespace concord::control {

/// Trunk below min_height, or roll or pitch beyond max_tilt.
struct FallRule {
  double min_height = 0.20;  ///< m
  double max_tilt = 45.0;    ///< degrees
};

/// Roll and pitch (ZYX Euler angles, rad) of a unit quaternion (w, x, y, z).
void roll_pitch(double w, double x, double y, double z, double& roll, double& pitch);

/// Whether a trunk at height z (m, world) with orientation (w, x, y, z) has fallen.
bool fallen(double height, const double* quaternion_wxyz, const FallRule& rule = {});

/// Whether the configuration q = [p (3), quaternion (w, x, y, z), joints] has fallen.
bool fallen(const Eigen::VectorXd& q, const FallRule& rule = {});

}  // namespace concord::control
