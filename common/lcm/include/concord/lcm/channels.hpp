#pragma once

/// @file
/// The LCM channel names of concord, in one place: use these constants, never string literals.

namespace concord::channels {

/// robot_state_t, simulator -> coordinator, at the control rate.
inline constexpr const char* ROBOT_STATE = "ROBOT_STATE";
/// joint_command_t, coordinator -> simulator, one per MPC tick.
inline constexpr const char* JOINT_COMMAND = "JOINT_COMMAND";
/// ADMM iterate, coordinator -> solvers, one per ADMM iteration.
inline constexpr const char* ADMM_ITERATE = "ADMM_ITERATE";
/// Subsystem solution, solvers -> coordinator, one per solver and ADMM iteration.
inline constexpr const char* SUBSYSTEM_SOLUTION = "SUBSYSTEM_SOLUTION";
/// ADMM residuals and penalties, coordinator -> log.
inline constexpr const char* ADMM_STATUS = "ADMM_STATUS";
/// Timings of the MPC tick and of each solve, coordinator and solvers -> log.
inline constexpr const char* MPC_TIMING = "MPC_TIMING";

}  // namespace concord::channels
