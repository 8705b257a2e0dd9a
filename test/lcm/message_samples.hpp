#pragma once

// Messages with fixed-seed random contents, shared by the LCM tests.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/sim_control_t.hpp>
#include <concord/subsystem_solution_t.hpp>

namespace concord::test {

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// Realistic sizes: the quadruped's N + 1 = 16 stages, 4 feet, nq = 19, nv = 18, 12 joints.
inline constexpr int kSampleStages = 16;
inline constexpr int kSampleFeet = 4;
inline constexpr int kSampleQ = 19;
inline constexpr int kSampleV = 18;
inline constexpr int kSampleJoints = 12;

/// A random unit quaternion written to out[0..3].
inline void random_unit_quaternion(std::mt19937_64& rng, double* out) {
  double norm2 = 0.0;
  for (int i = 0; i < 4; ++i) {
    out[i] = uniform(rng, -1.0, 1.0);
    norm2 += out[i] * out[i];
  }
  for (int i = 0; i < 4; ++i) {
    out[i] /= std::sqrt(norm2);
  }
}

inline std::vector<double> random_vector(std::mt19937_64& rng, int n, double lo, double hi) {
  std::vector<double> values(static_cast<std::size_t>(n));
  for (double& value : values) {
    value = uniform(rng, lo, hi);
  }
  return values;
}

inline std::vector<std::vector<double>> random_rows(std::mt19937_64& rng, int rows, int cols,
                                                    double lo, double hi) {
  std::vector<std::vector<double>> values(static_cast<std::size_t>(rows));
  for (auto& row : values) {
    row = random_vector(rng, cols, lo, hi);
  }
  return values;
}

inline std::string random_subsystem(std::mt19937_64& rng) {
  static const char* const kNames[] = {"front", "back", "arm", "whole"};
  return kNames[rng() % 4];
}

/// The run id of every sample (all bytes distinct: a byte-order slip shows in a round trip).
inline constexpr std::int64_t kSampleRunId = 0x0123456789abcdef;

inline std::int64_t random_int64(std::mt19937_64& rng) {
  return static_cast<std::int64_t>(rng() >> 1);
}

/// A valid robot state with num_joints joints and num_feet feet (unit quaternion, finite values).
inline concord::robot_state_t random_robot_state(std::mt19937_64& rng, int num_joints,
                                                 int num_feet) {
  concord::robot_state_t msg;
  msg.utime = static_cast<std::int64_t>(rng() >> 1);
  msg.seq = static_cast<std::int64_t>(rng() >> 1);
  msg.run_id = kSampleRunId;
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
  msg.mode = static_cast<std::int8_t>(rng() % 4);
  msg.floor_contact = static_cast<std::int8_t>(rng() % 3);
  msg.num_floor_contacts = static_cast<int>(rng() % 3);
  for (int i = 0; i < msg.num_floor_contacts; ++i)
    msg.floor_contacts.push_back("geom_" + std::to_string(i));
  return msg;
}

/// A valid joint command with num_joints joints (non-negative gains, MODE_NORMAL or MODE_DAMPING).
inline concord::joint_command_t random_joint_command(std::mt19937_64& rng, int num_joints) {
  concord::joint_command_t msg;
  msg.utime = static_cast<std::int64_t>(rng() >> 1);
  msg.seq = static_cast<std::int64_t>(rng() >> 1);
  msg.run_id = kSampleRunId;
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

/// A valid ADMM iterate (unit quaternions, finite values, non-negative weights and budgets).
inline concord::admm_iterate_t random_admm_iterate(std::mt19937_64& rng,
                                                   int num_stages = kSampleStages,
                                                   int num_q = kSampleQ, int num_v = kSampleV,
                                                   int num_feet = kSampleFeet) {
  concord::admm_iterate_t msg;
  msg.utime = random_int64(rng);
  msg.seq = random_int64(rng);
  msg.run_id = kSampleRunId;
  msg.tick = random_int64(rng);
  msg.iteration = static_cast<std::int32_t>(rng() % 20);
  msg.subsystem = random_subsystem(rng);
  msg.sim_time = uniform(rng, 0.0, 100.0);
  msg.num_q = num_q;
  msg.q = random_vector(rng, num_q, -3.0, 3.0);
  if (num_q >= 7) {
    random_unit_quaternion(rng, msg.q.data() + 3);
  }
  msg.num_v = num_v;
  msg.v = random_vector(rng, num_v, -20.0, 20.0);
  msg.num_stages = num_stages;
  msg.base_position = random_rows(rng, num_stages, 3, -10.0, 10.0);
  msg.base_quaternion = random_rows(rng, num_stages, 4, -1.0, 1.0);
  for (auto& quat : msg.base_quaternion) {
    random_unit_quaternion(rng, quat.data());
  }
  msg.base_linear_velocity = random_rows(rng, num_stages, 3, -2.0, 2.0);
  msg.base_angular_velocity = random_rows(rng, num_stages, 3, -5.0, 5.0);
  msg.nominal_force = random_vector(rng, num_stages, 0.0, 300.0);
  msg.num_feet = num_feet;
  msg.contact.assign(static_cast<std::size_t>(num_stages),
                     std::vector<std::int8_t>(static_cast<std::size_t>(num_feet)));
  msg.held_up = msg.contact;
  msg.foot_position.resize(static_cast<std::size_t>(num_stages));
  for (int k = 0; k < num_stages; ++k) {
    for (auto& c : msg.contact[k]) {
      c = static_cast<std::int8_t>(rng() & 1);
    }
    for (auto& h : msg.held_up[k]) {
      h = static_cast<std::int8_t>(rng() & 1);
    }
    msg.foot_position[k] = random_rows(rng, num_feet, 3, -10.0, 10.0);
  }
  msg.end_effector_position = random_rows(rng, num_stages, 3, -1.0, 1.0);
  msg.end_effector_frame.resize(static_cast<std::size_t>(num_stages));
  for (auto& f : msg.end_effector_frame) {
    f = static_cast<std::int8_t>(rng() & 1);  // EE_FRAME_TRUNK or EE_FRAME_WORLD
  }
  msg.rho = uniform(rng, 0.0, 100.0);
  msg.sigma = uniform(rng, 0.0, 1.0);
  for (double& w : msg.twist_weight) {
    w = uniform(rng, 0.0, 10.0);
  }
  msg.z = random_rows(rng, num_stages, 6, -5.0, 5.0);
  msg.y = random_rows(rng, num_stages, 6, -5.0, 5.0);
  msg.num_intervals = num_stages > 0 ? num_stages - 1 : 0;
  msg.wrench = random_rows(rng, msg.num_intervals, 6, -200.0, 200.0);
  msg.wrench_weight = uniform(rng, 0.0, 1e6);
  msg.max_ipopt_iterations = static_cast<std::int32_t>(1 + rng() % 10);
  msg.cold_ipopt_iterations = static_cast<std::int32_t>(1 + rng() % 10);
  msg.time_budget = uniform(rng, 0.0, 0.01);
  return msg;
}

/// A valid subsystem solution (unit quaternions in base_pose, distinct joint indices).
inline concord::subsystem_solution_t random_subsystem_solution(std::mt19937_64& rng,
                                                               int num_stages = kSampleStages,
                                                               int num_joints = kSampleJoints) {
  concord::subsystem_solution_t msg;
  msg.utime = random_int64(rng);
  msg.seq = random_int64(rng);
  msg.run_id = kSampleRunId;
  msg.tick = random_int64(rng);
  msg.iteration = static_cast<std::int32_t>(rng() % 20);
  msg.subsystem = random_subsystem(rng);
  msg.status = static_cast<std::int32_t>(rng() % 8) - 4;
  msg.ipopt_iterations = static_cast<std::int32_t>(rng() % 100);
  msg.usable = static_cast<std::int8_t>(rng() & 1);
  msg.cold_start = static_cast<std::int8_t>(rng() & 1);
  msg.cost = uniform(rng, -1e3, 1e3);
  msg.max_dynamics_residual = uniform(rng, 0.0, 1e-3);
  msg.solve_time = uniform(rng, 0.0, 0.01);
  msg.eval_time = uniform(rng, 0.0, msg.solve_time);
  msg.receive_to_send = msg.solve_time + uniform(rng, 0.0, 0.001);
  msg.receive_to_send_cpu = uniform(rng, 0.0, msg.receive_to_send);
  msg.num_stages = num_stages;
  msg.base_twist = random_rows(rng, num_stages, 6, -5.0, 5.0);
  msg.base_pose = random_rows(rng, num_stages, 7, -10.0, 10.0);
  for (auto& pose : msg.base_pose) {
    random_unit_quaternion(rng, pose.data() + 3);
  }
  msg.num_intervals = num_stages > 0 ? num_stages - 1 : 0;
  msg.free_twist = random_rows(rng, msg.num_intervals, 6, -5.0, 5.0);
  msg.mobility = random_rows(rng, msg.num_intervals, 21, -1.0, 1.0);
  msg.wrench = random_rows(rng, msg.num_intervals, 6, -200.0, 200.0);
  msg.num_joints = num_joints;
  const std::int32_t first = static_cast<std::int32_t>(rng() % 6);
  msg.joint_index.resize(static_cast<std::size_t>(num_joints));
  for (int i = 0; i < num_joints; ++i) {
    msg.joint_index[i] = first + i;
  }
  msg.tau = random_vector(rng, num_joints, -40.0, 40.0);
  msg.q_next = random_vector(rng, num_joints, -3.0, 3.0);
  msg.v_next = random_vector(rng, num_joints, -20.0, 20.0);
  msg.q_plan = random_rows(rng, num_stages, num_joints, -3.0, 3.0);
  msg.v_plan = random_rows(rng, num_stages, num_joints, -20.0, 20.0);
  msg.tau_plan = random_rows(rng, msg.num_intervals, num_joints, -40.0, 40.0);
  return msg;
}

/// A valid ADMM status (non-negative residuals, a STOP_* reason).
inline concord::admm_status_t random_admm_status(std::mt19937_64& rng, int num_subsystems = 2,
                                                 int num_iterations = 5) {
  concord::admm_status_t msg;
  msg.utime = random_int64(rng);
  msg.seq = random_int64(rng);
  msg.run_id = kSampleRunId;
  msg.tick = random_int64(rng);
  msg.iteration = num_iterations;
  msg.num_subsystems = num_subsystems;
  msg.subsystems.resize(static_cast<std::size_t>(num_subsystems));
  for (auto& name : msg.subsystems) {
    name = random_subsystem(rng);
  }
  msg.num_iterations = num_iterations;
  msg.primal_residual = random_vector(rng, num_iterations, 0.0, 10.0);
  msg.dual_residual = random_vector(rng, num_iterations, 0.0, 10.0);
  msg.rho = random_vector(rng, num_iterations, 0.0, 100.0);
  msg.converged = static_cast<std::int8_t>(rng() & 1);
  msg.stop_reason = static_cast<std::int8_t>(rng() % 5);
  msg.missing_answers = static_cast<std::int32_t>(rng() % 3);
  msg.dropped_messages = static_cast<std::int64_t>(rng() % 1000);
  return msg;
}

/// A valid MPC timing message (non-negative durations).
inline concord::mpc_timing_t random_mpc_timing(std::mt19937_64& rng, int num_subsystems = 2,
                                               int num_iterations = 5) {
  concord::mpc_timing_t msg;
  msg.utime = random_int64(rng);
  msg.seq = random_int64(rng);
  msg.run_id = kSampleRunId;
  msg.tick = random_int64(rng);
  msg.iteration = num_iterations;
  msg.sim_time = uniform(rng, 0.0, 100.0);
  msg.tick_time = uniform(rng, 0.0, 0.01);
  msg.reference_time = uniform(rng, 0.0, 0.001);
  msg.coordinator_time = uniform(rng, 0.0, 0.001);
  msg.num_subsystems = num_subsystems;
  msg.subsystems.resize(static_cast<std::size_t>(num_subsystems));
  for (auto& name : msg.subsystems) {
    name = random_subsystem(rng);
  }
  msg.solve_time = random_vector(rng, num_subsystems, 0.0, 0.01);
  msg.solver_busy_time = random_vector(rng, num_subsystems, 0.0, 0.01);
  msg.num_iterations = num_iterations;
  msg.critical_compute = random_vector(rng, num_iterations, 0.0, 0.005);
  msg.critical_cpu = random_vector(rng, num_iterations, 0.0, 0.005);
  msg.round_trip = random_vector(rng, num_iterations, 0.0, 0.005);
  return msg;
}

/// A valid simulator control message: a push (non-negative duration) or a reset.
inline concord::sim_control_t random_sim_control(std::mt19937_64& rng) {
  concord::sim_control_t msg;
  msg.utime = random_int64(rng);
  msg.seq = random_int64(rng);
  msg.run_id = kSampleRunId;
  const bool push = (rng() & 1) != 0;
  msg.action = push ? concord::sim_control_t::ACTION_PUSH : concord::sim_control_t::ACTION_RESET;
  msg.keyframe = push ? "" : "stand";
  for (double& f : msg.force) {
    f = uniform(rng, -100.0, 100.0);
  }
  msg.duration = uniform(rng, 0.0, 0.5);
  return msg;
}

}  // namespace concord::test
