#pragma once

/// @file
/// Checks of received (or about to be published) concord messages: counts against array sizes,
/// finite values, unit quaternions, booleans and constants. Each find_error() returns std::nullopt
/// when the message is usable, otherwise one message naming the first faulty field and its value,
/// e.g. "admm_iterate_t.base_position[5] has 2 entries, must have 3" or "robot_state_t.q[3] is
/// nan". Structure (counts and array sizes, at every nesting level) is checked before values, so a
/// message is never indexed beyond its arrays. They allocate nothing unless they fail, so they can
/// run on every message. utime, seq, run_id and tick are not checked: seq and run_id are
/// MessageFilter's business.
///
/// Check before publishing too: the generated encode() reads `count` entries from every array (and
/// row) whatever its size, so an unchecked message can read out of bounds.
///
/// Every find_error() also rejects a string field (or string array entry) with a NUL byte inside:
/// the generated encode() writes a string only up to its first NUL while getEncodedSize() counts
/// all of it, so such a message, decoded from a datagram, could not be published again as it is
/// (a shorter encoding in a longer, partly uninitialized buffer). test/fuzz found it.

#include <optional>
#include <string>

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/health_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/motion_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/sim_control_t.hpp>
#include <concord/subsystem_solution_t.hpp>

namespace concord::lcmutil {

/// Tolerance on the norm of every quaternion in a message: | |q| - 1 | must not exceed it.
inline constexpr double QUATERNION_NORM_TOLERANCE = 1e-6;

/// Checks a received robot state before it is used.
///
/// Checked: num_joints == expected_joints (any count when expected_joints < 0) and num_feet ==
/// expected_feet (any when < 0); counts not negative; q, v, tau have num_joints entries and contact
/// has num_feet; every double finite; contact entries 0 or 1; base_quaternion of unit norm to
/// QUATERNION_NORM_TOLERANCE; floor_contacts has num_floor_contacts entries; mode one of MODE_*,
/// floor_contact one of FLOOR_*.
std::optional<std::string> find_error(const concord::robot_state_t& msg, int expected_joints,
                                      int expected_feet = -1);

/// Checks a joint command before it is used or published.
///
/// Checked: num_joints == expected_joints (any count when < 0); tau_ff, q_des, v_des, kp, kd have
/// num_joints entries; every value finite; kp, kd not negative; mode MODE_* (also with
/// MODE_SAFE_STOP, whose arrays are not used).
std::optional<std::string> find_error(const concord::joint_command_t& msg, int expected_joints);

/// Checks an ADMM iterate (coordinator -> solver) before it is used or published.
///
/// Counts: num_stages, num_q, num_v, num_feet not negative and equal to expected_stages,
/// expected_q, expected_v, expected_feet (any count when the expected one is < 0). Sizes: q has
/// num_q entries, v num_v; base_position, base_quaternion, base_linear_velocity,
/// base_angular_velocity, nominal_force, contact, foot_position, z, y have num_stages rows;
/// num_intervals is num_stages - 1 (0 without stages) and wrench has num_intervals rows;
/// each row of base_position and of the two velocities has 3 entries, of base_quaternion 4, of z,
/// y, wrench 6, of contact num_feet; each foot_position[k] has num_feet rows of 3. Values: every
/// double finite (twist_weight included); iteration and max_ipopt_iterations not negative;
/// nominal_force, rho, sigma, twist_weight and time_budget not negative; contact entries 0 or 1;
/// every base_quaternion[k] of unit norm, and so is q[3..6] (q = [p, quat, joints]) when num_q
/// >= 7.
std::optional<std::string> find_error(const concord::admm_iterate_t& msg, int expected_stages = -1,
                                      int expected_q = -1, int expected_v = -1,
                                      int expected_feet = -1);

/// Checks a subsystem's solution (solver -> coordinator) before it is used or published.
///
/// Counts: num_stages == expected_stages and num_joints == expected_joints (any when < 0), neither
/// negative. Sizes: base_twist and base_pose have num_stages rows of 6 and 7 entries;
/// num_intervals is num_stages - 1 (0 without stages) and free_twist, mobility, wrench have
/// num_intervals rows of 6, 21 and 6 entries; joint_index, tau, q_next, v_next have num_joints
/// entries; q_plan and v_plan num_stages rows, tau_plan num_intervals rows, of num_joints entries.
/// Values: every double finite (also when usable is 0: a solver answering with a failed iterate
/// must still send finite numbers, e.g. zeros); iteration and ipopt_iterations not negative; usable
/// 0 or 1; max_dynamics_residual, solve_time, eval_time, receive_to_send not negative; the
/// quaternion base_pose[k][3..6] of unit norm; joint_index entries not negative and all different.
/// status is not checked (any Ipopt ApplicationReturnStatus).
std::optional<std::string> find_error(const concord::subsystem_solution_t& msg,
                                      int expected_stages = -1, int expected_joints = -1);

/// Checks an ADMM status (coordinator -> log).
///
/// Counts: num_subsystems and num_iterations not negative; subsystems has num_subsystems entries;
/// primal_residual, dual_residual, rho have num_iterations. Values: iteration, missing_answers,
/// dropped_messages not negative; residuals and rho finite and not negative; converged 0 or 1;
/// stop_reason one of STOP_*.
std::optional<std::string> find_error(const concord::admm_status_t& msg);

/// Checks the timings of an MPC tick (coordinator -> log).
///
/// Counts: num_subsystems and num_iterations not negative; subsystems, solve_time,
/// solver_busy_time have num_subsystems entries; critical_compute and round_trip num_iterations.
/// Values: iteration not negative; sim_time finite; every duration (tick_time, reference_time,
/// coordinator_time and the four arrays) finite and not negative.
std::optional<std::string> find_error(const concord::mpc_timing_t& msg);

/// Checks a health message: sim_time finite, kind one of KIND_*.
std::optional<std::string> find_error(const concord::health_t& msg);

/// Checks a simulator control message.
///
/// Checked: action one of ACTION_*; force and duration finite; duration not negative for
/// ACTION_PUSH (a reset ignores it). keyframe is not checked (empty means "stand").
std::optional<std::string> find_error(const concord::sim_control_t& msg);

/// Checks a motion command.
///
/// Checked: every double finite; |forward|, |lateral| <= 2 m/s, |yaw_rate| <= 3 rad/s, |roll|,
/// |pitch| <= 0.8 rad, 0 <= trunk_height <= 1 m; stop 0 or 1; sim_time and deadman_timeout not
/// negative.
std::optional<std::string> find_error(const concord::motion_command_t& msg);

}  // namespace concord::lcmutil
