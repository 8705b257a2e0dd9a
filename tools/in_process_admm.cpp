#include "tools/in_process_admm.hpp"

#include <chrono>
#include <cmath>

namespace concord::tools {

InProcessAdmm::InProcessAdmm(const config::Scenario& scenario) : coordinator_(scenario) {
  for (const auto& name : scenario.solvers) {
    problems_.push_back(std::make_unique<solver::OcpProblem>(scenario.config, name));
    solvers_.push_back(
        std::make_unique<solver::SubsystemSolver>(*problems_.back(), solver::SolverOptions{}));
  }
  answers_.resize(scenario.solvers.size());
}

const concord::joint_command_t& InProcessAdmm::tick(const simulator::PlantState& s, int64_t tick) {
  const auto t0 = std::chrono::steady_clock::now();
  const int nj = coordinator_.robot().num_joints();
  state_.tick = tick;
  state_.sim_time = s.time;
  for (int i = 0; i < 3; ++i) {
    state_.base_position[i] = s.q[i];
    state_.base_linear_velocity[i] = s.v[i];
    state_.base_angular_velocity[i] = s.v[3 + i];
  }
  for (int i = 0; i < 4; ++i) state_.base_quaternion[i] = s.q[3 + i];
  state_.num_joints = nj;
  state_.q.assign(s.q.data() + 7, s.q.data() + 7 + nj);
  state_.v.assign(s.v.data() + 6, s.v.data() + 6 + nj);
  state_.tau.assign(s.tau.data(), s.tau.data() + nj);
  state_.num_feet = static_cast<int>(s.contact.size());
  state_.contact.assign(s.contact.begin(), s.contact.end());
  coordinator_.begin_tick(state_);
  if (start_from_centralized_ && !started_) {
    const config::Scenario& sc = coordinator_.scenario();
    solver::OcpProblem whole(sc.config, "whole");
    solver::SubsystemSolver central(whole, solver::SolverOptions{});
    solver::apply_iterate(coordinator_.iterate(0), whole, solver::VectorX());
    central.set_max_iterations(300);
    central.solve();
    for (std::size_t i = 0; i < solvers_.size(); ++i)
      solvers_[i]->warm_start_from(problems_[i]->restrict_from(whole, central.x()));
  }
  started_ = true;
  bool more = true;
  while (more) {
    const auto ti = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < solvers_.size(); ++i) {
      const concord::admm_iterate_t& it = coordinator_.iterate(static_cast<int>(i));
      auto& sv = *solvers_[i];
      const solver::VectorX x_prev = sv.has_solution() ? sv.x() : solver::VectorX();
      const auto call = solver::apply_iterate(it, *problems_[i], x_prev);
      sv.set_max_iterations(call.max_ipopt_iterations);
      const auto t_solve = std::chrono::steady_clock::now();
      const solver::SolveResult r = sv.solve();
      if (!r.usable) sv.reset();
      solver::fill_solution(it, *problems_[i], sv, r, answers_[i]);
      answers_[i].receive_to_send =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_solve).count();
      answers_[i].receive_to_send_cpu = answers_[i].receive_to_send;  // one thread, one at a time
      coordinator_.accept(answers_[i]);
    }
    more = coordinator_.end_iteration(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - ti).count());
  }
  coordinator_.finish_tick(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), command_,
      status_, timing_);
  return command_;
}

LoopResult run_in_process_admm(
    InProcessAdmm& controller, simulator::MujocoPlant& plant, const LoopSettings& settings,
    const std::function<void(double, const simulator::PlantState&)>& trace) {
  const config::Scenario& sc = controller.coordinator().scenario();
  int64_t tick = 0;
  return run_loop(
      plant, sc.mpc_rate, sc.stand, sc.config.gait.base_height, settings,
      [&](const simulator::PlantState& s, simulator::JointCommand& out, double& tick_time) {
        const concord::joint_command_t& c = controller.tick(s, tick++);
        const int n = c.num_joints;
        out.tau_ff = Eigen::Map<const Eigen::VectorXd>(c.tau_ff.data(), n);
        out.q_des = Eigen::Map<const Eigen::VectorXd>(c.q_des.data(), n);
        out.v_des = Eigen::Map<const Eigen::VectorXd>(c.v_des.data(), n);
        out.kp = Eigen::Map<const Eigen::VectorXd>(c.kp.data(), n);
        out.kd = Eigen::Map<const Eigen::VectorXd>(c.kd.data(), n);
        out.damping = false;
        tick_time = controller.timing().tick_time;
        if (trace) trace(s.time, s);
        return controller.status().stop_reason < concord::admm_status_t::STOP_SOLVER_TIMEOUT;
      });
}

}  // namespace concord::tools
