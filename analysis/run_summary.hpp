#pragma once

/// @file
/// The figures a user checks after a run, computed from a RunLog (log_reader.hpp): what was logged,
/// how far the robot walked, whether it fell, how long ticks and solves took, how ADMM went.
/// Printed by concord_log_summary as text or as one flat JSON object. Falls are
/// concord::control::fallen (common/control/fall.hpp), the rule the simulator counts by.

#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "analysis/log_reader.hpp"
#include "analysis/statistics.hpp"
#include "common/control/fall.hpp"

namespace concord::analysis {

/// One solver's answers (SUBSYSTEM_SOLUTION_<SUBSYSTEM>).
struct SolverSummary {
  std::string subsystem;  ///< as in the channel's suffix, e.g. "WHOLE"
  Stats solve_time;       ///< s, per answer (one Ipopt call)
  Stats ipopt_iterations;
  std::uint64_t unusable = 0;  ///< answers flagged not usable
};

/// The end-of-horizon base position disagreement of one MPC tick (the paper's Fig. 3 right): the
/// largest pairwise distance between the subsystems' last-stage base positions
/// (SolveRecord::end_position) in their answers to the last ADMM iteration of the tick.
struct HorizonDisagreement {
  std::int64_t tick = 0;
  std::int32_t iteration = 0;  ///< the tick's last ADMM iteration (0-based)
  int answers = 0;             ///< usable answers to it with a finite end position
  double value = 0;            ///< m; NaN with fewer than 2 such answers
};

/// Per tick with a solver answer, ascending. The last ADMM iteration of a tick is
/// ADMM_STATUS.iteration - 1 (its last status of the tick), or without a status the highest
/// iteration answered; each subsystem counts with its last logged answer to that iteration, if
/// usable. Empty with fewer than 2 solver channels.
std::vector<HorizonDisagreement> horizon_disagreement(const RunLog& run);

/// Everything concord_log_summary reports. Sim times come from the robot states; wall times from
/// the logger's timestamps.
/// s after a command takes effect before its tracking is scored (docs/motions.md#pass-conditions).
inline constexpr double kTrackingDelay = 2.0;
/// s at the end of a pose hold over which it is scored, and the shortest hold that is scored.
inline constexpr double kHoldScore = 1.0;
inline constexpr double kHoldMinimum = 2.0;
/// Push recovery: the averaging window (one trot cycle at 1.4 Hz) and the settled bound (m/s).
inline constexpr double kPushCycle = 1.0 / 1.4;
inline constexpr double kPushSettled = 0.05;

struct RunSummary {
  std::string path;
  LogRunId run_id;      ///< the run summarized (RunLog::run_id): other runs' messages are left out
  double duration = 0;  ///< s, logger time from the first to the last event
  std::uint64_t events = 0;
  std::uint64_t undecodable = 0;   ///< concord events that did not decode
  std::uint64_t unread_bytes = 0;  ///< bytes after the last whole event (LogIndex::unread_bytes)
  std::vector<std::pair<std::string, ChannelStats>> channels;

  // Ticks.
  std::uint64_t robot_states = 0;
  std::uint64_t invalid_robot_states =
      0;  ///< failed lcmutil::find_error (left out of what follows)
  std::uint64_t joint_commands = 0;
  std::uint64_t damping_commands = 0;  ///< commands in MODE_DAMPING
  std::uint64_t ticks = 0;             ///< distinct ticks of the robot states
  std::uint64_t ticks_missed = 0;      ///< of those, ticks no joint command answered
  /// Of the ticks from the first command to the safe stop, the share whose command reached the
  /// simulator within its period (robot_state_t.command_age of the next state is 1: the
  /// simulator's view, whatever the logger lost); 0 when states came and no command ever did, 1
  /// without states. The launch's exit status 3 below 0.9.
  double commanded_fraction = 1;
  double sim_time_start = 0, sim_time_end = 0;  ///< s, first and last robot state
  double control_rate = 0;                      ///< Hz of the robot states in simulated time

  // Walking (first -> last valid robot state).
  double displacement_x = 0, displacement_y = 0;  ///< m, world
  double distance = 0;                            ///< m, |(dx, dy)|
  double forward_distance = 0;                    ///< m, (dx, dy) along the first state's heading
  double mean_forward_speed = 0;                  ///< m/s, forward_distance over the sim time span

  // Falls.
  std::uint64_t falls = 0;       ///< times the robot went from upright to fallen
  double first_fall_time = -1;   ///< s, sim time of the first fall, -1 if none
  double min_height = 0;         ///< m, lowest trunk height
  double max_abs_roll = 0;       ///< degrees
  double max_abs_pitch = 0;      ///< degrees
  double final_joint_speed = 0;  ///< rad/s, mean |v_joint| over the last 0.5 s of sim time

  // The safe stop (robot_state_t.mode), and how the robot ended.
  bool safe_stop = false;
  double safe_stop_time = -1;  ///< s, sim time of the first state in the safe stop
  double final_height = 0, final_roll = 0, final_pitch = 0;  ///< m, degrees (the last state)
  std::string final_floor_contacts;  ///< the last state's geoms on the floor besides the feet
  /// The safe stop's end state (docs/faults.md): in it, roll and pitch within 20 degrees,
  /// only the trunk besides the feet on the floor.
  bool at_rest = false;

