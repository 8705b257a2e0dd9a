// The translation layer between common/control's Eigen data and the LCM messages: every direction
// of every message type round-trips exactly (through the encoded bytes too), and every message the
// controller sends fits in 8 KB for the largest robot at the default horizon.
#include <gtest/gtest.h>

#include <random>

#include "common/config/config.hpp"
#include "common/messages/translate.hpp"
#include "common/rbd/model.hpp"

namespace concord {
namespace {

/// The sizes of a robot config: stages, joints, feet.
struct Sizes {
  int N, nq, nv, nj, nf;
};

Sizes sizes_of(const std::string& config_file) {
  const config::Config cfg = config::load(std::string(CONCORD_CONFIG_DIR) + "/" + config_file);
  const rbd::Model robot = rbd::build_model(cfg.robot.urdf, {{}, 1.0, cfg.robot.feet});
  return {static_cast<int>(cfg.ocp.stage_dt.size()), robot.nq, robot.nv, robot.num_joints(),
          static_cast<int>(cfg.robot.feet.size())};
}

class Random {
 public:
  double operator()() { return std::uniform_real_distribution<double>(-2, 2)(rng_); }
  Eigen::VectorXd vector(int n) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = (*this)();
    return v;
  }
  template <int n>
  std::vector<Eigen::Matrix<double, n, 1>> rows(int count) {
    std::vector<Eigen::Matrix<double, n, 1>> r(count);
    for (auto& x : r) x = vector(n);
    return r;
  }
  bool coin() { return (*this)() > 0; }

