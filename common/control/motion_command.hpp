#pragma once
// What the robot is asked to do (DESIGN.md section 8): a user's live command or an entry of a
// scenario's timeline. Travels as motion_command_t (common/messages).

#include <string>

namespace concord::control {

struct MotionCommand {
  double forward = 0;          ///< m/s, heading frame
  double lateral = 0;          ///< m/s, heading frame (left positive)
  double yaw_rate = 0;         ///< rad/s
  double trunk_height = 0;     ///< m above the floor; 0 = the robot config's gait.base_height
  double roll = 0;             ///< rad, trunk roll offset
  double pitch = 0;            ///< rad, trunk pitch offset
  bool stop = false;           ///< come to a stand (velocities zero)
  std::string gait;            ///< switch to this gait (is_gait); "" = keep the one in use
  double deadman_timeout = 0;  ///< s: a live stream silent this long brings a stand; 0 = none
  std::string source;          ///< "scenario", "teleop", ...

  /// The same request (source and dead-man timeout aside).
  bool same_request(const MotionCommand& o) const {
    return forward == o.forward && lateral == o.lateral && yaw_rate == o.yaw_rate &&
           trunk_height == o.trunk_height && roll == o.roll && pitch == o.pitch && stop == o.stop &&
           gait == o.gait;
  }
};

/// Whether concord has this gait: stand, trot, pace, crawl (one foot at a time), bound.
inline bool is_gait(const std::string& type) {
  return type == "stand" || type == "trot" || type == "pace" || type == "crawl" || type == "bound";
}

/// A timeline entry: the command from time t (s, simulated) on.
struct TimedCommand {
  double t = 0;
  MotionCommand command;
};

}  // namespace concord::control
