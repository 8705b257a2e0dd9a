#include "coordinator/mpc_controller.hpp"

namespace concord::coordinator {

MpcController::MpcController(const config::Config& config, const MpcSettings& settings)
    : config_(config),
      settings_(settings),
      robot_(rbd::build_model(config.robot.urdf, {{}, 1.0, config.robot.feet})) {
  references_ = std::make_unique<ReferenceGenerator>(config_, robot_);
  problem_ = std::make_unique<solver::OcpProblem>(config_, settings.subsystem, settings.threads);
  if (problem_->model().nv != robot_.nv) {
    throw std::invalid_argument("MpcController drives one subsystem that is the whole robot; '" +
                                settings.subsystem + "' is not");
  }
  solver_ = std::make_unique<solver::SubsystemSolver>(*problem_, settings.solver);
  const int nj = robot_.num_joints();
  last_.tau_ff.setZero(nj);
  last_.q_des.setZero(nj);
  last_.v_des.setZero(nj);
  last_.kp.setConstant(nj, config.control.kp);
  last_.kd.setConstant(nj, config.control.kd);
}

Command MpcController::tick(double t, const VectorX& q, const VectorX& v, TickInfo* info) {
  problem_->set_initial_state(q, v);
  problem_->set_reference(references_->make(t, q, v));
  if (first_) {
    solver_->set_max_iterations(settings_.first_tick_iterations);
    last_.q_des = q.tail(robot_.num_joints());
  }
  const solver::SolveResult r = solver_->solve();
  if (first_) solver_->set_max_iterations(settings_.solver.max_iterations);
  first_ = false;
  TickInfo ti;
  ti.solve = r;
  if (r.usable) {
    const VectorX& x = solver_->x();
    const int nj = robot_.num_joints();
    last_.tau_ff = x.segment(problem_->idx_tau(0), nj);
    last_.q_des = x.segment(problem_->idx_q(1) + 7, nj);
    last_.v_des = x.segment(problem_->idx_v(1) + 6, nj);
  } else {
    ti.fallback = true;  // keep the previous command; the solver restarts cold next tick
    solver_->reset();
  }
  if (info) *info = ti;
  return last_;
}

}  // namespace concord::coordinator
