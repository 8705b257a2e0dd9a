#pragma once
// What the coordinator sends one subsystem's solver for one ADMM iteration, and what the solver
// answers (docs/admm.md, docs/architecture.md), as plain Eigen data. Over LCM they travel as
// admm_iterate_t and subsystem_solution_t (common/messages); in one process they are passed as
// they are.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "common/control/stage_reference.hpp"

namespace concord::control {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector7 = Eigen::Matrix<double, 7, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// The ADMM terms of one subsystem's cost (all zero for the centralized problem).
struct AdmmInputs {
  double rho = 0;                          ///< consensus penalty
  double sigma = 0;                        ///< proximal weight
  Vector6 twist_weight = Vector6::Ones();  ///< diagonal weight of the base twist in the norms
  std::vector<Vector6> z;                  ///< N + 1: consensus twist target (stage 0 unused)
  std::vector<Vector6> y;                  ///< N + 1: this subsystem's scaled dual
  /// N: target of the interface wrench F_k (base frame, [force; torque]); F_k is a variable with
  /// the cost wrench_weight/2 ||F_k - wrench_k||^2 (a large weight pins it, docs/admm.md).
  std::vector<Vector6> wrench;
  double wrench_weight = 1e6;
};

/// One iterate for one subsystem.
struct AdmmIterate {
  std::int64_t tick = 0;
  int iteration = 0;  ///< ADMM iteration within the tick, from 0
  std::string subsystem;
  double sim_time = 0;   ///< s, the time of the measured state
  Eigen::VectorXd q, v;  ///< the whole robot's measured state (RobotState conventions)
  std::vector<StageReference> reference;  ///< N + 1
  AdmmInputs admm;
  int max_ipopt_iterations = 1;   ///< for this call (1 in steady state)
  int cold_ipopt_iterations = 1;  ///< at least this many when the solver has no warm start
  double time_budget = 0;         ///< s, 0 = none
};

/// One subsystem's answer to one iterate.
struct SubsystemSolution {
  std::int64_t tick = 0;
  int iteration = 0;
  std::string subsystem;
  int status = 0;  ///< Ipopt::ApplicationReturnStatus
  int ipopt_iterations = 0;
  bool usable = false;      ///< the iterate is finite and may be applied
  bool cold_start = false;  ///< the call started without a warm start (a new or restarted solver)
  double cost = 0;
  double max_dynamics_residual = 0;
  double solve_time = 0;            ///< s, wall clock of the Ipopt call
  double eval_time = 0;             ///< s, of which model and derivative evaluation
  double receive_to_send = 0;       ///< s, from receiving the iterate to sending the answer
  double receive_to_send_cpu = 0;   ///< s, the solver's CPU time over the same span
  std::vector<Vector6> base_twist;  ///< N + 1, base frame
  std::vector<Vector7> base_pose;   ///< N + 1, [p (m, world), unit quaternion (w, x, y, z)]
  std::vector<Vector6> free_twist;  ///< N, the stage k+1 twist without the interface wrench
  std::vector<Matrix6> mobility;    ///< N, J_F M^-1 J_F^T (symmetric)
  std::vector<Vector6> wrench;      ///< N, the interface wrench F_k of the iterate (zero without)
  std::vector<int> joint_index;     ///< this subsystem's joints in the whole robot's order
  Eigen::VectorXd tau;              ///< N m, stage-0 torques
  Eigen::VectorXd q_next, v_next;   ///< rad, rad/s: predicted stage-1 joint positions, velocities
  /// The joints' plan: N + 1 stages of positions and velocities, N of torques (tau, q_next and
  /// v_next are its stage 0 and 1).
  std::vector<Eigen::VectorXd> q_plan, v_plan, tau_plan;
};

}  // namespace concord::control
