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
#include "coordinator/fault_rules/first_tick.hpp"
#include "coordinator/fault_rules/loss_share.hpp"
#include "coordinator/fault_rules/plan_hold.hpp"
#include "coordinator/fault_rules/probation.hpp"
#include "coordinator/fault_rules/safe_stop.hpp"
#include "coordinator/fault_rules/silent_solver.hpp"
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
  /// the tick is done (then call finish_tick). A missing answer (a timeout), an unusable one (a
  /// failure) or one on probation ends the tick without an ADMM update (the duals and the
  /// consensus stay as they were). It runs the fault rules (coordinator/fault_rules/, the table in
  /// docs/faults.md) in their order: per solver the silent-solver rule and probation on its
  /// answer; then, in a tick that ends early, per solver without its answer in the command, the
  /// silent-solver rule, the loss share's count and the plan fallback (plan_hold.hpp), whose
  /// running out is the safe stop.
  bool end_iteration(double round_trip_s);
  /// The command of the tick with its status and timing; the loss-share rule's judgment of the
  /// tick (a safe stop when answers are lost too often) and the first-tick rule's.
  const control::TickRecord& finish_tick(double tick_time_s);

  int num_solvers() const { return static_cast<int>(scenario_.solvers.size()); }
  const std::vector<std::string>& solvers() const { return scenario_.solvers; }
  std::int64_t tick() const { return record_.tick; }
  int iteration() const { return iteration_; }
  /// The cold first tick (more ADMM and Ipopt iterations, a longer timeout), until a tick in
  /// which some solver answered.
  bool first_tick() const { return first_tick_.cold(); }
  /// Names of the solvers that have not answered the current iteration.
  std::vector<std::string> missing() const;
  /// Whether solver i missed its answer in the last tick: it is not waited for beyond the others
  /// (TickRunner) until it answers again.
  bool silent(int i) const { return silent_[i].missed_last_tick(); }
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
  /// Takes the answers of the iteration (times, stitching, plans) through the silent-solver and
  /// probation rules; false when one is missing, unusable or held back (the tick ends).
  bool take_answers();
  /// The rules for a tick that ends early: every solver whose answer is not in the command.
  void judge_missing();
  /// The ADMM update of a complete iteration and the stopping test; true when ADMM goes on.
  bool update_admm();

  config::Scenario scenario_;
  rbd::Model robot_;
  std::unique_ptr<ReferenceGenerator> references_;
  Admm admm_;
  CommandFollower commands_;
  std::vector<control::AdmmIterate> iterates_;
  std::vector<control::SubsystemSolution> answers_;
  std::vector<bool> answered_;
  // The fault rules (coordinator/fault_rules/), per solver and for the whole controller.
  std::vector<SilentSolver> silent_;
  std::vector<Probation> probation_;
  std::vector<PlanHold> plans_;
  LossShare loss_;
  SafeStop safe_stop_;
  FirstTick first_tick_;
  std::vector<control::HealthEvent> health_;
  int iteration_ = 0, planned_ = 1;
  std::vector<Vector6> last_ref_twist_;  ///< per stage, the last tick's base twist reference
  control::TickRecord record_;  ///< the tick being run (its command holds the last command)
};

}  // namespace concord::coordinator
