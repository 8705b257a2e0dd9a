#pragma once
// What the simulator tests share: the robot of config/aliengo.yaml, a plant of it, and the
// standing command (q_des = the keyframe's joints, tau_ff 0).

#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/rbd/model.hpp"
#include "simulator/mujoco_plant.hpp"

namespace concord::test {

struct Robot {
  config::Config config;
  std::vector<std::string> joints;  ///< the controller's order
};

inline const Robot& robot() {
  static const Robot r = [] {
    Robot x;
    x.config = config::load(CONCORD_CONFIG_DIR "/aliengo.yaml");
    x.joints = rbd::build_model(x.config.robot.urdf).joint_names();
    return x;
  }();
  return r;
}

/// Trunk height of the scene's keyframe "stand" (m).
inline constexpr double kStandHeight = 0.3758;

/// The standing joint angles (config robot.nominal_joints, also the keyframe's), robot order.
inline Eigen::VectorXd stand_joints() {
  const Robot& r = robot();
  Eigen::VectorXd q(static_cast<Eigen::Index>(r.joints.size()));
  for (std::size_t i = 0; i < r.joints.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = r.config.robot.nominal_joints.at(r.joints[i]);
  return q;
}

/// Gains that hold the stand posture without feed-forward (kp 20, the MPC's, does not: the trunk
/// sinks to 0.20 m in 0.5 s; see MujocoPlant::set_hold_gains).
inline constexpr double kHoldKp = 200, kHoldKd = 5;

/// The standing command in the plant's struct.
inline simulator::JointCommand stand_command(int n, double kp = kHoldKp, double kd = kHoldKd) {
  simulator::JointCommand c;
  c.tau_ff.setZero(n);
  c.q_des = stand_joints();
  c.v_des.setZero(n);
  c.kp.setConstant(n, kp);
  c.kd.setConstant(n, kd);
  return c;
}

}  // namespace concord::test