  /// Messages the logger did not record, from the gaps in each publisher's sequence numbers
  /// (ROBOT_STATE, JOINT_COMMAND, ADMM_STATUS, MPC_TIMING): channel and count, where any.
  std::vector<std::pair<std::string, std::uint64_t>> logger_lost;
  /// Logged messages left out as the receivers would drop them (RunLog::dropped), per stream.
  std::map<std::string, std::uint64_t> log_dropped;
  /// Logged messages of another run (RunLog::foreign), per stream: left out too.
  std::map<std::string, std::uint64_t> log_foreign;

  // Health (HEALTH): counts per kind (health_t::KIND_*, index 1..8) and the events in log order.
  std::array<std::uint64_t, 9> health_counts{};
  std::vector<std::string> health_lines;  ///< "t 2.340 s coordinator fallback hind: ..."

  // Command tracking (docs/motions.md#pass-conditions): the last command the coordinator followed
  // (MOTION_COMMAND_ACTIVE), scored against the instantaneous heading-frame velocities from
  // kTrackingDelay s after it took effect to the end of the log.
  bool has_command = false;
  double command_time = 0;  ///< s, sim time it took effect
  double command_forward = 0, command_lateral = 0, command_yaw_rate = 0;  ///< m/s, rad/s
  bool command_stop = false;
  double tracking_window = 0;                           ///< s scored (0: the log ends too early)
  double forward_rms_error = 0, lateral_rms_error = 0;  ///< m/s
  double yaw_rate_rms_error = 0;                        ///< rad/s
  double mean_forward = 0, mean_lateral = 0, mean_yaw_rate = 0;  ///< over the window

  /// A pose hold: a command in force for at least kHoldMinimum s that sets the trunk height or a
  /// roll or pitch offset, scored over its last kHoldScore s (docs/motions.md's standing
  /// motion: height and pitch changes, each held).
  struct Hold {
    double from = 0, to = 0;      ///< s, sim time the command was in force
    double height = 0;            ///< m commanded (0: the config's, not scored)
    double roll = 0, pitch = 0;   ///< rad commanded
    double max_height_error = 0;  ///< m, over the last kHoldScore s
    double max_angle_error = 0;   ///< rad, roll or pitch, over the same
  };
  std::vector<Hold> holds;

  /// A push on the trunk (SIM_CONTROL ACTION_PUSH, docs/motions.md#pushes), against the robot from
  /// the push to the next one or the end of the log: lateral is along the heading frame's y axis
  /// of each state, so that a push that also turns the robot (it then trots on along its new
  /// heading, as commanded) is not counted as drifting sideways.
  struct Push {
    double time = 0;               ///< s, sim time of the first robot state after it
    double force[3] = {0, 0, 0};   ///< N, world
    double duration = 0;           ///< s
    double max_lateral_drift = 0;  ///< m, largest |integral of the lateral velocity| since it
    /// s from the push's end until the lateral velocity, averaged over the last kPushCycle s,
    /// stays within kPushSettled of zero; NaN if it never does.
    double recovery_time = std::nan("");
  };
  std::vector<Push> pushes;

  // Timing.
  Stats tick_time;  ///< s, MPC_TIMING.tick_time
  std::vector<SolverSummary> solvers;

  // ADMM.
  std::uint64_t admm_status = 0;
  Stats admm_iterations;                            ///< per tick, ADMM_STATUS.iteration
  std::uint64_t stop_reasons[5] = {0, 0, 0, 0, 0};  ///< count per admm_status_t::STOP_*
  std::uint64_t stop_other = 0;                     ///< stop_reason outside STOP_*
  std::uint64_t fallbacks = 0;                      ///< STOP_SOLVER_TIMEOUT + STOP_SOLVER_FAILED
  std::uint64_t missing_answers = 0;                ///< sum of ADMM_STATUS.missing_answers
  std::uint64_t ticks_without_status = 0;           ///< robot-state ticks with no ADMM_STATUS
  std::uint64_t ticks_with_several_status = 0;      ///< ticks with more than one ADMM_STATUS
  std::int64_t dropped_messages = 0;                ///< the coordinator's count (last ADMM_STATUS)

  // Consensus (horizon_disagreement()), over the ticks after the first one (the cold start, tick
  // 0 of a launched run); only with 2 or more solver channels.
  std::size_t subsystems = 0;  ///< solver channels (SUBSYSTEM_SOLUTION_*) in the log
  Stats horizon_disagreement;  ///< m, per tick with 2 or more usable answers
  std::uint64_t horizon_ticks_incomplete = 0;  ///< ticks after the first with fewer than 2
};

/// Computes the summary of a loaded log.
RunSummary summarize(const RunLog& run, const control::FallRule& fall = {});

/// Human-readable summary (about twenty lines).
void print_text(std::ostream& out, const RunSummary& summary);

/// The same as one JSON object with flat keys (one per line), units in the key names.
void print_json(std::ostream& out, const RunSummary& summary);

}  // namespace concord::analysis
