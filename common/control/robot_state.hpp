#pragma once
// The robot's measured state and the joint command, in the controller's conventions
// (docs/conventions.md): the plant produces and consumes these, the coordinator reads and writes
// them, and common/messages translates them to and from their LCM messages.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace concord::control {

/// What the simulator applies (robot_state_t.mode).
enum class PlantMode {
  kHold,      ///< the keyframe posture (PD hold), before the first command and after a reset
  kCommand,   ///< the last joint command
  kDamping,   ///< a damping command: tau = -kd v
  kSafeStop,  ///< the safe stop: lowering itself onto its belly, then resting (docs/faults.md)
};

/// Which of the robot's geoms other than the feet touch the floor (robot_state_t.floor_contact).
enum class FloorContact {
  kFeetOnly,  ///< nothing but the feet
  kTrunk,     ///< the trunk (and the feet): resting after a safe stop
  kLinks,     ///< another link: a fall
};

/// The whole robot's state at one instant.
struct RobotState {
  double time = 0;      ///< s, simulated
  Eigen::VectorXd q;    ///< [p (m, world), quaternion (w, x, y, z), joints (rad)]
  Eigen::VectorXd v;    ///< [base linear (m/s), base angular (rad/s), both base frame, joints]
  Eigen::VectorXd tau;  ///< N m, the joint torques applied in the last step
  std::vector<bool> contact;  ///< per foot (config order): its sphere touches the floor
  int command_age = -1;       ///< ticks since the tick of the command in force (-1: none)
  PlantMode mode = PlantMode::kHold;
  FloorContact floor_contact = FloorContact::kFeetOnly;
  std::vector<std::string> floor_contacts;  ///< names of the geoms other than the feet on the floor
};

/// What the robot applies until the next command: tau = tau_ff + kp (q_des - q) + kd (v_des - v)
/// per joint; with damping, tau = -kd v; with safe_stop, the simulator's safe stop (the rest is
/// not used).
struct JointCommand {
  Eigen::VectorXd tau_ff, q_des, v_des, kp, kd;
  bool damping = false;
  bool safe_stop = false;
};

}  // namespace concord::control
