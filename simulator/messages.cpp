#include "simulator/messages.hpp"

#include <chrono>

namespace concord::simulator {

namespace {
Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
}  // namespace

concord::robot_state_t to_message(const PlantState& state, std::int64_t tick, std::int64_t seq,
                                  std::int64_t utime) {
  concord::robot_state_t msg;
  msg.utime = utime;
  msg.seq = seq;
  msg.tick = tick;
  msg.sim_time = state.time;
  for (int k = 0; k < 3; ++k) msg.base_position[k] = state.q[k];
  for (int k = 0; k < 4; ++k) msg.base_quaternion[k] = state.q[3 + k];
  for (int k = 0; k < 3; ++k) {
    msg.base_linear_velocity[k] = state.v[k];
    msg.base_angular_velocity[k] = state.v[3 + k];
  }
  const int n = static_cast<int>(state.q.size()) - 7;
  msg.num_joints = n;
  msg.q.assign(state.q.data() + 7, state.q.data() + 7 + n);
  msg.v.assign(state.v.data() + 6, state.v.data() + 6 + n);
  msg.tau.assign(state.tau.data(), state.tau.data() + state.tau.size());
  msg.num_feet = static_cast<int>(state.contact.size());
  msg.contact.resize(state.contact.size());
  for (std::size_t f = 0; f < state.contact.size(); ++f) msg.contact[f] = state.contact[f] ? 1 : 0;
  return msg;
}

JointCommand from_message(const concord::joint_command_t& msg) {
  JointCommand c;
  c.tau_ff = to_vector(msg.tau_ff);
  c.q_des = to_vector(msg.q_des);
  c.v_des = to_vector(msg.v_des);
  c.kp = to_vector(msg.kp);
  c.kd = to_vector(msg.kd);
  c.damping = msg.mode == concord::joint_command_t::MODE_DAMPING;
  return c;
}

std::int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace concord::simulator
