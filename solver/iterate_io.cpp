#include "solver/iterate_io.hpp"

namespace concord::solver {

CallSettings apply_iterate(const concord::admm_iterate_t& msg, OcpProblem& p,
                           const VectorX& x_prev) {
  VectorX q, v;
  p.state_from_robot(msg.q.data(), msg.v.data(), q, v);
  p.set_initial_state(q, v);

  std::vector<StageReference> ref(msg.num_stages);
  for (int k = 0; k < msg.num_stages; ++k) {
    StageReference& r = ref[k];
    r.base_position =
        Vector3(msg.base_position[k][0], msg.base_position[k][1], msg.base_position[k][2]);
    r.base_orientation = Eigen::Quaterniond(msg.base_quaternion[k][0], msg.base_quaternion[k][1],
                                            msg.base_quaternion[k][2], msg.base_quaternion[k][3]);
    r.base_linear_velocity = Vector3(msg.base_linear_velocity[k][0], msg.base_linear_velocity[k][1],
                                     msg.base_linear_velocity[k][2]);
    r.base_angular_velocity =
        Vector3(msg.base_angular_velocity[k][0], msg.base_angular_velocity[k][1],
                msg.base_angular_velocity[k][2]);
    r.nominal_force = msg.nominal_force[k];
    r.contact.resize(msg.num_feet);
    r.foot_position.resize(msg.num_feet);
    for (int f = 0; f < msg.num_feet; ++f) {
      r.contact[f] = msg.contact[k][f];
      r.foot_position[f] = Vector3(msg.foot_position[k][f][0], msg.foot_position[k][f][1],
                                   msg.foot_position[k][f][2]);
    }
  }
  p.set_reference(ref);

  AdmmTerms& a = p.admm();
  a.rho = msg.rho;
  a.sigma = msg.sigma;
  for (int d = 0; d < 6; ++d) a.twist_weight[d] = msg.twist_weight[d];
  for (int k = 0; k < msg.num_stages; ++k) {
    for (int d = 0; d < 6; ++d) {
      a.z[k][d] = msg.z[k][d];
      a.y[k][d] = msg.y[k][d];
      if (k < p.num_stages()) a.wrench[k][d] = msg.wrench[k][d];
    }
  }
  a.wrench_weight = msg.wrench_weight;
  if (x_prev.size() == a.x_prev.size()) a.x_prev = x_prev;
  return {std::max(1, static_cast<int>(msg.max_ipopt_iterations)), msg.time_budget};
}

void fill_solution(const concord::admm_iterate_t& msg, const OcpProblem& p,
                   const SubsystemSolver& s, const SolveResult& r,
                   concord::subsystem_solution_t& out) {
  const VectorX& x = s.x();
  const int N = p.num_stages();
  out.tick = msg.tick;
  out.iteration = msg.iteration;
  out.subsystem = msg.subsystem;
  out.status = r.status;
  out.ipopt_iterations = r.iterations;
  out.usable = r.usable;
  out.cost = r.cost;
  out.max_dynamics_residual = r.max_dynamics_residual;
  out.solve_time = r.wall_time;
  out.eval_time = r.eval_time;
  out.num_stages = N + 1;
  out.base_twist.assign(N + 1, std::vector<double>(6, 0.0));
  out.base_pose.assign(N + 1, std::vector<double>(7, 0.0));
  out.free_twist.assign(N + 1, std::vector<double>(6, 0.0));
  out.mobility.assign(N + 1, std::vector<double>(36, 0.0));
  out.wrench.assign(N + 1, std::vector<double>(6, 0.0));
  for (int k = 0; k <= N; ++k) {
    for (int d = 0; d < 6; ++d) out.base_twist[k][d] = x[p.idx_v(k) + d];
    for (int d = 0; d < 7; ++d) out.base_pose[k][d] = x[p.idx_q(k) + d];
    Eigen::Map<Eigen::Vector4d>(out.base_pose[k].data() + 3).normalize();
    if (k == N) break;
    Vector6 w;
    rbd::Matrix6 A;
    p.interface_terms(x.data(), k, w, A);
    for (int d = 0; d < 6; ++d) out.free_twist[k][d] = w[d];
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) out.mobility[k][6 * i + j] = A(i, j);
    }
    if (p.has_interface()) {
      for (int d = 0; d < 6; ++d) out.wrench[k][d] = x[p.idx_wrench(k) + d];
    }
  }
  const int nj = p.model().num_joints();
  out.num_joints = nj;
  out.joint_index = p.robot_joint_index();
  out.tau.resize(nj);
  out.q_next.resize(nj);
  out.v_next.resize(nj);
  for (int j = 0; j < nj; ++j) {
    out.tau[j] = x[p.idx_tau(0) + j];
    out.q_next[j] = x[p.idx_q(1) + 7 + j];
    out.v_next[j] = x[p.idx_v(1) + 6 + j];
  }
}

}  // namespace concord::solver
