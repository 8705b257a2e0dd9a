#pragma once
// The robot, subsystem, OCP and gait configuration read from one YAML file (config/*.yaml).
// Every error names the file, the field and the value; nothing is solved with a bad config. A key
// the reader does not know is an error too (naming the file that writes it, the key's path and
// the known keys): a typo never falls back to a default silently.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "common/control/motion_command.hpp"
#include "common/control/name_table.hpp"

namespace concord::config {

struct HorizonSegment {
  int count = 0;    ///< number of stages
  double dt = 0.0;  ///< s, duration of each
};

/// The stages a cost term acts on: all, the running ones (k < N) or the terminal one (k = N).
enum class CostStages { kAll, kRunning, kTerminal };
/// Their names (`ocp.costs[i].stages`).
inline constexpr control::NameTable<CostStages, 3> kCostStagesNames{
    "cost stages",
    {{{CostStages::kAll, "all"},
      {CostStages::kRunning, "running"},
      {CostStages::kTerminal, "terminal"}}}};
inline const char* to_string(CostStages s) { return kCostStagesNames.name(s); }

/// One entry of `ocp.costs`: a cost term of solver/cost_terms.hpp by name, its weight (one value,
/// or one per component of the term's period, e.g. [x, y, z]) and the stages it acts on.
struct CostTermConfig {
  std::string term;            ///< e.g. base_position, swing_foot (docs/ocp.md lists them)
  std::vector<double> weight;  ///< multiplied by each stage's dt
  CostStages stages = CostStages::kAll;
  std::string where;  ///< "ocp.costs[i]", for errors
};

struct OcpConfig {
  std::vector<double> stage_dt;  ///< s, one per stage (expanded from the horizon segments)
  double friction_mu = 0.5;
  double max_normal_force = 400;  ///< N
  std::vector<CostTermConfig> costs;
  /// The path constraints, by name (solver/constraint_terms.hpp), in row order within a stage.
  std::vector<std::string> constraints{"friction_cone", "no_slip"};
  double terminal_factor = 1;  ///< terminal stage weight = factor x the last stage's dt
  /// A swing foot's height must reach this share of its reference's lift above the floor (a row
  /// per foot and stage, solver/ocp.hpp); 0: no such rows, the swing height is a cost alone.
  double swing_clearance = 0;
  /// m: a foot touching down (its first stance stage after a swing) must be at most this far
  /// above the floor at the stage's end (the same rows); 0: no bound. A stance is a no-slip
  /// constraint, not a height: without it the MPC may plan a contact in the air and push on it.
  double touchdown_height = 0;
  /// The joint-posture cost's target: false, robot.nominal_joints; true, for a leg in stance at
  /// stage 0 the joints that put its foot where it is under the trunk's reference pose (inverse
  /// kinematics), so that the cost does not pull a commanded stance back toward the nominal one.
  bool posture_follows_stance = false;
};

struct SubsystemConfig {
  std::string name;
  std::vector<std::string> joints;  ///< movable joints, in the robot's order
  std::vector<std::string> feet;    ///< foot frames
  double base_share = 1.0;          ///< share of the trunk's spatial inertia and base costs
};

struct GaitConfig {
  control::Gait type = control::Gait::kTrot;  ///< control::kGaitNames
  double frequency = 1.4;                     ///< Hz
  double duty = 0.65;                         ///< stance fraction
  double step_height = 0.08;                  ///< m
  double base_height = 0.375;                 ///< m
  double raibert_gain = 0.03;                 ///< s
};

struct RobotConfig {
  std::string urdf;  ///< absolute or relative to the working directory (resolved from the file)
  std::string mjcf;
  std::vector<std::string> feet;
  double foot_radius = 0.0265;
  std::map<std::string, double> nominal_joints;
  std::string end_effector_frame;                      ///< empty: no end-effector task
  std::array<double, 3> end_effector_target{0, 0, 0};  ///< m, in the trunk frame
};

/// The joint PD law the robot applies on top of the feed-forward torque.
struct ControlConfig {
  double kp = 20;  ///< N m/rad
  double kd = 3;   ///< N m s/rad
};

/// The simulator's safe stop (optional section `safe_stop:`; docs/faults.md): PD to the standing
/// posture, then a smooth lowering to the rest posture, held.
struct SafeStopConfig {
  std::map<std::string, double> rest_joints;  ///< rad; joints not listed keep their standing angle
  double stand_time = 0.3;                    ///< s
  double lower_time = 1.5;                    ///< s
  double kp = 100;                            ///< N m/rad
  double kd = 5;                              ///< N m s/rad
};

struct Config {
  std::string source;  ///< the file read
  RobotConfig robot;
  std::vector<SubsystemConfig> subsystems;
  OcpConfig ocp;
  GaitConfig gait;
  ControlConfig control;  ///< optional section `control:`; defaults: docs/conventions.md#defaults
  SafeStopConfig safe_stop;

  /// The subsystem of this name; throws std::runtime_error listing the known ones.
  const SubsystemConfig& subsystem(const std::string& name) const;
};

/// Reads and checks a configuration file. Throws std::runtime_error naming file, field and value.
Config load(const std::string& path);

/// Checks a subsystem against the robot's joint list (unknown joint, unknown foot); throws naming
/// it.
void check_subsystem(const Config& config, const SubsystemConfig& sub,
                     const std::vector<std::string>& robot_joints);

}  // namespace concord::config
