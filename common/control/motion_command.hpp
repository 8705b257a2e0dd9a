#pragma once
// What the robot is asked to do (docs/motions.md): a user's live command or an entry of a
// scenario's timeline. Travels as motion_command_t (common/messages).

#include <array>
#include <optional>
#include <string>

#include "common/control/name_table.hpp"

namespace concord::control {

/// The gaits concord has (coordinator/gait.hpp: ContactScheduler): every foot down (stand), the
/// four-foot gaits, and on the hind feet alone, the front feet held up, two_foot_stand and
/// two_foot_walk.
enum class Gait { kStand, kTrot, kPace, kCrawl, kBound, kTwoFootStand, kTwoFootWalk };
/// The gaits' names: a config's gait.type, a scenario's gait.type and commands[i].gait,
/// motion_command_t.gait.
inline constexpr NameTable<Gait, 7> kGaitNames{"gait",
                                               {{{Gait::kStand, "stand"},
                                                 {Gait::kTrot, "trot"},
                                                 {Gait::kPace, "pace"},
                                                 {Gait::kCrawl, "crawl"},
                                                 {Gait::kBound, "bound"},
                                                 {Gait::kTwoFootStand, "two_foot_stand"},
                                                 {Gait::kTwoFootWalk, "two_foot_walk"}}}};
inline const char* to_string(Gait g) { return kGaitNames.name(g); }
/// Whether the gait stands on the hind feet alone, the front ones held up.
constexpr bool on_two_feet(Gait g) { return g == Gait::kTwoFootStand || g == Gait::kTwoFootWalk; }

/// The paths an end effector may follow from a command's start (MotionCommand); none: it holds
/// its target.
enum class EndEffectorTrajectory { kCircle, kTriangularSpiral };
/// Their names: a scenario's commands[i].end_effector.trajectory,
/// motion_command_t.end_effector_trajectory (where "" holds the target).
inline constexpr NameTable<EndEffectorTrajectory, 2> kEndEffectorTrajectoryNames{
    "end-effector trajectory",
    {{{EndEffectorTrajectory::kCircle, "circle"},
      {EndEffectorTrajectory::kTriangularSpiral, "triangular_spiral"}}}};
inline const char* to_string(EndEffectorTrajectory e) {
  return kEndEffectorTrajectoryNames.name(e);
}

struct MotionCommand {
  double forward = 0;        ///< m/s, heading frame
  double lateral = 0;        ///< m/s, heading frame (left positive)
  double yaw_rate = 0;       ///< rad/s
  double trunk_height = 0;   ///< m above the floor; 0 = the robot config's gait.base_height
  double roll = 0;           ///< rad, trunk roll offset
  double pitch = 0;          ///< rad, trunk pitch offset
  bool stop = false;         ///< come to a stand (velocities zero)
  std::optional<Gait> gait;  ///< switch to this gait; none = keep the one in use
  /// The end effector's target (m, trunk frame; all zero = the robot config's
  /// robot.end_effector.target) and the path it follows from the command's start: none holds the
  /// target, kCircle goes round it in the trunk's y-z plane (radius, frequency), its radius
  /// growing from 0 over the first second; kTriangularSpiral
  /// (common/control/triangular_spiral.hpp, world frame, radius and frequency unused) moves from
  /// the target to the spiral's start over 1 s, anchors the spiral there at the trunk's position,
  /// follows it for 12 s and comes back to the target over 1 s.
  std::array<double, 3> end_effector{0, 0, 0};
  std::optional<EndEffectorTrajectory> end_effector_trajectory;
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

/// A timeline entry: the command from time t (s, simulated) on.
struct TimedCommand {
  double t = 0;
  MotionCommand command;
};

}  // namespace concord::control
