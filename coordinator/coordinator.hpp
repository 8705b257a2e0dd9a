#pragma once
// The coordinator's logic for one MPC tick, without any transport: from the robot state it makes
// the references and every solver's iterate, takes their answers, runs the ADMM update and the
// stopping test, and stitches the joint command. TickRunner (tick_runner.hpp) drives it through a
// tick; CoordinatorNode wires that to LCM, the in-process harnesses to direct calls.

#include <memory>
#include <string>
#include <vector>

#include "common/config/scenario.hpp"
#include "common/control/health_event.hpp"
#include "common/control/robot_state.hpp"
#include "common/control/subsystem_io.hpp"
#include "common/control/tick_record.hpp"
#include "coordinator/admm.hpp"
#include "coordinator/command_follower.hpp"
#include "coordinator/gait.hpp"

namespace concord::coordinator {

class Coordinator {
 public:
  explicit Coordinator(const config::Scenario& scenario);

  /// Starts tick `tick` from the measured state: the references of every stage (built once per
  /// tick) and the first iterate of every solver. Returns the number of ADMM iterations planned.
  int begin_tick(const control::RobotState& state, std::int64_t tick);
  /// The iterate of solver i in the current iteration.
  const control::AdmmIterate& iterate(int i) const { return iterates_[i]; }
  /// Offers an answer; false (and ignored) when it is not for the current tick and iteration, is
  /// from no solver of the scenario, repeats one already taken, or has the wrong sizes.
  bool accept(const control::SubsystemSolution& answer);
  bool all_answered() const;
  /// Whether solver i has answered the current iteration.
  bool answered(int i) const { return answered_[i]; }
  /// Ends the current iteration; returns true when ADMM goes on with another iteration, false when
  /// the tick is done (then call finish_tick). A missing answer (a timeout) or an unusable one (a
  /// failure) ends the tick without an ADMM update (the duals and the consensus stay as they
  /// were): that solver's joints are commanded from its last plan, at the plan's time of this
  /// tick (plan_fallback.hpp), for at most the scenario's plan_hold; beyond it, or with no plan at
  /// all after the first tick, the command is the safe stop (safe_stop()); so too when answers are
  /// lost too often: in more than kLossShare of the ticks of the last kLossWindow s a solver that
  /// had answered the tick before did not answer (a lossy link, not a dead solver). A solver that
  /// answers from a cold start after the first tick (it restarted) is treated so for
  /// kProbationTicks ticks.
  bool end_iteration(double round_trip_s);
  /// The command of the tick with its status and timing.
  const control::TickRecord& finish_tick(double tick_time_s);

  int num_solvers() const { return static_cast<int>(scenario_.solvers.size()); }
  const std::vector<std::string>& solvers() const { return scenario_.solvers; }
  std::int64_t tick() const { return record_.tick; }
  int iteration() const { return iteration_; }
  /// The cold first tick (more ADMM and Ipopt iterations, a longer timeout), until a tick in
  /// which some solver answered.
  bool first_tick() const { return first_; }
  /// Names of the solvers that have not answered the current iteration.
  std::vector<std::string> missing() const;
  /// Whether solver i missed its answer in the last tick: it is not waited for beyond the others
  /// (TickRunner) until it answers again.
  bool silent(int i) const { return missed_ticks_[i] > 0; }
  /// Whether the command of the tick is the safe stop (a plan ran out); the controller is done.
  bool safe_stop() const { return record_.command.safe_stop; }
  /// The faults and recoveries of the tick (cleared by begin_tick), for the health channel.
  const std::vector<control::HealthEvent>& health_events() const { return health_; }
  /// Adds a fault of the tick for the health channel (a rule outside this class: TickRunner).
  void health(control::HealthKind kind, const std::string& subject, const std::string& detail);
  /// Makes the tick's command the safe stop (the controller is done), named once on the health
  /// channel: subject and why.
  void stop_safely(const std::string& subject, const std::string& why);
  const rbd::Model& robot() const { return robot_; }
  const config::Scenario& scenario() const { return scenario_; }
  /// Forgets all warm starts (the robot state's tick went back: a new run).
  void reset();
  /// A live motion command (MOTION_COMMAND); it takes effect at the next tick.
  void set_live_command(const control::MotionCommand& command);
  /// The motion command followed in the current tick (raw), and whether it changed in this tick.
  const control::MotionCommand& active_command() const { return commands_.active(); }
  bool command_changed() const { return commands_.changed(); }

 private:
  /// With admm.shift_consensus_with_reference: z_k += (this tick's twist reference of stage k) -
  /// (the last tick's).
  void shift_consensus(const std::vector<control::StageReference>& ref);
  /// Clears the record for a new tick.
  void start_record(std::int64_t tick, double sim_time);
  /// The measured state, the references and the call settings of every iterate (once per tick).
  void set_tick_inputs(const control::RobotState& state, std::int64_t tick,
                       const std::vector<control::StageReference>& ref);
  /// Sets the ADMM terms of every iterate for the current iteration and clears the answers.
  void fill_iterates();
  /// Stitches answer i's joints into the command.
  void stitch(const control::SubsystemSolution& answer);
  /// Commands solver i's joints from its last plan; false when it has none or it ran out.
  bool fall_back(int i);
  /// Counts the tick in the loss window; true when answers are lost too often.
  bool losing_too_many();

  config::Scenario scenario_;
  rbd::Model robot_;
  std::unique_ptr<ReferenceGenerator> references_;
  Admm admm_;
  CommandFollower commands_;
  std::vector<control::AdmmIterate> iterates_;
  std::vector<control::SubsystemSolution> answers_;
  std::vector<bool> answered_;
  std::vector<control::SubsystemSolution> plans_;  ///< per solver, its last usable answer
  std::vector<double> plan_time_;                  ///< s, the sim time of its tick (-1: none)
  std::vector<int> missed_ticks_;                  ///< consecutive ticks without its answer
  std::vector<double> told_fallback_at_;           ///< s, its last fallback health line (-1)
  std::vector<int> fallbacks_since_told_;
  std::vector<int> probation_;  ///< answered ticks left before a cold-started solver is used
  std::vector<bool> lost_;      ///< ring over the last kLossWindow s of ticks: an answer lost?
  std::size_t lost_next_ = 0, lost_filled_ = 0, lost_in_window_ = 0;
  bool lost_this_tick_ = false;
  static constexpr double kLossWindow = 2.0;  ///< s
  static constexpr double kLossShare = 0.04;
  /// Ticks without an answer before a solver is reported silent (one is a missed deadline).
  static constexpr int kSilentTicks = 3;
  /// Ticks a solver that (re)started cold answers before its answers are used: its first, cold
  /// answers are far from the optimum, its plan meanwhile the one it left.
  static constexpr int kProbationTicks = 5;
  std::vector<control::HealthEvent> health_;
  int iteration_ = 0, planned_ = 1;
  bool first_ = true;
  std::vector<Vector6> last_ref_twist_;  ///< per stage, the last tick's base twist reference
  control::TickRecord record_;  ///< the tick being run (its command holds the last command)
  bool have_command_ = false;   ///< some solver has answered since the last reset
};

}  // namespace concord::coordinator
