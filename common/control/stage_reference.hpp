#pragma once
// What a subsystem tracks at one stage of the horizon: made by the coordinator's gait and
// references, carried by the iterate, consumed by the solver's OCP.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace concord::control {

/// The frame an end-effector target is given in (admm_iterate_t.EE_FRAME_*).
enum class EndEffectorFrame : std::int8_t {
  kTrunk = 0,  ///< R_base^T (p_ee - p_base) tracks the target: it moves with the trunk
  kWorld = 1,  ///< p_ee (world) tracks the target
};

/// The reference of stage k (k = 0..N; contact and forces for k < N).
struct StageReference {
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  ///< m, world
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();   ///< m/s, base frame
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s, base frame
  std::vector<bool> contact;  ///< per robot foot (config.robot.feet)
  /// Per robot foot (empty: none): held up by the gait (the two-foot gaits' front feet). Such a
  /// foot has no swing-foot target; the joint posture holds its leg to the trunk.
  std::vector<bool> held_up;
  bool held_up_at(std::size_t foot) const { return foot < held_up.size() && held_up[foot]; }
  std::vector<Eigen::Vector3d> foot_position;  ///< m, world; the swing-foot target
  double nominal_force = 0;  ///< N, m g / (number of stance feet of the whole robot)
  Eigen::Vector3d end_effector_position = Eigen::Vector3d::Zero();  ///< m, an arm's target
  EndEffectorFrame end_effector_frame = EndEffectorFrame::kTrunk;   ///< of end_effector_position
};

}  // namespace concord::control
