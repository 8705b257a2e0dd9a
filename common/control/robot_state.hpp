#pragma once
// The robot's measured state and the joint command, in the controller's conventions
// (docs/conventions.md): the plant produces and consumes these, the coordinator reads and writes
// them, and common/messages translates them to and from their LCM messages.

#include <Eigen/Core>
#include <vector>

namespace concord::control {

/// The whole robot's state at one instant.
struct RobotState {
  double time = 0;      ///< s, simulated
  Eigen::VectorXd q;    ///< [p (m, world), quaternion (w, x, y, z), joints (rad)]
  Eigen::VectorXd v;    ///< [base linear (m/s), base angular (rad/s), both base frame, joints]
  Eigen::VectorXd tau;  ///< N m, the joint torques applied in the last step
  std::vector<bool> contact;  ///< per foot (config order): its sphere touches the floor
};

/// What the robot applies until the next command: tau = tau_ff + kp (q_des - q) + kd (v_des - v)
/// per joint, or, with damping, tau = -kd v.
struct JointCommand {
  Eigen::VectorXd tau_ff, q_des, v_des, kp, kd;
  bool damping = false;
};

}  // namespace concord::control
