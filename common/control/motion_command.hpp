#pragma once
// What the robot is asked to do (docs/motions.md): a user's live command or an entry of a
// scenario's timeline. Travels as motion_command_t (common/messages).

#include <array>
#include <string>

namespace concord::control {

struct MotionCommand {
  double forward = 0;       ///< m/s, heading frame
  double lateral = 0;       ///< m/s, heading frame (left positive)
  double yaw_rate = 0;      ///< rad/s
  double trunk_height = 0;  ///< m above the floor; 0 = the robot config's gait.base_height
  double roll = 0;          ///< rad, trunk roll offset
  double pitch = 0;         ///< rad, trunk pitch offset
  bool stop = false;        ///< come to a stand (velocities zero)
  std::string gait;         ///< switch to this gait (is_gait); "" = keep the one in use
  /// The end effector's target (m, trunk frame; all zero = the robot config's
  /// robot.end_effector.target) and the path it follows from the command's start: "" holds the
  /// target, "circle" goes round it in the trunk's y-z plane (radius, frequency), its radius
  /// growing from 0 over the first second; "triangular_spiral"
  /// (common/control/triangular_spiral.hpp, world frame, radius and frequency unused) moves from
  /// the target to the spiral's start over 1 s, anchors the spiral there at the trunk's position,
  /// follows it for 12 s and comes back to the target over 1 s.
  std::array<double, 3> end_effector{0, 0, 0};
  std::string end_effector_trajectory;
  double end_effector_radius = 0;     ///< m
  double end_effector_frequency = 0;  ///< Hz
  double deadman_timeout = 0;  ///< s: a live stream silent this long brings a stand; 0 = none
  std::string source;          ///< "scenario", "teleop", ...

  /// The same end-effector request (target and trajectory).
  bool same_end_effector(const MotionCommand& o) const {
    return end_effector == o.end_effector && end_effector_trajectory == o.end_effector_trajectory &&
           end_effector_radius == o.end_effector_radius &&
           end_effector_frequency == o.end_effector_frequency;
  }
  /// The same request (source and dead-man timeout aside).
  bool same_request(const MotionCommand& o) const {
    return forward == o.forward && lateral == o.lateral && yaw_rate == o.yaw_rate &&
           trunk_height == o.trunk_height && roll == o.roll && pitch == o.pitch && stop == o.stop &&
           gait == o.gait && same_end_effector(o);
  }
};

/// Whether concord has this gait: stand, trot, pace, crawl (one foot at a time), bound, and on
/// the hind feet alone two_foot_stand and two_foot_walk (the front feet up).
inline bool is_gait(const std::string& type) {
  return type == "stand" || type == "trot" || type == "pace" || type == "crawl" ||
         type == "bound" || type == "two_foot_stand" || type == "two_foot_walk";
}

/// Whether concord has this end-effector trajectory ("" = hold the target).
inline bool is_end_effector_trajectory(const std::string& name) {
  return name.empty() || name == "circle" || name == "triangular_spiral";
}

/// A timeline entry: the command from time t (s, simulated) on.
struct TimedCommand {
  double t = 0;
  MotionCommand command;
};

}  // namespace concord::control
