#pragma once

// Messages with fixed-seed random contents, shared by the LCM tests.

#include <cmath>
#include <cstdint>
#include <random>

#include <concord/joint_command_t.hpp>
#include <concord/robot_state_t.hpp>

namespace concord::test {

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A valid robot state with num_joints joints and num_feet feet (unit quaternion, finite values).
inline concord::robot_state_t random_robot_state(std::mt19937_64& rng, int num_joints,
                                                 int num_feet) {
  concord::robot_state_t msg;
  msg.utime = static_cast<std::int64_t>(rng() >> 1);
  msg.seq = static_cast<std::int64_t>(rng() >> 1);
  msg.tick = static_cast<std::int64_t>(rng() >> 1);
  msg.sim_time = uniform(rng, 0.0, 100.0);
  double norm2 = 0.0;
  for (int i = 0; i < 4; ++i) {
    msg.base_quaternion[i] = uniform(rng, -1.0, 1.0);
    norm2 += msg.base_quaternion[i] * msg.base_quaternion[i];
  }
  for (int i = 0; i < 4; ++i) {
    msg.base_quaternion[i] /= std::sqrt(norm2);
  }
  for (int i = 0; i < 3; ++i) {
    msg.base_position[i] = uniform(rng, -10.0, 10.0);
    msg.base_linear_velocity[i] = uniform(rng, -2.0, 2.0);
    msg.base_angular_velocity[i] = uniform(rng, -5.0, 5.0);
  }
  msg.num_joints = num_joints;
  msg.q.resize(num_joints);
  msg.v.resize(num_joints);
  msg.tau.resize(num_joints);
  for (int i = 0; i < num_joints; ++i) {
    msg.q[i] = uniform(rng, -3.0, 3.0);
    msg.v[i] = uniform(rng, -20.0, 20.0);
    msg.tau[i] = uniform(rng, -40.0, 40.0);
  }
  msg.num_feet = num_feet;
  msg.contact.resize(num_feet);
  for (int i = 0; i < num_feet; ++i) {
    msg.contact[i] = static_cast<std::int8_t>(rng() & 1);
  }
  return msg;
}

/// A valid joint command with num_joints joints (non-negative gains, MODE_NORMAL or MODE_DAMPING).
inline concord::joint_command_t random_joint_command(std::mt19937_64& rng, int num_joints) {
  concord::joint_command_t msg;
  msg.utime = static_cast<std::int64_t>(rng() >> 1);
  msg.seq = static_cast<std::int64_t>(rng() >> 1);
  msg.tick = static_cast<std::int64_t>(rng() >> 1);
  msg.num_joints = num_joints;
  msg.tau_ff.resize(num_joints);
  msg.q_des.resize(num_joints);
  msg.v_des.resize(num_joints);
  msg.kp.resize(num_joints);
  msg.kd.resize(num_joints);
  for (int i = 0; i < num_joints; ++i) {
    msg.tau_ff[i] = uniform(rng, -40.0, 40.0);
    msg.q_des[i] = uniform(rng, -3.0, 3.0);
    msg.v_des[i] = uniform(rng, -20.0, 20.0);
    msg.kp[i] = uniform(rng, 0.0, 100.0);
    msg.kd[i] = uniform(rng, 0.0, 10.0);
  }
  msg.mode =
      (rng() & 1) ? concord::joint_command_t::MODE_DAMPING : concord::joint_command_t::MODE_NORMAL;
  return msg;
}

}  // namespace concord::test
