#pragma once

/// @file
/// Re-solving a recorded run offline (docs/replay.md): the robot states of an lcm-logger log are
/// fed, in the order the coordinator would have taken them, to a scenario's coordinator and solvers
/// in one process (the code path of concord_coordinator and concord_solver, without the transport),
/// and the results are set beside what the log recorded: solve times, ADMM iterations, first-stage
/// torques against the logged JOINT_COMMAND, and whether every iterate and answer is bit-identical
/// to the logged one. The scenario may differ from the one that made the log (centralized against
/// distributed, another rho, another horizon through another robot config).

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <concord/admm_iterate_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/subsystem_solution_t.hpp>

#include "common/config/scenario.hpp"
#include "analysis/log_reader.hpp"
#include "analysis/statistics.hpp"

namespace concord::in_process {
class InProcessController;
}

namespace concord::analysis {

/// One state to re-solve.
struct RecordedTick {
  concord::robot_state_t state;
  std::int64_t log_utime = 0;  ///< when the logger received it
  bool reset_before = false;   ///< the tick went back: the processes start cold here
};

/// Which recorded states are re-solved.
struct SelectOptions {
  /// Only the ticks the log's coordinator answered with a JOINT_COMMAND (in realtime it skips
  /// states that arrive while it is busy); false: every distinct tick.
  bool answered_only = false;
  std::int64_t max_ticks = -1;  ///< stop after this many ticks (< 0: all)
};

/// What the selection did with the log's robot states.
struct SelectCounts {
  std::uint64_t robot_states = 0;  ///< ROBOT_STATE messages in the log
  std::uint64_t foreign = 0;       ///< of another run than the log's (RunLog::run_id)
  std::uint64_t invalid = 0;       ///< failed lcmutil::find_error for the scenario's robot
  std::uint64_t stale = 0;         ///< seq not newer than the last accepted one (MessageFilter)
  std::uint64_t repeated = 0;      ///< the same tick again (the simulator re-publishes a state)
  std::uint64_t unanswered = 0;    ///< distinct ticks without a JOINT_COMMAND in the log
  std::uint64_t resets = 0;        ///< ticks going back
};

/// The states concord_coordinator would have started a tick from, in log order, as its main loop
/// picks them: decoded and valid for a robot of num_joints joints and num_feet feet, newer seq than
/// the last accepted one (lcmutil::MessageFilter), a tick different from the previous one (a
/// repeated tick is the simulator re-publishing a state whose command it did not get); a tick lower
/// than the previous one is a reset (reset_before).
std::vector<RecordedTick> select_ticks(const RunLog& log, int num_joints, int num_feet,
                                       const SelectOptions& options = {},
                                       SelectCounts* counts = nullptr);

/// Sets the re-solved torques beside the logged ones: max |a - b| and sqrt(mean (a - b)^2) over the
/// joints. Sizes must agree (else both are NaN).
void torque_difference(const std::vector<double>& a, const std::vector<double>& b, double& max_abs,
                       double& rms);

/// The coordinator and every solver of a scenario in one process (in_process::InProcessController:
/// the rules of concord_coordinator and concord_solver over direct calls). Lockstep or not, the
/// time budget is the iterate's (normally off), and the solver timeout never fires since every
/// solver answers every iterate.
class Resolver {
 public:
  explicit Resolver(const config::Scenario& scenario);
  ~Resolver();
  Resolver(const Resolver&) = delete;
  Resolver& operator=(const Resolver&) = delete;

  /// Figures of one re-solved tick.
  struct Tick {
    std::int64_t tick = 0;
    double sim_time = 0;
    int admm_iterations = 0;
    int ipopt_iterations = 0;  ///< summed over solvers and ADMM iterations
    std::int8_t stop_reason = 0;
    double primal_residual = 0;  ///< after the last ADMM iteration (0 if none)
    double solve_sum = 0;        ///< s, Ipopt calls summed over solvers and iterations
    double solve_critical = 0;   ///< s, per iteration the slowest solver's call, summed
    double tick_time = 0;        ///< s, the whole tick in this process (solvers one after another)
    bool usable = true;          ///< every answer usable
    concord::joint_command_t command;  ///< what the coordinator published
  };

  /// Called after every solver call with the iterate and the answer as their messages (utime and
  /// seq zero): solver index, iterate, answer.
  using CallObserver = std::function<void(int, const concord::admm_iterate_t&,
                                          const concord::subsystem_solution_t&)>;
  /// How many times solver i is called on an iterate (in_process::DirectLink::CallCount): what a
  /// solver process does when a re-sent iterate reaches it after it answered the first copy.
  using CallCount = std::function<int(int, const concord::admm_iterate_t&)>;

  /// One MPC tick from a recorded state (a tick lower than the last one starts cold, as in the
  /// processes). The observer sees every call, the repeated ones too.
  Tick tick(const concord::robot_state_t& state, const CallObserver& observer = {},
            const CallCount& calls = {});

  const config::Scenario& scenario() const;
  /// The horizon's stages N of the scenario's OCP.
  int horizon() const;
  in_process::InProcessController& controller() { return *controller_; }

