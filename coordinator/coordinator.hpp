#pragma once
// The coordinator's logic for one MPC tick, without the transport: from a robot state it makes
// the references and the ADMM iterates for every solver, takes their answers, runs the ADMM update
// and the stopping test, and stitches the joint command. The process (coordinator_main.cpp) wires
// it to LCM; tests drive it directly.

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/subsystem_solution_t.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/config/scenario.hpp"
#include "coordinator/admm.hpp"
#include "coordinator/gait.hpp"

namespace concord::coordinator {

class Coordinator {
 public:
  explicit Coordinator(const config::Scenario& scenario);

  /// Starts a tick from a validated robot state. Returns the number of ADMM iterations planned.
  int begin_tick(const concord::robot_state_t& state);
  /// The iterate for solver i in the current iteration.
  const concord::admm_iterate_t& iterate(int i) const { return iterates_[i]; }
  /// Offers an answer (validated); returns false if it is not for the current tick and iteration.
  bool accept(const concord::subsystem_solution_t& answer);
  bool all_answered() const;
  /// Whether the named solver has answered the current iteration.
  bool answered(const std::string& solver) const;
  /// Ends the current iteration (missing answers count as a timeout); returns true when ADMM goes
  /// on with another iteration, false when the tick is done (then call finish_tick).
  bool end_iteration(double round_trip_s);
  /// The command of the tick and its status/timing records.
  void finish_tick(double tick_time_s, concord::joint_command_t& command,
                   concord::admm_status_t& status, concord::mpc_timing_t& timing);

  const std::vector<std::string>& solvers() const { return scenario_.solvers; }
  int64_t tick() const { return tick_; }
  int iteration() const { return iteration_; }
  bool first_tick() const { return first_; }
  /// Solvers that never answered the current iteration.
  std::vector<std::string> missing() const;
  const rbd::Model& robot() const { return robot_; }
  const config::Scenario& scenario() const { return scenario_; }
  /// Forget all warm starts (e.g. the simulator was reset).
  void reset();

 private:
  /// With admm.shift_consensus_with_reference: z_k += (this tick's twist reference of stage k) -
  /// (the last tick's).
  void shift_consensus(const std::vector<solver::StageReference>& ref);
  void fill_iterates();
  config::Scenario scenario_;
  rbd::Model robot_;
  std::unique_ptr<ReferenceGenerator> references_;
  Admm admm_;
  std::vector<concord::admm_iterate_t> iterates_;
  std::vector<std::optional<concord::subsystem_solution_t>> answers_;
  std::vector<SubsystemAnswer> parsed_;
  int64_t tick_ = -1;
  int iteration_ = 0, planned_ = 1;
  bool first_ = true;
  std::vector<Vector6> last_ref_twist_;  ///< per stage, the last tick's base twist reference
  double sim_time_ = 0;
  int8_t stop_reason_ = concord::admm_status_t::STOP_CONVERGED;
  bool converged_ = false;
  int missing_answers_ = 0;
  std::vector<double> primal_, dual_, rho_, critical_, critical_cpu_, round_trip_;
  std::vector<double> solve_sum_, busy_sum_;
  double reference_time_ = 0, coordinator_time_ = 0;
  Eigen::VectorXd tau_, q_des_, v_des_;  // the last command, kept for joints whose solver failed
  bool have_command_ = false;
};

}  // namespace concord::coordinator
