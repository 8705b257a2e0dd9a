#pragma once
// The fall rule (docs/conventions.md), written once: the simulator's counter, the in-process loops
// and the log summary all ask this.

#include <Eigen/Core>

#include "common/control/robot_state.hpp"

namespace concord::control {

/// Trunk below min_height, or roll or pitch beyond max_tilt, or a link other than the feet on the
/// floor. The safe stop ends with the trunk on the floor on purpose: there, a fall is roll or
/// pitch beyond rest_tilt or a link other than the feet and the trunk on the floor.
struct FallRule {
  double min_height = 0.20;  ///< m
  double max_tilt = 45.0;    ///< degrees
  double rest_tilt = 20.0;   ///< degrees, in the safe stop (DESIGN.md section 9)
};

/// Roll and pitch (ZYX Euler angles, rad) of a unit quaternion (w, x, y, z).
void roll_pitch(double w, double x, double y, double z, double& roll, double& pitch);

/// Whether a trunk at height z (m, world) with orientation (w, x, y, z) has fallen.
bool fallen(double height, const double* quaternion_wxyz, const FallRule& rule = {});

/// Whether the configuration q = [p (3), quaternion (w, x, y, z), joints] has fallen.
bool fallen(const Eigen::VectorXd& q, const FallRule& rule = {});

/// The whole rule: height, tilt, the simulator's mode and what touches the floor.
bool fallen(double height, const double* quaternion_wxyz, PlantMode mode, FloorContact floor,
            const FallRule& rule = {});
bool fallen(const RobotState& state, const FallRule& rule = {});

}  // namespace concord::control
