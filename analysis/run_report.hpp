#pragma once

/// @file
/// The timing and tracking report of one run (issue 6), computed from a RunLog (log_reader.hpp):
/// report.txt, and the CSV files tools/plot_run.py draws (docs/running.md). Written by
/// concord_log_report, which the launch script runs at the end of every run.

#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/log_reader.hpp"
#include "analysis/run_summary.hpp"
#include "analysis/end_effector_spiral.hpp"
#include "analysis/two_foot_walk.hpp"
#include "common/rbd/algorithms.hpp"
#include "common/rbd/model.hpp"

namespace concord::analysis {

/// What RunReport::write_files writes, file by file (concord_log_report's --help).
extern const char* const kReportFiles;

/// Forward velocity (m/s) in the heading frame: the base-frame linear velocity v_base rotated into
/// the world by the base quaternion (w, x, y, z), projected on the heading (yaw) direction. NaN for
/// a zero quaternion.
double forward_velocity(const double quaternion_wxyz[4], const double v_base[3]);

/// How the coordinator dispatched: per ADMM iteration answered by two or more solvers (from the
/// logged utimes), whether one solver's iterate was published before another's answer. None
/// overlapping: the coordinator's sequential dispatch (concord_coordinator --dispatch).
struct DispatchOverlap {
  long iterations = 0, overlapping = 0;
};
DispatchOverlap dispatch_overlap(const RunLog& run);

/// The end-effector task of a robot config, evaluated on logged robot states.
class EndEffector {
 public:
  /// Without a config (path empty) or an end-effector frame, enabled() is false. Throws what
  /// config::load and rbd::build_model throw for a bad config.
  explicit EndEffector(const std::string& config_path);

  bool enabled() const { return enabled_; }
  /// "n/a (...)" when not enabled().
  const std::string& note() const { return note_; }
  const std::string& frame() const { return frame_name_; }
  /// m, in the trunk frame.
  const concord::rbd::Vector3& target() const { return target_; }
  /// States error() could not evaluate because their joints are not the model's.
  std::uint64_t mismatched() const { return mismatched_; }

  /// m: |R_base^T (p_ee - p_base) - target| at the state (the end_effector cost term of
  /// solver/cost_terms.cpp), against `target` (trunk frame) or, without one, the config's; with
  /// `world`, |p_ee - target| (target in the world, required). NaN (and counted) when the
  /// state's joints are not the model's.
  double error(const concord::robot_state_t& s, const concord::rbd::Vector3* target = nullptr,
               bool world = false);
  /// The end effector's world position p_ee (m) at the state; false (and counted) when the
  /// state's joints are not the model's or its values are not finite.
  bool world_position(const concord::robot_state_t& s, concord::rbd::Vector3& p_ee);

 private:
  /// Forward kinematics at the state; false as world_position() says.
  bool kinematics(const concord::robot_state_t& s);

  bool enabled_ = false;
  std::string note_;
  concord::rbd::Model model_;
  std::unique_ptr<concord::rbd::Data> data_;
  int frame_ = -1;
  std::string frame_name_;
  concord::rbd::Vector3 target_ = concord::rbd::Vector3::Zero();
  std::uint64_t mismatched_ = 0;
};

/// Everything the report prints, computed once. Keeps a reference to run.
class RunReport {
 public:
  /// mpc_rate: Hz, the rate whose period is the tick budget; 0 or less: from the log (the median
  /// sim-time step between MPC ticks; 100 Hz if the log has under 2 ticks). ee: the end-effector
  /// task (EndEffector{""} for none). feet: the feet of the run's robot, for a two-foot walk
  /// (two_foot_walk.hpp; FeetKinematics{""} for none).
  /// fall: what counts as a fall (the scenario's).
  RunReport(const RunLog& run, double mpc_rate, EndEffector& ee, FeetKinematics& feet,
            const control::FallRule& fall = {});

  /// report.txt.
  void write_text(std::ostream& out) const;
  /// ticks.csv: one row per MPC_TIMING message.
  void write_ticks_csv(std::ostream& out) const;
  /// residuals.csv: one row per ADMM iteration (ADMM_STATUS).
  void write_residuals_csv(std::ostream& out) const;
  /// solves.csv: one row per solver answer (SUBSYSTEM_SOLUTION_*).
  void write_solves_csv(std::ostream& out) const;
  /// The four files into dir (made if missing); with a triangular spiral in the run
  /// (end_effector_spiral.hpp), end_effector_spiral.csv too, and its end_effector_spiral* keys
  /// added to dir/summary.json when that file is there (the launch's run directory); with a
  /// two-foot walk, its two_foot_* keys the same way. Throws
  /// std::runtime_error naming the path that cannot be made or written.
  void write_files(const std::string& dir) const;

