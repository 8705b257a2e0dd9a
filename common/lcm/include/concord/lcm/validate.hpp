#pragma once

#include <optional>
#include <string>

#include <concord/joint_command_t.hpp>
#include <concord/robot_state_t.hpp>

namespace concord::lcmutil {

/// Tolerance on the norm of robot_state_t::base_quaternion: | |q| - 1 | must not exceed it.
inline constexpr double QUATERNION_NORM_TOLERANCE = 1e-6;

/// Checks a received robot state before it is used.
///
/// Returns std::nullopt when the message is usable, otherwise one message naming the first faulty
/// field and its value, e.g. "robot_state_t.q[3] is nan". Checked: num_joints == expected_joints
/// (any count when expected_joints < 0) and num_feet == expected_feet (any when < 0); counts not
/// negative; q, v, tau have num_joints entries and contact has num_feet; every double finite;
/// contact entries 0 or 1; base_quaternion of unit norm to QUATERNION_NORM_TOLERANCE. utime, seq
/// and tick are not checked here: seq is MessageFilter's business.
std::optional<std::string> validate(const concord::robot_state_t& msg, int expected_joints,
                                    int expected_feet = -1);

/// Checks a joint command before it is used (or published: the generated encode() reads num_joints
/// entries from every array whatever their size, so an unchecked command can read out of bounds).
///
/// Returns std::nullopt when the message is usable, otherwise one message naming the first faulty
/// field and its value. Checked: num_joints == expected_joints (any count when < 0); tau_ff, q_des,
/// v_des, kp, kd have num_joints entries; every value finite; kp, kd not negative; mode MODE_*.
std::optional<std::string> validate(const concord::joint_command_t& msg, int expected_joints);

}  // namespace concord::lcmutil
