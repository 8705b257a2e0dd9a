#pragma once

/// @file
/// The two-foot walk of a run (docs/motions.md, the paper's Fig. 1 top), scored from its log
/// by its definitions: a foot's height is its sphere's lowest point (the foot frame's
/// height, from forward kinematics of the robot config's model, minus robot.foot_radius);
/// contact is ROBOT_STATE's flag; the two-foot window is the longest interval in which both
/// front feet are out of contact and higher than 0.10 m; a step of a hind foot in the window is
/// at least 50 ms out of contact, lifted at least 2 cm, landing at least 3 cm ahead (world x) of
/// where it took off. Scored when the run commanded a two-foot gait (MOTION_COMMAND_ACTIVE).

#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "analysis/log_reader.hpp"
#include "common/rbd/spatial.hpp"

namespace concord::analysis {

/// The numbers of docs/motions.md#the-two-foot-walk.
inline constexpr double kTwoFootFrontHeight = 0.10;     ///< m, a front foot "up"
inline constexpr double kTwoFootMinWindow = 5.0;        ///< s
inline constexpr double kTwoFootMinForward = 0.4;       ///< m, trunk origin, world x
inline constexpr int kTwoFootMinSteps = 3;              ///< per hind foot, in the window
inline constexpr double kStepMinFlight = 0.05;          ///< s out of contact
inline constexpr double kStepMinLift = 0.02;            ///< m
inline constexpr double kStepMinAdvance = 0.03;         ///< m, landing ahead of the take-off
inline constexpr double kTwoFootFinalWindow = 0.5;      ///< s at the end of the run
inline constexpr double kTwoFootFinalHeight = 0.3748;   ///< m, trunk
inline constexpr double kTwoFootFinalTolerance = 0.03;  ///< m
inline constexpr double kTwoFootMaxRoll = 45.0;         ///< degrees: beyond, a fall

/// The configuration [p, unit quaternion, joints] of a logged robot state for a model of
/// num_joints joints (q resized); false when its joints are not num_joints or a value is not
/// finite (the quaternion is normalized here: the log keeps what the simulator sent).
bool state_configuration(const concord::robot_state_t& s, int num_joints, concord::rbd::VectorX& q);

/// Forward kinematics of the feet of a robot config's model.
class FeetKinematics {
 public:
  /// Without a config (path empty) enabled() is false. Throws what config::load and
  /// rbd::build_model throw for a bad config.
  explicit FeetKinematics(const std::string& config_path);
  ~FeetKinematics();
  bool enabled() const;
  /// The config's feet in their order (front feet: names starting with F).
  const std::vector<std::string>& names() const;
  /// m: each foot's lowest point (frame height minus the foot radius) and world x; false when
  /// the state's joints are not the model's or its values are not finite.
  bool heights(const concord::robot_state_t& s, std::vector<double>& z, std::vector<double>& x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct TwoFootScore {
  bool commanded = false;  ///< a two-foot gait in the run's commands
  std::size_t states = 0;  ///< valid robot states of the run
  double window_start = std::nan(""), window_end = std::nan("");  ///< s, sim time
  double window = 0;                                              ///< s
  bool only_hind_feet = false;    ///< in the window nothing but the hind feet touched the floor
  double forward = std::nan("");  ///< m, trunk origin, world x, over the window
  std::vector<std::string> hind_feet;
  std::vector<int> steps;            ///< per hind foot, in the window
  std::vector<double> step_advance;  ///< m, the mean landing advance of each foot's steps
  bool feet_only = true;             ///< nothing but the feet touched the floor at any time
  double max_roll_deg = 0;        ///< the largest sideways tilt (control::sideways_tilt), degrees
  bool four_feet_at_end = false;  ///< every foot in contact over the last 0.5 s
  double final_height_error = std::nan("");  ///< m, largest |z - 0.3748| over the last 0.5 s
  bool pass = false;
};

TwoFootScore score_two_foot_walk(const RunLog& run, FeetKinematics& feet);

/// report.txt's lines (none when no two-foot gait was commanded).
void write_two_foot_text(std::ostream& out, const TwoFootScore& s);

/// The score's keys ("two_foot_*"), one `  "key": value` line each, for a flat JSON object
/// (add_to_json_file of end_effector_spiral.hpp replaces earlier ones).
std::vector<std::string> two_foot_json_lines(const TwoFootScore& s);

}  // namespace concord::analysis