 private:
  /// The stage-0 references of one tick (from its first ADMM iterate).
  struct Reference {
    double forward_velocity = std::nan("");  ///< m/s, heading frame
    double height = std::nan("");            ///< m, base_position z
  };
  /// One row of ticks.csv: an MPC_TIMING message and what the other channels say of its tick.
  struct TickRow {
    const concord::mpc_timing_t* timing = nullptr;
    const concord::admm_status_t* status = nullptr;
    const concord::robot_state_t* state = nullptr;
    Reference ref;
    double forward = std::nan("");   ///< m/s, measured, heading frame
    double horizon = std::nan("");   ///< m, end-of-horizon base position disagreement of the tick
    double ee_error = std::nan("");  ///< m, end-effector distance to its target at the tick's state
  };
  /// Per tick (rows_), s: what the timing section summarizes.
  struct TickTimes {
    std::vector<double> tick, critical, critical_cpu, coordinator, round_trip, path;
    std::size_t over = 0;   ///< ticks over the budget
    double worst_over = 0;  ///< s, the longest of them
  };

  /// The first valid robot state of each tick.
  using StateIndex = std::map<std::int64_t, const concord::robot_state_t*>;
  using IterateIndex = std::map<std::int64_t, const concord::admm_iterate_t*>;

  void collect_subsystems();
  void index_ticks(EndEffector& ee);
  /// The end-effector error of every state (by tick); fills the ee_* members.
  std::map<std::int64_t, double> evaluate_end_effector(EndEffector& ee, const StateIndex& states,
                                                       const IterateIndex& iterates,
                                                       std::int64_t first_moving);
  void budget_from(double mpc_rate_option);
  /// Index of subsystem name (upper case) in one MPC_TIMING message, -1 if absent.
  static int find_subsystem(const concord::mpc_timing_t& m, const std::string& name);
  double budget() const { return 1.0 / mpc_rate_; }
  TickTimes tick_times() const;

  // The sections of report.txt, in order.
  void write_header(std::ostream& o) const;
  void write_tick_time(std::ostream& o, const TickTimes& times) const;
  void write_solve_times(std::ostream& o) const;
  void write_critical_path(std::ostream& o, const TickTimes& times) const;
  void write_dispatch(std::ostream& o) const;
  void write_admm(std::ostream& o, const RunSummary& summary) const;
  void write_residuals(std::ostream& o) const;
  void write_tracking(std::ostream& o) const;
  void write_horizon(std::ostream& o, const RunSummary& summary) const;
  void write_end_effector(std::ostream& o) const;
  void write_walked_and_falls(std::ostream& o, const RunSummary& summary) const;

  const RunLog& run_;
  control::FallRule fall_;
  std::vector<std::string> subsystems_;  ///< upper case, MPC_TIMING order then the channels'
  std::vector<TickRow> rows_;
  std::uint64_t status_several_ = 0;  ///< ticks with more than one ADMM_STATUS
  std::uint64_t timing_without_status_ = 0, timing_without_state_ = 0, timing_without_ref_ = 0;
  double mpc_rate_ = 100;
  std::string mpc_rate_source_;
  // End effector: per robot state (the first valid one of each tick) after the stand phase.
  std::string ee_note_;  ///< "n/a (...)" when there is nothing to report
  std::string ee_frame_;
  concord::rbd::Vector3 ee_target_ = concord::rbd::Vector3::Zero();
  std::vector<double> ee_errors_;    ///< m, the states from ee_from_ on
  std::size_t ee_states_ = 0;        ///< states evaluated (all phases)
  std::uint64_t ee_mismatched_ = 0;  ///< states whose joints are not the model's
  double ee_from_ = std::nan("");    ///< s, sim time where the stand phase ends; NaN: all
  // Triangular spirals (end_effector_spiral.hpp), in the world frame against their definition.
  std::vector<SpiralScore> spirals_;
  std::vector<SpiralSample> spiral_samples_;
  // A two-foot walk (two_foot_walk.hpp), by docs/motions.md#the-two-foot-walk.
  TwoFootScore two_foot_;
};

/// What concord_log_report does once its command line is read.
struct ReportCommand {
  std::string log_path, out_dir;
  std::string config_path;             ///< the run's robot config ("": none)
  double mpc_rate = 0;                 ///< Hz; 0: from the log
  bool mpc_rate_given = false;         ///< then it must be > 0
  std::string fall_rule;               ///< H,ROLL,PITCH (control::parse_fall_rule)
  std::optional<std::int64_t> run_id;  ///< keep this run's messages (default: the log's run)
};

/// Checks the fall rule and the rate, reads the log and writes the report files into out_dir;
/// errors on err. Returns the exit status: 0 written, 1 the log cannot be read or out_dir cannot
/// be written, 2 a bad fall rule or rate.
int run_report(const ReportCommand& command, std::ostream& err);

}  // namespace concord::analysis
