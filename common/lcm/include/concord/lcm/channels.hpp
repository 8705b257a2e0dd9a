#pragma once

/// @file
/// The LCM channel names of concord, in one place: use these constants, never string literals.

#include <cctype>
#include <string>

namespace concord::channels {

/// robot_state_t, simulator -> coordinator, at the control rate.
inline constexpr const char* ROBOT_STATE = "ROBOT_STATE";
/// joint_command_t, coordinator -> simulator, one per MPC tick.
inline constexpr const char* JOINT_COMMAND = "JOINT_COMMAND";
/// admm_iterate_t, coordinator -> solvers, one per solver and ADMM iteration; each solver listens
/// on its own channel, admm_iterate(subsystem).
inline constexpr const char* ADMM_ITERATE = "ADMM_ITERATE";
/// subsystem_solution_t, solvers -> coordinator, on subsystem_solution(subsystem).
inline constexpr const char* SUBSYSTEM_SOLUTION = "SUBSYSTEM_SOLUTION";
/// sim_control_t, anyone -> simulator: reset and push.
inline constexpr const char* SIM_CONTROL = "SIM_CONTROL";
/// motion_command_t, a user or tool -> coordinator: what the robot is asked to do.
inline constexpr const char* MOTION_COMMAND = "MOTION_COMMAND";
/// motion_command_t, coordinator -> log: the command it follows, each time that changes.
inline constexpr const char* MOTION_COMMAND_ACTIVE = "MOTION_COMMAND_ACTIVE";
/// ADMM residuals and penalties, coordinator -> log.
inline constexpr const char* ADMM_STATUS = "ADMM_STATUS";
/// Timings of the MPC tick and of each solve, coordinator and solvers -> log.
inline constexpr const char* MPC_TIMING = "MPC_TIMING";
/// health_t, simulator and coordinator -> log and people: every fault and recovery as it happens.
inline constexpr const char* HEALTH = "HEALTH";

namespace detail {
inline std::string suffixed(const char* base, const std::string& subsystem) {
  std::string name = std::string(base) + "_";
  for (char c : subsystem) name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}
}  // namespace detail

/// The channel of the iterates for one subsystem, e.g. "ADMM_ITERATE_FRONT".
inline std::string admm_iterate(const std::string& subsystem) {
  return detail::suffixed(ADMM_ITERATE, subsystem);
}
/// The channel of one subsystem's solutions, e.g. "SUBSYSTEM_SOLUTION_FRONT".
inline std::string subsystem_solution(const std::string& subsystem) {
  return detail::suffixed(SUBSYSTEM_SOLUTION, subsystem);
}

}  // namespace concord::channels
