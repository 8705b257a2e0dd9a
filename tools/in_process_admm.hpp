#pragma once
// The coordinator and every subsystem solver of a scenario in one process, exchanging the real LCM
// message types by value (no transport), on the MuJoCo plant: the ADMM logic tested without
// processes. Solvers run one after the other, so times here are sums, not the parallel tick.

#include <memory>
#include <vector>

#include "coordinator/coordinator.hpp"
#include "simulator/mujoco_plant.hpp"
#include "solver/iterate_io.hpp"
#include "tools/in_process_loop.hpp"

namespace concord::tools {

class InProcessAdmm {
 public:
  explicit InProcessAdmm(const config::Scenario& scenario);
  /// Diagnostic: on the first tick, start every subsystem from the centralized solution.
  void start_from_centralized(bool on) { start_from_centralized_ = on; }
  /// One MPC tick from the plant's state; returns the command the coordinator published.
  const concord::joint_command_t& tick(const simulator::PlantState& s, int64_t tick);
  coordinator::Coordinator& coordinator() { return coordinator_; }
  const concord::admm_status_t& status() const { return status_; }
  const concord::mpc_timing_t& timing() const { return timing_; }
  /// The last answer of solver i.
  const concord::subsystem_solution_t& answer(int i) const { return answers_[i]; }
  solver::OcpProblem& problem(int i) { return *problems_[i]; }
  solver::SubsystemSolver& solver(int i) { return *solvers_[i]; }
  int num_solvers() const { return static_cast<int>(solvers_.size()); }

 private:
  coordinator::Coordinator coordinator_;
  std::vector<std::unique_ptr<solver::OcpProblem>> problems_;
  std::vector<std::unique_ptr<solver::SubsystemSolver>> solvers_;
  std::vector<concord::subsystem_solution_t> answers_;
  concord::robot_state_t state_;
  concord::joint_command_t command_;
  concord::admm_status_t status_;
  concord::mpc_timing_t timing_;
  bool start_from_centralized_ = false, started_ = false;
};

/// The closed loop of LoopSettings with an InProcessAdmm as the controller (speed and stand come
/// from the scenario, not the settings).
LoopResult run_in_process_admm(
    InProcessAdmm& controller, simulator::MujocoPlant& plant, const LoopSettings& settings,
    const std::function<void(double, const simulator::PlantState&)>& trace = {});

}  // namespace concord::tools
