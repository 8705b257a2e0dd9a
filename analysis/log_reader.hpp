#pragma once

/// @file
/// Reading concord's lcm-logger logs offline. Every event is decoded as the type its channel
/// carries (channels.hpp) through lcmutil::decode; an event that does not decode is counted, never
/// thrown. Two levels: read_log() streams the decoded events to a LogVisitor (constant memory, for
/// any log size), load_run() keeps them in a RunLog for analyses that need several passes (summary,
/// plots, timing reports).
///
/// Linking this library replaces the global operator new (log_reader.cpp) with one that behaves as
/// the default, except that while a payload is decoded a single allocation above a cap throws
/// std::bad_alloc: lcm-gen 1.3.1's decode code otherwise reads past the payload on some corrupt
/// array counts (sizeof(T) * count overflows an int in lcm_coretypes.h).

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/motion_command_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/health_t.hpp>
#include <concord/sim_control_t.hpp>
#include <concord/subsystem_solution_t.hpp>

namespace concord::analysis {

/// The concord message type a channel carries.
enum class MessageKind {
  kRobotState,         ///< ROBOT_STATE, robot_state_t
  kJointCommand,       ///< JOINT_COMMAND, joint_command_t
  kAdmmIterate,        ///< ADMM_ITERATE_<SUBSYSTEM>, admm_iterate_t
  kSubsystemSolution,  ///< SUBSYSTEM_SOLUTION_<SUBSYSTEM>, subsystem_solution_t
  kSimControl,         ///< SIM_CONTROL, sim_control_t
  kAdmmStatus,         ///< ADMM_STATUS, admm_status_t
  kMpcTiming,          ///< MPC_TIMING, mpc_timing_t
  kMotionCommand,      ///< MOTION_COMMAND (live) and MOTION_COMMAND_ACTIVE, motion_command_t
  kHealth,             ///< HEALTH, health_t
  kOther,              ///< not a concord channel: counted, not decoded
};

/// The LCM type name of a kind ("concord.robot_state_t", ...), "" for kOther.
const char* type_name(MessageKind kind);

/// What a channel name says: its message kind and, for the per-subsystem channels, the subsystem as
/// spelled in the channel's suffix (upper case, e.g. "WHOLE" for SUBSYSTEM_SOLUTION_WHOLE).
struct ChannelInfo {
  MessageKind kind = MessageKind::kOther;
  std::string subsystem;
};

/// Classifies a channel by its name (the constants and suffix rule of concord/lcm/channels.hpp).
ChannelInfo classify_channel(const std::string& channel);

/// Counters of one channel over a whole log. Times are the logger's receive timestamps.
struct ChannelStats {
  ChannelInfo info;
  std::uint64_t events = 0;       ///< every event on the channel
  std::uint64_t undecodable = 0;  ///< events whose payload is not a valid message of the type
  std::uint64_t bytes = 0;        ///< payload bytes
  std::int64_t first_utime = 0;   ///< us since the Unix epoch, first event
  std::int64_t last_utime = 0;    ///< us since the Unix epoch, last event
  std::string last_error;         ///< lcmutil::decode's message for the last undecodable event

  /// Hz: (events - 1) / (last_utime - first_utime); 0 with fewer than 2 events or no time between.
  double rate() const;
};

/// What read_log() found in a whole log: per channel (sorted by name) and in total.
struct LogIndex {
  std::string path;
  std::map<std::string, ChannelStats> channels;
  std::uint64_t events = 0;
  std::uint64_t undecodable = 0;  ///< sum over the concord channels
  std::int64_t first_utime = 0;   ///< us since the Unix epoch, 0 for an empty log
  std::int64_t last_utime = 0;
  /// Bytes after the last whole event: a log whose logger was killed mid-write, or corrupt data
  /// (lcm::LogFile stops reading at the first bad event header). 0 for an intact log.
  std::uint64_t unread_bytes = 0;