 private:
  std::unique_ptr<in_process::InProcessController> controller_;
  concord::admm_iterate_t iterate_msg_;
  concord::subsystem_solution_t answer_msg_;
};

/// One tick of the replay with what the log recorded for it.
struct ResolvedTick {
  Resolver::Tick replay;
  bool reset_before = false;
  // From the log (valid when the flag is set).
  bool has_command = false;
  double tau_max_abs_diff = 0, tau_rms_diff = 0;  ///< N m, replay against the logged tau_ff
  bool has_status = false;
  int log_admm_iterations = 0;
  std::int8_t log_stop_reason = 0;
  bool has_timing = false;
  double log_solve_sum = 0;       ///< s, MPC_TIMING solve_time summed over subsystems
  double log_tick_time = 0;       ///< s, MPC_TIMING tick_time
  double log_solve_critical = 0;  ///< s, from the SUBSYSTEM_SOLUTION records (first per iteration)
  int log_ipopt_iterations = 0;   ///< from the same records
  // Bit-identity with the logged messages, counted where the log has the counterpart (utime, seq
  // and the measured times left out).
  int iterates_compared = 0, iterates_identical = 0;
  int answers_compared = 0, answers_identical = 0;
  int log_repeated_calls = 0;  ///< logged answers beyond one per (solver, iteration): re-sends
  int repeated_calls = 0;  ///< extra calls the replay made (ResolveOptions::repeat_logged_calls)
};

/// Figures of one configuration over the ticks (the first tick, a cold start with many Ipopt
/// iterations, is left out of the statistics and reported alone).
struct ConfigFigures {
  std::string label;
  Stats solve_sum, solve_critical, tick_time, admm_iterations, ipopt_iterations;
  double first_tick_solve_sum = 0;
  int first_tick_admm_iterations = 0;
};

/// The whole comparison.
struct ResolveReport {
  std::string log_path;
  LogRunId run_id;                   ///< the log's run (RunLog::run_id), whose states are re-solved
  std::string scenario;              ///< the replay's scenario name
  std::vector<std::string> solvers;  ///< the replay's solvers
  std::vector<std::string> log_subsystems;  ///< from the log's ADMM_STATUS (or its channels)
  int horizon = 0;                          ///< the replay's OCP stages N
  SelectCounts counts;
  bool answered_only = false;  ///< SelectOptions::answered_only
  std::vector<ResolvedTick> ticks;
  ConfigFigures log, replay;
  bool log_has_timing = false;
  // Torques against the log's JOINT_COMMAND.
  std::uint64_t ticks_with_command = 0;
  double tau_max_abs_diff = 0;  ///< N m, over every compared tick and joint
  std::int64_t tau_max_tick = -1;
  double tau_rms_diff = 0;  ///< N m, over every compared tick and joint
  // Message identity.
  std::uint64_t iterates_compared = 0, iterates_identical = 0;
  std::uint64_t answers_compared = 0, answers_identical = 0;
  std::int64_t first_iterate_difference = -1;  ///< tick, -1 if none
  std::int64_t first_answer_difference = -1;
  std::uint64_t log_repeated_calls = 0;
  std::uint64_t repeated_calls = 0;      ///< of those, repeated in the replay (repeat_logged_calls)
  std::uint64_t log_fallback_ticks = 0;  ///< logged ticks that stopped on a timeout or failure
  std::uint64_t unusable_ticks = 0;      ///< replay ticks with an unusable answer
};

struct ResolveOptions {
  SelectOptions select;
  /// Where the log shows a solver answering the same iterate more than once (a re-sent iterate),
  /// call the replay's solver of that subsystem as many times (Resolver::CallCount), so that its
  /// warm starts follow the run's.
  bool repeat_logged_calls = true;
  /// Called after every tick (e.g. progress): its index and the tick.
  std::function<void(std::size_t, const ResolvedTick&)> progress;
};

/// Re-solves the log's states (select_ticks) with the scenario and compares with the log. The log
/// must have been loaded with keep_iterates and keep_solutions for the message comparison (else
/// nothing is compared). Throws std::runtime_error when the log has no usable robot state.
ResolveReport resolve_log(const RunLog& log, const config::Scenario& scenario,
                          const ResolveOptions& options = {});

/// A progress line on stderr every 100 ticks (ResolveOptions::progress).
void print_progress(std::size_t index, const ResolvedTick& tick);

/// Whether every tick has a logged command and the largest torque difference is at most
/// tolerance N m; prints the verdict line ("tolerance   met: ..." or "... EXCEEDED ...").
bool within_tolerance(std::ostream& out, const ResolveReport& report, double tolerance);

/// The report as text (what concord_resolve prints).
void print_report(std::ostream& out, const ResolveReport& report);
/// One line per tick, with a header line.
void write_csv(std::ostream& out, const ResolveReport& report);

/// What concord_resolve does once its command line is read.
struct ResolveCommand {
  std::string log_path;
  std::string scenario;  ///< NAME (in the data directory's config/scenarios) or a file
  std::string csv_path;  ///< empty: no CSV
  std::optional<std::int64_t> run_id;  ///< keep this run's messages (default: the log's run)
  double tolerance = -1;               ///< N m; < 0: not checked
  bool quiet = false;                  ///< no progress lines
  ResolveOptions options;
};

/// Loads the scenario and the log, re-solves, prints the report (and writes the CSV, and checks
/// the tolerance) on out, an error on err. Returns the exit status: 0 done, 1 the log or the
/// scenario cannot be used, 2 no such scenario, 3 the tolerance exceeded.
int run_resolve(const ResolveCommand& command, std::ostream& out, std::ostream& err);

}  // namespace concord::analysis
