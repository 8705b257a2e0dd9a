// A solver that stops answering: the coordinator of the distributed quadruped finishes the tick
// with its defined fallback (the silent subsystem's joints keep their previous command, the others
// get their new one), reports it (STOP_SOLVER_TIMEOUT, missing_answers, the solver named), and the
// next tick starts ADMM cold and runs normally again once the solver is back. Real Ipopt solves, no
// processes (the process-level counterpart is test_launch_realtime_solver_death).
#include <gtest/gtest.h>

#include <cmath>

#include "common/config/scenario.hpp"
#include "coordinator/coordinator.hpp"
#include "solver/ipopt_solver.hpp"
#include "solver/iterate_io.hpp"

namespace concord {
namespace {

class CoordinatorFallback : public ::testing::Test {
 protected:
  CoordinatorFallback()
      : scenario_(config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                        "/scenarios/quadruped_trot_distributed.yaml")),
        coord_(scenario_) {
    for (const auto& name : scenario_.solvers) {
      problems_.push_back(std::make_unique<solver::OcpProblem>(scenario_.config, name));
      solvers_.push_back(
          std::make_unique<solver::SubsystemSolver>(*problems_.back(), solver::SolverOptions{}));
    }
    // Standing at the nominal posture.
    const rbd::Model& robot = coord_.robot();
    const int nj = robot.num_joints();
    state_.base_position[2] = scenario_.config.gait.base_height;
    state_.base_quaternion[0] = 1.0;
    state_.num_joints = nj;
    for (const auto& j : robot.joint_names())
      state_.q.push_back(scenario_.config.robot.nominal_joints.at(j));
    state_.v.assign(nj, 0.0);
    state_.tau.assign(nj, 0.0);
    state_.num_feet = static_cast<int>(scenario_.config.robot.feet.size());
    state_.contact.assign(state_.num_feet, 1);
  }

  /// One tick in which only the solvers flagged in `answering` answer.
  void tick(int64_t n, const std::vector<bool>& answering) {
    state_.tick = n;
    state_.sim_time = 0.01 * static_cast<double>(n);
    coord_.begin_tick(state_);
    bool more = true;
    while (more) {
      for (std::size_t i = 0; i < solvers_.size(); ++i) {
        if (!answering[i]) continue;
        const concord::admm_iterate_t& it = coord_.iterate(static_cast<int>(i));
        auto& sv = *solvers_[i];
        const solver::VectorX x_prev = sv.has_solution() ? sv.x() : solver::VectorX();
        const auto call = solver::apply_iterate(it, *problems_[i], x_prev);
        sv.set_max_iterations(call.max_ipopt_iterations);
        const solver::SolveResult r = sv.solve();
        concord::subsystem_solution_t answer;
        solver::fill_solution(it, *problems_[i], sv, r, answer);
        EXPECT_TRUE(coord_.accept(answer));
      }
      if (!coord_.all_answered()) missing_ = coord_.missing();
      more = coord_.end_iteration(1e-3);
    }
    coord_.finish_tick(1e-3, command_, status_, timing_);
  }

  config::Scenario scenario_;
  coordinator::Coordinator coord_;
  std::vector<std::unique_ptr<solver::OcpProblem>> problems_;
  std::vector<std::unique_ptr<solver::SubsystemSolver>> solvers_;
  concord::robot_state_t state_;
  concord::joint_command_t command_;
  concord::admm_status_t status_;
  concord::mpc_timing_t timing_;
  std::vector<std::string> missing_;
};

TEST_F(CoordinatorFallback, SilentSolverKeepsItsJointsAndIsReported) {
  ASSERT_EQ(scenario_.solvers, (std::vector<std::string>{"front", "hind"}));
  tick(0, {true, true});
  ASSERT_EQ(status_.stop_reason, concord::admm_status_t::STOP_ITERATION_CAP);
  tick(1, {true, true});
  const concord::joint_command_t before = command_;

  // The hind solver is silent; the front one answers a different state.
  state_.q[0] += 0.05;
  tick(2, {true, false});
  EXPECT_EQ(status_.stop_reason, concord::admm_status_t::STOP_SOLVER_TIMEOUT);
  EXPECT_EQ(status_.missing_answers, 1);
  EXPECT_EQ(missing_, (std::vector<std::string>{"hind"}));
  EXPECT_EQ(command_.tick, 2);
  EXPECT_EQ(command_.mode, concord::joint_command_t::MODE_NORMAL);
  const auto& hind = problems_[1]->robot_joint_index();
  const auto& front = problems_[0]->robot_joint_index();
  for (const int j : hind) {
    EXPECT_EQ(command_.tau_ff[j], before.tau_ff[j]) << j;
    EXPECT_EQ(command_.q_des[j], before.q_des[j]) << j;
  }
  double front_change = 0;
  for (const int j : front) front_change += std::abs(command_.tau_ff[j] - before.tau_ff[j]);
  EXPECT_GT(front_change, 0.0);  // the answering subsystem's joints did get their new command
  for (std::size_t j = 0; j < command_.tau_ff.size(); ++j)
    EXPECT_TRUE(std::isfinite(command_.tau_ff[j])) << j;

  // Back: the next tick runs ADMM again (cold duals) and finishes normally.
  tick(3, {true, true});
  EXPECT_EQ(status_.stop_reason, concord::admm_status_t::STOP_ITERATION_CAP);
  EXPECT_EQ(status_.missing_answers, 0);
  EXPECT_EQ(status_.num_iterations, 1);
}

}  // namespace
}  // namespace concord
