#pragma once
// One subsystem's MPC in one process: gait and references, the OCP, its Ipopt solver, and the
// joint command from the solution. With the whole robot as the subsystem it is the centralized
// whole-body MPC; the in-process closed loop (tools/closed_loop, the tests) drives it directly.

#include <memory>
#include <string>

#include "coordinator/gait.hpp"
#include "solver/ipopt_solver.hpp"

namespace concord::coordinator {

struct MpcSettings {
  std::string subsystem = "whole";
  solver::SolverOptions solver;    ///< per tick (one iteration by default)
  int first_tick_iterations = 50;  ///< the first tick starts cold and converges
  int threads = 1;                 ///< OpenMP threads evaluating the stages
};

/// What the robot applies until the next tick: tau = tau_ff + kp (q_des - q) + kd (v_des - v).
struct Command {
  VectorX tau_ff, q_des, v_des, kp, kd;
};

struct TickInfo {
  solver::SolveResult solve;
  bool fallback = false;  ///< the solve was unusable: the previous command was kept
};

class MpcController {
 public:
  MpcController(const config::Config& config, const MpcSettings& settings);
  /// One control tick at time t from the measured whole-robot state (q: nq, v: nv).
  Command tick(double t, const VectorX& q, const VectorX& v, TickInfo* info = nullptr);
  ReferenceGenerator& references() { return *references_; }
  solver::OcpProblem& problem() { return *problem_; }
  solver::SubsystemSolver& solver() { return *solver_; }
  const rbd::Model& robot() const { return robot_; }

 private:
  config::Config config_;
  MpcSettings settings_;
  rbd::Model robot_;
  std::unique_ptr<ReferenceGenerator> references_;
  std::unique_ptr<solver::OcpProblem> problem_;
  std::unique_ptr<solver::SubsystemSolver> solver_;
  Command last_;
  bool first_ = true;
};

}  // namespace concord::coordinator
