#pragma once
// What the coordinator reports of one MPC tick besides the command: the ADMM residuals and stop
// reason (ADMM_STATUS) and where the time went (MPC_TIMING).

#include <cstdint>
#include <string>
#include <vector>

#include "common/control/robot_state.hpp"

namespace concord::control {

/// Why ADMM stopped in a tick (the values of admm_status_t's STOP_* constants).
enum class StopReason : std::int8_t {
  kConverged = 0,
  kIterationCap = 1,
  kTimeBudget = 2,
  kSolverTimeout = 3,  ///< a solver did not answer in time (fallback used)
  kSolverFailed = 4,   ///< a solver answered with an unusable iterate
};

struct TickRecord {
  std::int64_t tick = 0;
  int iterations = 0;  ///< ADMM iterations run
  double sim_time = 0;
  std::vector<std::string> subsystems;
  JointCommand command;
  // ADMM status, per completed iteration.
  std::vector<double> primal_residual, dual_residual, rho;
  bool converged = false;
  StopReason stop_reason = StopReason::kConverged;
  int missing_answers = 0;
  // Timing, s.
  double tick_time = 0, reference_time = 0, coordinator_time = 0;
  std::vector<double> solve_time, solver_busy_time;                ///< per subsystem
  std::vector<double> critical_compute, critical_cpu, round_trip;  ///< per iteration
};

}  // namespace concord::control
