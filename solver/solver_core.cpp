#include "solver/solver_core.hpp"

#include <cstdio>

#include "common/clock/clock.hpp"

namespace concord::solver {

void CallTotals::add(const SolveResult& r, const KktFactorCacheStats& before,
                     const KktFactorCacheStats& after) {
  ++calls;
  wall += r.wall_time;
  eval += r.eval_time;
  points += r.evaluations;
  factorizations += after.factorizations - before.factorizations;
  factor += after.factorize_seconds - before.factorize_seconds;
  backsolve += after.solve_seconds - before.solve_seconds;
}

std::string CallTotals::summary() const {
  const double n = calls > 0 ? static_cast<double>(calls) : 1.0;
  char text[400];
  const int used =
      std::snprintf(text, sizeof text,
                    "%ld one-iteration calls, mean %.2f ms = evaluation %.2f ms (%.2f points) + ",
                    calls, 1e3 * wall / n, 1e3 * eval / n, static_cast<double>(points) / n);
  const std::size_t at = used > 0 ? static_cast<std::size_t>(used) : 0;
  if (factorizations == 0) {  // Ipopt's own MUMPS interface: its factorization not timed apart
    std::snprintf(text + at, sizeof text - at, "Ipopt and MUMPS %.2f ms", 1e3 * (wall - eval) / n);
  } else {
    std::snprintf(text + at, sizeof text - at,
                  "KKT factorization %.2f + back-solves %.2f + Ipopt's own work %.2f ms",
                  1e3 * factor / n, 1e3 * backsolve / n,
                  1e3 * (wall - eval - factor - backsolve) / n);
  }
  return text;
}

SolverCore::SolverCore(const config::Config& config, const std::string& subsystem,
                       const SolverOptions& options, int threads)
    : subsystem_(subsystem),
      problem_(std::make_unique<OcpProblem>(config, subsystem, threads)),
      solver_(std::make_unique<SubsystemSolver>(*problem_, options)) {
  const rbd::Model robot = rbd::build_model(config.robot.urdf, {{}, 1.0, config.robot.feet});
  robot_nq_ = robot.nq;
  robot_nv_ = robot.nv;
}

void SolverCore::reset() {
  solver_->reset();
  warm_ = false;
}

void SolverCore::apply(const control::AdmmIterate& it) {
  OcpProblem& p = *problem_;
  p.state_from_robot(it.q.data(), it.v.data(), q_, v_);
  p.set_initial_state(q_, v_);
  p.set_reference(it.reference);
  AdmmTerms& a = solver_->admm();
  static_cast<control::AdmmInputs&>(a) = it.admm;
  if (solver_->has_solution() && solver_->x().size() == a.x_prev.size()) a.x_prev = solver_->x();
}

const control::SubsystemSolution& SolverCore::solve(const control::AdmmIterate& it) {
  const auto t0 = clock::Steady::now();
  const double cpu0 = clock::process_cpu_seconds();
  if (answered_ > 0 && it.tick == answer_.tick && it.iteration == answer_.iteration) {
    // A re-send (the answer was lost): the same answer again; solving again would move the warm
    // start and answer something else.
    ++repeats_;
    answer_.receive_to_send = clock::seconds_since(t0);
    answer_.receive_to_send_cpu = std::max(0.0, clock::process_cpu_seconds() - cpu0);
    return answer_;
  }
  if (it.tick < last_tick_) reset();  // a new coordinator (or a reset) starts its ticks again
  last_tick_ = it.tick;
  const bool cold = !warm_;
  apply(it);
  const int iterations =
      std::max({1, it.max_ipopt_iterations, cold ? it.cold_ipopt_iterations : 0});
  solver_->set_max_iterations(iterations);
  solver_->set_time_budget(it.time_budget);
  const KktFactorCacheStats before = solver_->kkt_cache_stats();
  result_ = solver_->solve();
  if (iterations == 1) one_iteration_.add(result_, before, solver_->kkt_cache_stats());
  fill_solution(it);
  answer_.cold_start = cold;
  warm_ = result_.usable;
  if (!result_.usable) reset();  // the answer says so; the next call starts cold
  ++answered_;
  answer_.receive_to_send = clock::seconds_since(t0);
  answer_.receive_to_send_cpu = std::max(0.0, clock::process_cpu_seconds() - cpu0);
  return answer_;
}

void solution_terms(const OcpProblem& p, const VectorX& x, control::SubsystemSolution& a) {
  const int N = p.num_stages();
  a.base_twist.resize(N + 1);
  a.base_pose.resize(N + 1);
  a.free_twist.resize(N);
  a.mobility.resize(N);
  a.wrench.resize(N);
  for (int k = 0; k <= N; ++k) {
    a.base_twist[k] = x.segment<6>(p.idx_v(k));
    a.base_pose[k] = x.segment<7>(p.idx_q(k));
    a.base_pose[k].tail<4>().normalize();
    if (k == N) break;
    p.interface_terms(x.data(), k, a.free_twist[k], a.mobility[k]);
    a.wrench[k] = p.has_interface() ? Vector6(x.segment<6>(p.idx_wrench(k))) : Vector6::Zero();
  }
  const int nj = p.model().num_joints();
  a.joint_index = p.robot_joint_index();
  a.tau = x.segment(p.idx_tau(0), nj);
  a.q_next = x.segment(p.idx_joint_q(1, 0), nj);
  a.v_next = x.segment(p.idx_joint_v(1, 0), nj);
  a.q_plan.resize(N + 1);
  a.v_plan.resize(N + 1);
  a.tau_plan.resize(N);
  for (int k = 0; k <= N; ++k) {
    a.q_plan[k] = x.segment(p.idx_joint_q(k, 0), nj);
    a.v_plan[k] = x.segment(p.idx_joint_v(k, 0), nj);
    if (k < N) a.tau_plan[k] = x.segment(p.idx_tau(k), nj);
  }
}

void SolverCore::fill_solution(const control::AdmmIterate& it) {
  control::SubsystemSolution& a = answer_;
  a.tick = it.tick;
  a.iteration = it.iteration;
  a.subsystem = it.subsystem;
  a.status = result_.status;
  a.ipopt_iterations = result_.iterations;
  a.usable = result_.usable;
  a.cost = result_.cost;
  a.max_dynamics_residual = result_.max_dynamics_residual;
  a.solve_time = result_.wall_time;
  a.eval_time = result_.eval_time;
  solution_terms(*problem_, solver_->x(), a);
}

}  // namespace concord::solver