  /// s from the first to the last event (0 for an empty log).
  double duration() const;
};

/// Receives the decoded events of a log in file order. Every overload does nothing by default, so a
/// visitor overrides only what it needs. log_utime: the logger's receive time, us since the epoch;
/// subsystem: the channel's suffix (ChannelInfo::subsystem). The message references are valid only
/// during the call.
class LogVisitor {
 public:
  virtual ~LogVisitor() = default;
  virtual void on_robot_state(std::int64_t log_utime, const concord::robot_state_t& msg);
  virtual void on_joint_command(std::int64_t log_utime, const concord::joint_command_t& msg);
  virtual void on_admm_iterate(std::int64_t log_utime, const std::string& subsystem,
                               const concord::admm_iterate_t& msg);
  virtual void on_subsystem_solution(std::int64_t log_utime, const std::string& subsystem,
                                     const concord::subsystem_solution_t& msg);
  virtual void on_sim_control(std::int64_t log_utime, const concord::sim_control_t& msg);
  virtual void on_health(std::int64_t log_utime, const concord::health_t& msg);
  virtual void on_admm_status(std::int64_t log_utime, const concord::admm_status_t& msg);
  virtual void on_mpc_timing(std::int64_t log_utime, const concord::mpc_timing_t& msg);
  /// active: on MOTION_COMMAND_ACTIVE (the command the coordinator follows), else a live one.
  virtual void on_motion_command(std::int64_t log_utime, bool active,
                                 const concord::motion_command_t& msg);
  /// A concord channel whose payload did not decode (error: lcmutil::decode's message).
  virtual void on_undecodable(std::int64_t log_utime, const std::string& channel,
                              const std::string& error);
  /// An event on a channel that is not concord's (size: payload bytes).
  virtual void on_other(std::int64_t log_utime, const std::string& channel, int size);
};

/// Reads every event of the lcm-logger log at path (lcm::LogFile), decodes it by its channel and
/// passes it to visitor; returns the per-channel counts. Each event is decoded into a fresh message
/// (lcm-gen's decode keeps old array contents when a count decodes as 0). Throws std::runtime_error
/// naming the file when it cannot be opened; a log that ends inside an event (a logger killed
/// mid-write) ends there. Exceptions thrown by the visitor propagate.
LogIndex read_log(const std::string& path, LogVisitor& visitor);

/// One message with the logger's receive time (us since the Unix epoch).
template <class Msg>
struct Logged {
  std::int64_t log_utime = 0;
  Msg msg;
};

/// The figures of one solver answer, without its trajectories (kept for every answer).
struct SolveRecord {
  std::int64_t log_utime = 0;
  std::int64_t tick = 0;
  std::int32_t iteration = 0;
  std::int32_t status = 0;  ///< Ipopt::ApplicationReturnStatus
  std::int32_t ipopt_iterations = 0;
  bool usable = false;
  double cost = 0;
  double max_dynamics_residual = 0;
  double solve_time = 0;       ///< s
  double eval_time = 0;        ///< s
  double receive_to_send = 0;  ///< s
  /// us since the Unix epoch: when the solver published the answer (its utime), and when the
  /// coordinator published the iterate it answers (0 if that iterate is not in the log).
  std::int64_t send_utime = 0;
  std::int64_t iterate_utime = 0;
  /// m, world: the subsystem's base position at its last stage (base_pose[num_stages-1][0..2]),
  /// the end of its horizon integrated from its own base twists; NaN when the answer has no stage.
  double end_position[3] = {std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::quiet_NaN()};
};

/// The run id a log belongs to, and where it was found.
struct LogRunId {
  std::int64_t id = 0;
  /// The run_id file beside the log (a run directory of tools/launch.sh), "the first ROBOT_STATE",
  /// "the first message" (a log without a valid robot state), or "none" (no concord message:
  /// id 0).
  std::string source;
};

/// The run id of the log at path: the first line of run_id in the log's directory (tools/launch.sh
/// writes RUN_DIR/run_id) when there is one, else the run id of the first valid ROBOT_STATE (the
/// simulator's first state comes before anything the controller publishes), else of the first
/// decodable concord message. Throws std::runtime_error naming the file when run_id is there but
/// holds no integer, or the log cannot be opened.
LogRunId log_run_id(const std::string& path);

/// What load_run() keeps. The big per-iteration messages (iterates, full solutions) only on
/// request.
struct LoadOptions {
  bool keep_iterates = false;   ///< fill RunLog::iterates
  bool keep_solutions = false;  ///< fill RunLog::solutions (RunLog::solves is always filled)
  /// The run whose messages are kept (a log can hold several: cross-talk, a replay onto a live
  /// bus); the others are left out (RunLog::foreign). Unset: log_run_id().
  std::optional<std::int64_t> run_id;
};

/// A whole log in memory, in file order per channel. Per-subsystem maps are keyed by the channel's
/// suffix (e.g. "WHOLE").
struct RunLog {
  LogIndex index;
  LogRunId run_id;  ///< the run kept (LoadOptions::run_id, its source then "given")
  std::vector<Logged<concord::robot_state_t>> robot_states;
  std::vector<Logged<concord::joint_command_t>> joint_commands;
  std::vector<Logged<concord::admm_status_t>> admm_status;
  std::vector<Logged<concord::mpc_timing_t>> mpc_timing;
  std::vector<Logged<concord::sim_control_t>> sim_control;
  std::vector<Logged<concord::health_t>> health;
  /// Per stream, the logged messages left out: a sequence number that does not move on (a
  /// duplicate, a replay, a forged jump), and invalid robot states and joint commands, as the
  /// receivers drop them.
  std::map<std::string, std::uint64_t> dropped;
  /// Per stream, the logged messages of another run (their run_id is not run_id.id), left out
  /// before the seq rules, so that they never move a stream (not in `dropped`).
  std::map<std::string, std::uint64_t> foreign;
  std::vector<Logged<concord::motion_command_t>> live_commands;    ///< MOTION_COMMAND
  std::vector<Logged<concord::motion_command_t>> active_commands;  ///< MOTION_COMMAND_ACTIVE
  std::map<std::string, std::vector<SolveRecord>> solves;
  std::map<std::string, std::vector<Logged<concord::subsystem_solution_t>>> solutions;
  std::map<std::string, std::vector<Logged<concord::admm_iterate_t>>> iterates;
};

/// Reads the log at path into memory, the messages of one run only (LoadOptions::run_id; see
/// read_log() and log_run_id() for errors).
RunLog load_run(const std::string& path, const LoadOptions& options = {});

}  // namespace concord::analysis