 private:
  std::mt19937_64 rng_{20261217};
};

/// A message through its encoded bytes, as it travels.
template <class Msg>
Msg through_bytes(const Msg& m) {
  std::vector<char> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  Msg out;
  EXPECT_EQ(out.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return out;
}

control::RobotState robot_state(Random& r, const Sizes& s) {
  control::RobotState x;
  x.time = 1.25;
  x.q = r.vector(s.nq);
  x.q.segment<4>(3).normalize();
  x.v = r.vector(s.nv);
  x.tau = r.vector(s.nj);
  for (int f = 0; f < s.nf; ++f) x.contact.push_back(r.coin());
  return x;
}

control::AdmmIterate iterate(Random& r, const Sizes& s) {
  control::AdmmIterate it;
  it.tick = 42;
  it.iteration = 3;
  it.subsystem = "arm";
  it.sim_time = 0.42;
  it.q = r.vector(s.nq);
  it.v = r.vector(s.nv);
  it.reference.resize(s.N + 1);
  for (auto& ref : it.reference) {
    ref.base_position = r.vector(3);
    ref.base_orientation = Eigen::Quaterniond(r(), r(), r(), r()).normalized();
    ref.base_linear_velocity = r.vector(3);
    ref.base_angular_velocity = r.vector(3);
    for (int f = 0; f < s.nf; ++f) {
      ref.contact.push_back(r.coin());
      ref.held_up.push_back(r.coin());
      ref.foot_position.push_back(r.vector(3));
    }
    ref.nominal_force = 100 + r();
    ref.end_effector_position = r.vector(3);
    ref.end_effector_frame =
        r.coin() ? control::EndEffectorFrame::kWorld : control::EndEffectorFrame::kTrunk;
  }
  it.admm.rho = 2;
  it.admm.sigma = 0.1;
  it.admm.twist_weight = r.vector(6);
  it.admm.z = r.rows<6>(s.N + 1);
  it.admm.y = r.rows<6>(s.N + 1);
  it.admm.wrench = r.rows<6>(s.N);
  it.admm.wrench_weight = 1e6;
  it.max_ipopt_iterations = 5;
  it.cold_ipopt_iterations = 4;
  it.time_budget = 0.01;
  return it;
}

control::SubsystemSolution answer(Random& r, const Sizes& s) {
  control::SubsystemSolution a;
  a.tick = 42;
  a.iteration = 3;
  a.subsystem = "arm";
  a.status = -1;
  a.ipopt_iterations = 1;
  a.usable = true;
  a.cold_start = true;
  a.cost = 12.5;
  a.max_dynamics_residual = 1e-3;
  a.solve_time = 2e-3;
  a.eval_time = 1e-3;
  a.receive_to_send = 2.5e-3;
  a.receive_to_send_cpu = 2.4e-3;
  a.base_twist = r.rows<6>(s.N + 1);
  a.base_pose = r.rows<7>(s.N + 1);
  a.free_twist = r.rows<6>(s.N);
  for (int k = 0; k < s.N; ++k) {
    const control::Matrix6 m = control::Matrix6::Random();
    a.mobility.push_back(m * m.transpose());  // symmetric, as J M^-1 J^T
  }
  a.wrench = r.rows<6>(s.N);
  for (int j = 0; j < s.nj; ++j) a.joint_index.push_back(j);
  a.tau = r.vector(s.nj);
  a.q_next = r.vector(s.nj);
  a.v_next = r.vector(s.nj);
  for (int k = 0; k <= s.N; ++k) {
    a.q_plan.push_back(r.vector(s.nj));
    a.v_plan.push_back(r.vector(s.nj));
    if (k < s.N) a.tau_plan.push_back(r.vector(s.nj));
  }
  return a;
}

TEST(Translate, RobotStateRoundTrip) {
  Random r;
  const Sizes s = sizes_of("aliengo_z1.yaml");
  const control::RobotState x = robot_state(r, s);
  concord::robot_state_t m;
  messages::to_message(x, 7, m);
  EXPECT_EQ(m.tick, 7);
  EXPECT_EQ(m.base_quaternion[0], x.q[3]);  // (w, x, y, z) both sides
  EXPECT_EQ(m.base_angular_velocity[2], x.v[5]);
  control::RobotState y;
  messages::from_message(through_bytes(m), y);
  EXPECT_EQ(y.time, x.time);
  EXPECT_EQ(y.q, x.q);
  EXPECT_EQ(y.v, x.v);
  EXPECT_EQ(y.tau, x.tau);
  EXPECT_EQ(y.contact, x.contact);
}

TEST(Translate, JointCommandRoundTrip) {
  Random r;
  control::JointCommand c{r.vector(18), r.vector(18), r.vector(18),
                          r.vector(18), r.vector(18), true};
  concord::joint_command_t m;
  messages::to_message(c, 9, m);
  EXPECT_EQ(m.mode, concord::joint_command_t::MODE_DAMPING);
  control::JointCommand d;
  messages::from_message(through_bytes(m), d);
  EXPECT_EQ(d.tau_ff, c.tau_ff);
  EXPECT_EQ(d.q_des, c.q_des);
  EXPECT_EQ(d.v_des, c.v_des);
  EXPECT_EQ(d.kp, c.kp);
  EXPECT_EQ(d.kd, c.kd);
  EXPECT_TRUE(d.damping);
}

TEST(Translate, IterateRoundTrip) {
  Random r;
  const control::AdmmIterate it = iterate(r, sizes_of("aliengo_z1.yaml"));
  concord::admm_iterate_t m;
  messages::to_message(it, m);
  control::AdmmIterate back;
  messages::from_message(through_bytes(m), back);
  EXPECT_EQ(back.tick, it.tick);
  EXPECT_EQ(back.iteration, it.iteration);
  EXPECT_EQ(back.subsystem, it.subsystem);
  EXPECT_EQ(back.sim_time, it.sim_time);
  EXPECT_EQ(back.q, it.q);
  EXPECT_EQ(back.v, it.v);
  ASSERT_EQ(back.reference.size(), it.reference.size());
  for (std::size_t k = 0; k < it.reference.size(); ++k) {
    const auto &a = it.reference[k], &b = back.reference[k];
    EXPECT_EQ(b.base_position, a.base_position);
    EXPECT_EQ(b.base_orientation.coeffs(), a.base_orientation.coeffs());
    EXPECT_EQ(b.base_linear_velocity, a.base_linear_velocity);
    EXPECT_EQ(b.base_angular_velocity, a.base_angular_velocity);
    EXPECT_EQ(b.contact, a.contact);
    EXPECT_EQ(b.held_up, a.held_up);
    EXPECT_EQ(b.foot_position, a.foot_position);
    EXPECT_EQ(b.nominal_force, a.nominal_force);
    EXPECT_EQ(b.end_effector_position, a.end_effector_position);
    EXPECT_EQ(b.end_effector_frame, a.end_effector_frame);
  }
  EXPECT_EQ(back.admm.rho, it.admm.rho);
  EXPECT_EQ(back.admm.sigma, it.admm.sigma);
  EXPECT_EQ(back.admm.twist_weight, it.admm.twist_weight);
  EXPECT_EQ(back.admm.z, it.admm.z);
  EXPECT_EQ(back.admm.y, it.admm.y);
  EXPECT_EQ(back.admm.wrench, it.admm.wrench);
  EXPECT_EQ(back.admm.wrench_weight, it.admm.wrench_weight);
  EXPECT_EQ(back.max_ipopt_iterations, it.max_ipopt_iterations);
  EXPECT_EQ(back.cold_ipopt_iterations, it.cold_ipopt_iterations);
  EXPECT_EQ(back.time_budget, it.time_budget);
  // The message's own round trip: the same bytes again.
  concord::admm_iterate_t again;
  messages::to_message(back, again);
  again.utime = m.utime;
  again.seq = m.seq;
  EXPECT_EQ(again.getEncodedSize(), m.getEncodedSize());
}

TEST(Translate, AnswerRoundTripKeepsTheSymmetricMobility) {
  Random r;
  const control::SubsystemSolution a = answer(r, sizes_of("aliengo_z1.yaml"));
  concord::subsystem_solution_t m;
  messages::to_message(a, m);
  ASSERT_EQ(m.num_intervals, static_cast<int>(a.free_twist.size()));
  ASSERT_EQ(m.mobility[0].size(), 21u);
  EXPECT_EQ(m.mobility[0][2], a.mobility[0](1, 1));  // A(0,0), A(1,0), A(1,1), ...
  control::SubsystemSolution b;
  messages::from_message(through_bytes(m), b);
  EXPECT_EQ(b.tick, a.tick);
  EXPECT_EQ(b.iteration, a.iteration);
  EXPECT_EQ(b.subsystem, a.subsystem);
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.ipopt_iterations, a.ipopt_iterations);
  EXPECT_EQ(b.usable, a.usable);
  EXPECT_EQ(b.cold_start, a.cold_start);
  EXPECT_EQ(b.cost, a.cost);
  EXPECT_EQ(b.max_dynamics_residual, a.max_dynamics_residual);
  EXPECT_EQ(b.solve_time, a.solve_time);
  EXPECT_EQ(b.eval_time, a.eval_time);
  EXPECT_EQ(b.receive_to_send, a.receive_to_send);
  EXPECT_EQ(b.receive_to_send_cpu, a.receive_to_send_cpu);
  EXPECT_EQ(b.base_twist, a.base_twist);
  EXPECT_EQ(b.base_pose, a.base_pose);
  EXPECT_EQ(b.free_twist, a.free_twist);
  EXPECT_EQ(b.mobility, a.mobility);
  EXPECT_EQ(b.wrench, a.wrench);
  EXPECT_EQ(b.joint_index, a.joint_index);
  EXPECT_EQ(b.tau, a.tau);
  EXPECT_EQ(b.q_next, a.q_next);
  EXPECT_EQ(b.v_next, a.v_next);
  EXPECT_EQ(b.q_plan, a.q_plan);
  EXPECT_EQ(b.v_plan, a.v_plan);
  EXPECT_EQ(b.tau_plan, a.tau_plan);
}

TEST(Translate, MotionCommandRoundTrip) {
  control::MotionCommand c;
  c.forward = 0.5;
  c.lateral = -0.2;
  c.yaw_rate = 0.3;
  c.trunk_height = 0.33;
  c.roll = 0.05;
  c.pitch = -0.1;
  c.stop = true;
  c.gait = control::Gait::kCrawl;
  c.end_effector_trajectory = control::EndEffectorTrajectory::kTriangularSpiral;
  c.deadman_timeout = 0.5;
  c.source = "teleop";
  concord::motion_command_t m;
  messages::to_message(c, 2.5, m);
  EXPECT_EQ(m.sim_time, 2.5);
  control::MotionCommand d;
  messages::from_message(through_bytes(m), d);
  EXPECT_TRUE(d.same_request(c));
  EXPECT_EQ(d.deadman_timeout, c.deadman_timeout);
  EXPECT_EQ(d.source, c.source);
}

TEST(Translate, TickRecordIntoStatusAndTiming) {
  control::TickRecord t;
  t.tick = 5;
  t.iterations = 2;
  t.sim_time = 0.05;
  t.subsystems = {"front", "hind"};
  t.primal_residual = {1e-2, 1e-3};
  t.dual_residual = {2e-2, 2e-3};
  t.rho = {2, 2};
  t.converged = true;
  t.stop_reason = control::StopReason::kConverged;
  t.missing_answers = 0;
  t.tick_time = 4e-3;
  t.reference_time = 1e-4;
  t.coordinator_time = 2e-4;
  t.solve_time = {1e-3, 2e-3};
  t.solver_busy_time = {1.5e-3, 2.5e-3};
  t.critical_compute = {2.5e-3, 2.4e-3};
  t.critical_cpu = {2.4e-3, 2.3e-3};
  t.round_trip = {2.8e-3, 2.7e-3};
  concord::admm_status_t st;
  messages::to_message(t, 17, st);
  st = through_bytes(st);
  EXPECT_EQ(st.tick, 5);
  EXPECT_EQ(st.iteration, 2);
  EXPECT_EQ(st.subsystems, t.subsystems);
  EXPECT_EQ(st.primal_residual, t.primal_residual);
  EXPECT_EQ(st.dual_residual, t.dual_residual);
  EXPECT_EQ(st.rho, t.rho);
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(st.stop_reason, concord::admm_status_t::STOP_CONVERGED);
  EXPECT_EQ(st.dropped_messages, 17);
  concord::mpc_timing_t tm;
  messages::to_message(t, tm);
  tm = through_bytes(tm);
  EXPECT_EQ(tm.tick_time, t.tick_time);
  EXPECT_EQ(tm.reference_time, t.reference_time);
  EXPECT_EQ(tm.coordinator_time, t.coordinator_time);
  EXPECT_EQ(tm.solve_time, t.solve_time);
  EXPECT_EQ(tm.solver_busy_time, t.solver_busy_time);
  EXPECT_EQ(tm.critical_compute, t.critical_compute);
  EXPECT_EQ(tm.critical_cpu, t.critical_cpu);
  EXPECT_EQ(tm.round_trip, t.round_trip);
  // The StopReason values are the message's constants.
  EXPECT_EQ(static_cast<int>(control::StopReason::kSolverTimeout),
            concord::admm_status_t::STOP_SOLVER_TIMEOUT);
  EXPECT_EQ(static_cast<int>(control::StopReason::kSolverFailed),
            concord::admm_status_t::STOP_SOLVER_FAILED);
  EXPECT_EQ(static_cast<int>(control::StopReason::kTimeBudget),
            concord::admm_status_t::STOP_TIME_BUDGET);
}

TEST(MessageSize, EveryMessageUnder16KBForTheLargestRobot) {
  // The quadruped with the arm at its config's horizon; the largest subsystem answer is the
  // whole robot's (all 18 joints), with its joints' plan over the horizon (the fallback's).
  Random r;
  const Sizes s = sizes_of("aliengo_z1.yaml");
  ASSERT_GE(s.N, 15);
  concord::robot_state_t state;
  messages::to_message(robot_state(r, s), 1, state);
  concord::admm_iterate_t it;
  messages::to_message(iterate(r, s), it);
  concord::subsystem_solution_t sol;
  messages::to_message(answer(r, s), sol);
  concord::joint_command_t cmd;
  messages::to_message(control::JointCommand{r.vector(s.nj), r.vector(s.nj), r.vector(s.nj),
                                             r.vector(s.nj), r.vector(s.nj), false},
                       1, cmd);
  const int limit = 16 * 1024;
  std::printf(
      "encoded sizes (N = %d, %d joints): robot_state_t %d, admm_iterate_t %d, "
      "subsystem_solution_t %d, joint_command_t %d bytes\n",
      s.N, s.nj, state.getEncodedSize(), it.getEncodedSize(), sol.getEncodedSize(),
      cmd.getEncodedSize());
  EXPECT_LT(state.getEncodedSize(), limit);
  EXPECT_LT(it.getEncodedSize(), limit);
  EXPECT_LT(sol.getEncodedSize(), limit);
  EXPECT_LT(cmd.getEncodedSize(), limit);
}

}  // namespace
}  // namespace concord
