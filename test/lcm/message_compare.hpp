#pragma once

// expect_same(a, b): every field of two messages equal (EXPECT_EQ, so all differences are listed).
// The generated types have no operator==.

#include <gtest/gtest.h>

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/sim_control_t.hpp>
#include <concord/subsystem_solution_t.hpp>

namespace concord::test {

inline void expect_same(const concord::robot_state_t& a, const concord::robot_state_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.sim_time, b.sim_time);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.base_position[i], b.base_position[i]) << i;
    EXPECT_EQ(a.base_linear_velocity[i], b.base_linear_velocity[i]) << i;
    EXPECT_EQ(a.base_angular_velocity[i], b.base_angular_velocity[i]) << i;
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.base_quaternion[i], b.base_quaternion[i]) << i;
  }
  EXPECT_EQ(a.num_joints, b.num_joints);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.num_feet, b.num_feet);
  EXPECT_EQ(a.contact, b.contact);
}

inline void expect_same(const concord::joint_command_t& a, const concord::joint_command_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.num_joints, b.num_joints);
  EXPECT_EQ(a.tau_ff, b.tau_ff);
  EXPECT_EQ(a.q_des, b.q_des);
  EXPECT_EQ(a.v_des, b.v_des);
  EXPECT_EQ(a.kp, b.kp);
  EXPECT_EQ(a.kd, b.kd);
  EXPECT_EQ(a.mode, b.mode);
}

inline void expect_same(const concord::admm_iterate_t& a, const concord::admm_iterate_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.subsystem, b.subsystem);
  EXPECT_EQ(a.sim_time, b.sim_time);
  EXPECT_EQ(a.num_q, b.num_q);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.num_v, b.num_v);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.num_stages, b.num_stages);
  EXPECT_EQ(a.base_position, b.base_position);
  EXPECT_EQ(a.base_quaternion, b.base_quaternion);
  EXPECT_EQ(a.base_linear_velocity, b.base_linear_velocity);
  EXPECT_EQ(a.base_angular_velocity, b.base_angular_velocity);
  EXPECT_EQ(a.nominal_force, b.nominal_force);
  EXPECT_EQ(a.num_feet, b.num_feet);
  EXPECT_EQ(a.contact, b.contact);
  EXPECT_EQ(a.held_up, b.held_up);
  EXPECT_EQ(a.foot_position, b.foot_position);
  EXPECT_EQ(a.end_effector_position, b.end_effector_position);
  EXPECT_EQ(a.end_effector_frame, b.end_effector_frame);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.sigma, b.sigma);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(a.twist_weight[i], b.twist_weight[i]) << i;
  }
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.num_intervals, b.num_intervals);
  EXPECT_EQ(a.wrench, b.wrench);
  EXPECT_EQ(a.wrench_weight, b.wrench_weight);
  EXPECT_EQ(a.max_ipopt_iterations, b.max_ipopt_iterations);
  EXPECT_EQ(a.time_budget, b.time_budget);
}

inline void expect_same(const concord::subsystem_solution_t& a,
                        const concord::subsystem_solution_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.subsystem, b.subsystem);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.ipopt_iterations, b.ipopt_iterations);
  EXPECT_EQ(a.usable, b.usable);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.max_dynamics_residual, b.max_dynamics_residual);
  EXPECT_EQ(a.solve_time, b.solve_time);
  EXPECT_EQ(a.eval_time, b.eval_time);
  EXPECT_EQ(a.receive_to_send, b.receive_to_send);
  EXPECT_EQ(a.receive_to_send_cpu, b.receive_to_send_cpu);
  EXPECT_EQ(a.num_stages, b.num_stages);
  EXPECT_EQ(a.base_twist, b.base_twist);
  EXPECT_EQ(a.base_pose, b.base_pose);
  EXPECT_EQ(a.num_intervals, b.num_intervals);
  EXPECT_EQ(a.free_twist, b.free_twist);
  EXPECT_EQ(a.mobility, b.mobility);
  EXPECT_EQ(a.wrench, b.wrench);
  EXPECT_EQ(a.num_joints, b.num_joints);
  EXPECT_EQ(a.joint_index, b.joint_index);
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.q_next, b.q_next);
  EXPECT_EQ(a.v_next, b.v_next);
}

inline void expect_same(const concord::admm_status_t& a, const concord::admm_status_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.num_subsystems, b.num_subsystems);
  EXPECT_EQ(a.subsystems, b.subsystems);
  EXPECT_EQ(a.num_iterations, b.num_iterations);
  EXPECT_EQ(a.primal_residual, b.primal_residual);
  EXPECT_EQ(a.dual_residual, b.dual_residual);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.converged, b.converged);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
  EXPECT_EQ(a.missing_answers, b.missing_answers);
  EXPECT_EQ(a.dropped_messages, b.dropped_messages);
}

inline void expect_same(const concord::mpc_timing_t& a, const concord::mpc_timing_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.sim_time, b.sim_time);
  EXPECT_EQ(a.tick_time, b.tick_time);
  EXPECT_EQ(a.reference_time, b.reference_time);
  EXPECT_EQ(a.coordinator_time, b.coordinator_time);
  EXPECT_EQ(a.num_subsystems, b.num_subsystems);
  EXPECT_EQ(a.subsystems, b.subsystems);
  EXPECT_EQ(a.solve_time, b.solve_time);
  EXPECT_EQ(a.solver_busy_time, b.solver_busy_time);
  EXPECT_EQ(a.num_iterations, b.num_iterations);
  EXPECT_EQ(a.critical_compute, b.critical_compute);
  EXPECT_EQ(a.critical_cpu, b.critical_cpu);
  EXPECT_EQ(a.round_trip, b.round_trip);
}

inline void expect_same(const concord::sim_control_t& a, const concord::sim_control_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.keyframe, b.keyframe);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.force[i], b.force[i]) << i;
  }
  EXPECT_EQ(a.duration, b.duration);
}

}  // namespace concord::test
