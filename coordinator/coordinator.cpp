#include "coordinator/coordinator.hpp"

#include <chrono>
#include <stdexcept>

namespace concord::coordinator {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

Coordinator::Coordinator(const config::Scenario& scenario)
    : scenario_(scenario),
      robot_(rbd::build_model(scenario.config.robot.urdf, {{}, 1.0, scenario.config.robot.feet})),
      admm_(scenario.admm, static_cast<int>(scenario.solvers.size()),
            scenario.config.ocp.stage_dt) {
  references_ = std::make_unique<ReferenceGenerator>(scenario_.config, robot_);
  references_->scheduler().start(scenario_.stand);
  const int n = static_cast<int>(scenario_.solvers.size());
  iterates_.resize(n);
  answers_.resize(n);
  parsed_.resize(n);
  solve_sum_.assign(n, 0.0);
  busy_sum_.assign(n, 0.0);
  const int nj = robot_.num_joints();
  tau_.setZero(nj);
  q_des_.setZero(nj);
  v_des_.setZero(nj);
}

void Coordinator::reset() {
  admm_.reset();
  first_ = true;
  have_command_ = false;
  last_ref_twist_.clear();
}

void Coordinator::shift_consensus(const std::vector<solver::StageReference>& ref) {
  const bool shift = scenario_.admm.shift_consensus_with_reference && !first_ &&
                     last_ref_twist_.size() == ref.size();
  last_ref_twist_.resize(ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) {
    Vector6 twist;
    twist << ref[k].base_linear_velocity, ref[k].base_angular_velocity;
    if (shift && k >= 1) admm_.shift_z(static_cast<int>(k), twist - last_ref_twist_[k]);
    last_ref_twist_[k] = twist;
  }
}

int Coordinator::begin_tick(const concord::robot_state_t& s) {
  const auto t0 = Clock::now();
  tick_ = s.tick;
  sim_time_ = s.sim_time;
  iteration_ = 0;
  planned_ = first_ ? scenario_.admm.first_tick_iterations : scenario_.admm.max_iterations;
  stop_reason_ = concord::admm_status_t::STOP_ITERATION_CAP;
  converged_ = false;
  missing_answers_ = 0;
  primal_.clear();
  dual_.clear();
  rho_.clear();
  critical_.clear();
  critical_cpu_.clear();
  round_trip_.clear();
  std::fill(solve_sum_.begin(), solve_sum_.end(), 0.0);
  std::fill(busy_sum_.begin(), busy_sum_.end(), 0.0);
  coordinator_time_ = 0;

  const int nj = robot_.num_joints();
  Eigen::VectorXd q(robot_.nq), v(robot_.nv);
  for (int i = 0; i < 3; ++i) {
    q[i] = s.base_position[i];
    v[i] = s.base_linear_velocity[i];
    v[3 + i] = s.base_angular_velocity[i];
  }
  for (int i = 0; i < 4; ++i) q[3 + i] = s.base_quaternion[i];
  for (int j = 0; j < nj; ++j) {
    q[7 + j] = s.q[j];
    v[6 + j] = s.v[j];
  }
  if (!have_command_) q_des_ = q.tail(nj);
  references_->set_command({s.sim_time >= scenario_.stand ? scenario_.speed : 0.0, 0, 0});
  const std::vector<solver::StageReference> ref = references_->make(s.sim_time, q, v);
  shift_consensus(ref);

  // Everything but the ADMM terms is the same for every solver.
  const int S = static_cast<int>(ref.size());
  const int nf = static_cast<int>(scenario_.config.robot.feet.size());
  for (std::size_t i = 0; i < iterates_.size(); ++i) {
    concord::admm_iterate_t& m = iterates_[i];
    m.tick = s.tick;
    m.subsystem = scenario_.solvers[i];
    m.sim_time = s.sim_time;
    m.num_q = robot_.nq;
    m.q.assign(q.data(), q.data() + q.size());
    m.num_v = robot_.nv;
    m.v.assign(v.data(), v.data() + v.size());
    m.num_stages = S;
    m.num_feet = nf;
    m.base_position.assign(S, std::vector<double>(3));
    m.base_quaternion.assign(S, std::vector<double>(4));
    m.base_linear_velocity.assign(S, std::vector<double>(3));
    m.base_angular_velocity.assign(S, std::vector<double>(3));
    m.nominal_force.assign(S, 0.0);
    m.contact.assign(S, std::vector<int8_t>(nf));
    m.foot_position.assign(S, std::vector<std::vector<double>>(nf, std::vector<double>(3)));
    m.z.assign(S, std::vector<double>(6));
    m.y.assign(S, std::vector<double>(6));
    m.wrench.assign(S, std::vector<double>(6));
    for (int k = 0; k < S; ++k) {
      const auto& r = ref[k];
      for (int d = 0; d < 3; ++d) {
        m.base_position[k][d] = r.base_position[d];
        m.base_linear_velocity[k][d] = r.base_linear_velocity[d];
        m.base_angular_velocity[k][d] = r.base_angular_velocity[d];
      }
      m.base_quaternion[k] = {r.base_orientation.w(), r.base_orientation.x(),
                              r.base_orientation.y(), r.base_orientation.z()};
      m.nominal_force[k] = r.nominal_force;
      for (int f = 0; f < nf; ++f) {
        m.contact[k][f] = r.contact[f];
        for (int d = 0; d < 3; ++d) m.foot_position[k][f][d] = r.foot_position[f][d];
      }
    }
    m.rho = admm_.rho();
    m.sigma = scenario_.admm.sigma;
    for (int d = 0; d < 6; ++d) m.twist_weight[d] = scenario_.admm.twist_weight[d];
    m.time_budget = 0;
  }
  fill_iterates();
  reference_time_ = since(t0);
  return planned_;
}

void Coordinator::fill_iterates() {
  for (std::size_t i = 0; i < iterates_.size(); ++i) {
    concord::admm_iterate_t& m = iterates_[i];
    m.iteration = iteration_;
    m.rho = admm_.rho();
    m.max_ipopt_iterations = first_ ? scenario_.admm.first_tick_ipopt_iterations : 1;
    m.wrench_weight = scenario_.admm.wrench_weight_of(m.subsystem);
    for (int k = 0; k < m.num_stages; ++k) {
      for (int d = 0; d < 6; ++d) {
        m.z[k][d] = admm_.z(k)[d];
        m.y[k][d] = admm_.y(static_cast<int>(i), k)[d];
        m.wrench[k][d] = admm_.wrench(static_cast<int>(i), k)[d];
      }
    }
    answers_[i].reset();
  }
}

bool Coordinator::accept(const concord::subsystem_solution_t& a) {
  if (a.tick != tick_ || a.iteration != iteration_) return false;
  for (std::size_t i = 0; i < answers_.size(); ++i) {
    if (scenario_.solvers[i] != a.subsystem) continue;
    if (answers_[i]) return false;  // a duplicate
    answers_[i] = a;
    return true;
  }
  return false;
}

bool Coordinator::all_answered() const {
  for (const auto& a : answers_) {
    if (!a) return false;
  }
  return true;
}

bool Coordinator::answered(const std::string& solver) const {
  for (std::size_t i = 0; i < answers_.size(); ++i) {
    if (scenario_.solvers[i] == solver) return answers_[i].has_value();
  }
  return false;
}

std::vector<std::string> Coordinator::missing() const {
  std::vector<std::string> m;
  for (std::size_t i = 0; i < answers_.size(); ++i) {
    if (!answers_[i]) m.push_back(scenario_.solvers[i]);
  }
  return m;
}

bool Coordinator::end_iteration(double round_trip_s) {
  const auto t0 = Clock::now();
  round_trip_.push_back(round_trip_s);
  double critical = 0, critical_cpu = 0;
  bool ok = true;
  for (std::size_t i = 0; i < answers_.size(); ++i) {
    if (!answers_[i]) {
      ++missing_answers_;
      stop_reason_ = concord::admm_status_t::STOP_SOLVER_TIMEOUT;
      ok = false;
      continue;
    }
    const auto& a = *answers_[i];
    solve_sum_[i] += a.solve_time;
    busy_sum_[i] += a.receive_to_send;
    critical = std::max(critical, a.receive_to_send);
    critical_cpu = std::max(critical_cpu, a.receive_to_send_cpu);
    if (!a.usable) {
      stop_reason_ = concord::admm_status_t::STOP_SOLVER_FAILED;
      ok = false;
    }
    SubsystemAnswer& p = parsed_[i];
    p.usable = a.usable;
    const int S = a.num_stages;
    p.base_twist.resize(S);
    p.free_twist.resize(S - 1);
    p.mobility.resize(S - 1);
    p.wrench.resize(S - 1);
    for (int k = 0; k < S; ++k) {
      p.base_twist[k] = Eigen::Map<const Vector6>(a.base_twist[k].data());
      if (k == S - 1) break;
      p.free_twist[k] = Eigen::Map<const Vector6>(a.free_twist[k].data());
      p.wrench[k] = Eigen::Map<const Vector6>(a.wrench[k].data());
      p.mobility[k] =
          Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(a.mobility[k].data());
    }
    // Stitch this subsystem's joints into the command.
    if (a.usable) {
      for (int j = 0; j < a.num_joints; ++j) {
        tau_[a.joint_index[j]] = a.tau[j];
        q_des_[a.joint_index[j]] = a.q_next[j];
        v_des_[a.joint_index[j]] = a.v_next[j];
      }
    }
  }
  critical_.push_back(critical);
  critical_cpu_.push_back(critical_cpu);
  if (!ok) {
    // A missing or failed subsystem: keep its joints' previous command and end the tick; the next
    // tick starts ADMM cold, so one bad iterate does not poison the duals.
    admm_.reset();
    coordinator_time_ += since(t0);
    return false;
  }
  admm_.update(parsed_);
  primal_.push_back(admm_.primal_residual());
  dual_.push_back(admm_.dual_residual());
  rho_.push_back(admm_.rho());
  ++iteration_;
  converged_ = admm_.converged();
  bool more = iteration_ < planned_;
  if (converged_ && !first_) {
    stop_reason_ = concord::admm_status_t::STOP_CONVERGED;
    more = false;
  } else if (!more) {
    stop_reason_ = converged_ ? concord::admm_status_t::STOP_CONVERGED
                              : concord::admm_status_t::STOP_ITERATION_CAP;
  }
  if (more) fill_iterates();
  coordinator_time_ += since(t0);
  return more;
}

void Coordinator::finish_tick(double tick_time_s, concord::joint_command_t& c,
                              concord::admm_status_t& st, concord::mpc_timing_t& tm) {
  const int nj = robot_.num_joints();
  have_command_ = have_command_ || stop_reason_ != concord::admm_status_t::STOP_SOLVER_TIMEOUT;
  first_ =
      first_ &&
      stop_reason_ == concord::admm_status_t::STOP_SOLVER_TIMEOUT;  // retry cold if nobody answered
  c.tick = tick_;
  c.num_joints = nj;
  c.tau_ff.assign(tau_.data(), tau_.data() + nj);
  c.q_des.assign(q_des_.data(), q_des_.data() + nj);
  c.v_des.assign(v_des_.data(), v_des_.data() + nj);
  c.kp.assign(nj, scenario_.config.control.kp);
  c.kd.assign(nj, scenario_.config.control.kd);
  c.mode = concord::joint_command_t::MODE_NORMAL;

  const int n = static_cast<int>(scenario_.solvers.size());
  st.tick = tick_;
  st.iteration = iteration_;
  st.num_subsystems = n;
  st.subsystems = scenario_.solvers;
  st.num_iterations = static_cast<int>(primal_.size());
  st.primal_residual = primal_;
  st.dual_residual = dual_;
  st.rho = rho_;
  st.converged = converged_;
  st.stop_reason = stop_reason_;
  st.missing_answers = missing_answers_;

  tm.tick = tick_;
  tm.iteration = iteration_;
  tm.sim_time = sim_time_;
  tm.tick_time = tick_time_s;
  tm.reference_time = reference_time_;
  tm.coordinator_time = coordinator_time_;
  tm.num_subsystems = n;
  tm.subsystems = scenario_.solvers;
  tm.solve_time = solve_sum_;
  tm.solver_busy_time = busy_sum_;
  tm.num_iterations = static_cast<int>(round_trip_.size());
  tm.critical_compute = critical_;
  tm.critical_cpu = critical_cpu_;
  tm.round_trip = round_trip_;
}

}  // namespace concord::coordinator
