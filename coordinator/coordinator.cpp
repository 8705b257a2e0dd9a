#include "coordinator/coordinator.hpp"

#include <algorithm>

#include "common/clock/clock.hpp"

namespace concord::coordinator {

using control::StopReason;

Coordinator::Coordinator(const config::Scenario& scenario)
    : scenario_(scenario),
      robot_(rbd::build_model(scenario.config.robot.urdf, {{}, 1.0, scenario.config.robot.feet})),
      admm_(scenario.admm, scenario.solvers, scenario.config.ocp.stage_dt),
      commands_(scenario),
      loss_(scenario.mpc_rate) {
  references_ = std::make_unique<ReferenceGenerator>(scenario_.config, robot_);
  references_->scheduler().start(scenario_.stand);
  const int n = num_solvers();
  iterates_.resize(n);
  for (int i = 0; i < n; ++i) iterates_[i].subsystem = scenario_.solvers[i];
  answers_.resize(n);
  answered_.assign(n, false);
  for (const std::string& name : scenario_.solvers) {
    silent_.emplace_back(name);
    probation_.emplace_back(name);
    plans_.emplace_back(name, scenario_.config.ocp.stage_dt, scenario_.plan_hold);
  }
  record_.subsystems = scenario_.solvers;
  const int nj = robot_.num_joints();
  control::JointCommand& c = record_.command;
  c.tau_ff.setZero(nj);
  c.q_des.setZero(nj);
  c.v_des.setZero(nj);
  c.kp.setConstant(nj, scenario_.config.control.kp);
  c.kd.setConstant(nj, scenario_.config.control.kd);
  c.damping = false;
}

void Coordinator::reset() {
  admm_.reset();
  commands_.reset();
  // A new run: the gait as configured again, the feet's lift-off points forgotten.
  references_ = std::make_unique<ReferenceGenerator>(scenario_.config, robot_);
  references_->scheduler().start(scenario_.stand);
  first_tick_.reset();
  last_ref_twist_.clear();
  for (PlanHold& p : plans_) p.reset();
  for (SilentSolver& s : silent_) s.reset();
  for (Probation& p : probation_) p.reset();
  loss_.reset();
  safe_stop_.reset();
  record_.command.safe_stop = false;
}

void Coordinator::health(control::HealthKind kind, const std::string& subject,
                         const std::string& detail) {
  health_.push_back({kind, subject, detail});
}

void Coordinator::stop_safely(const std::string& subject, const std::string& why) {
  if (safe_stop_.command(subject, why, health_)) record_.command.safe_stop = true;
}

void Coordinator::shift_consensus(const std::vector<control::StageReference>& ref) {
  const bool shift = scenario_.admm.shift_consensus_with_reference && !first_tick_.cold() &&
                     last_ref_twist_.size() == ref.size();
  last_ref_twist_.resize(ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) {
    Vector6 twist;
    twist << ref[k].base_linear_velocity, ref[k].base_angular_velocity;
    if (shift && k >= 1) admm_.shift_z(static_cast<int>(k), twist - last_ref_twist_[k]);
    last_ref_twist_[k] = twist;
  }
}

int Coordinator::begin_tick(const control::RobotState& s, std::int64_t tick) {
  const auto t0 = clock::Steady::now();
  start_record(tick, s.time);
  iteration_ = 0;
  planned_ =
      first_tick_.cold() ? scenario_.admm.first_tick_iterations : scenario_.admm.max_iterations;
  const int nj = robot_.num_joints();
  if (!first_tick_.have_command())
    record_.command.q_des = s.q.tail(nj);  // hold the posture until answered
  const control::MotionCommand& c = commands_.update(s.time);
  references_->set_command({c.forward, c.lateral, c.yaw_rate});
  references_->set_pose(c.trunk_height, c.roll, c.pitch);
  if (c.gait) references_->set_gait(*c.gait, s.time);
  references_->set_end_effector(c, s.time);
  const std::vector<control::StageReference> ref = references_->make(s.time, s.q, s.v);
  shift_consensus(ref);
  set_tick_inputs(s, tick, ref);
  fill_iterates();
  record_.reference_time = clock::seconds_since(t0);
  return planned_;
}

void Coordinator::start_record(std::int64_t tick, double sim_time) {
  control::TickRecord& r = record_;
  r.tick = tick;
  r.sim_time = sim_time;
  r.iterations = 0;
  r.stop_reason = StopReason::kIterationCap;
  r.converged = false;
  r.missing_answers = 0;
  r.primal_residual.clear();
  r.dual_residual.clear();
  r.rho.clear();
  r.critical_compute.clear();
  r.critical_cpu.clear();
  r.round_trip.clear();
  r.solve_time.assign(num_solvers(), 0.0);
  r.solver_busy_time.assign(num_solvers(), 0.0);
  r.coordinator_time = 0;
  health_.clear();
}

void Coordinator::set_tick_inputs(const control::RobotState& s, std::int64_t tick,
                                  const std::vector<control::StageReference>& ref) {
  // Everything but the ADMM terms is the same for every solver and for the whole tick.
  for (control::AdmmIterate& it : iterates_) {
    it.tick = tick;
    it.sim_time = s.time;
    it.q = s.q;
    it.v = s.v;
    it.reference = ref;
    it.admm.sigma = scenario_.admm.sigma;
    for (int d = 0; d < 6; ++d) it.admm.twist_weight[d] = scenario_.admm.twist_weight[d];
    it.max_ipopt_iterations = first_tick_.cold() ? scenario_.admm.first_tick_ipopt_iterations
                                                 : scenario_.admm.ipopt_iterations;
    it.cold_ipopt_iterations = scenario_.admm.first_tick_ipopt_iterations;  // a (re)started solver
    it.time_budget = 0;
  }
}

void Coordinator::fill_iterates() {
  for (std::size_t i = 0; i < iterates_.size(); ++i) {
    iterates_[i].iteration = iteration_;
    admm_.inputs(static_cast<int>(i), iterates_[i].admm);
  }
  answered_.assign(answered_.size(), false);
}

void Coordinator::set_live_command(const control::MotionCommand& command) {
  commands_.set_live(command, record_.sim_time);
}

bool Coordinator::accept(const control::SubsystemSolution& a) {
  if (a.tick != record_.tick || a.iteration != iteration_) return false;
  const std::size_t S = static_cast<std::size_t>(admm_.num_stages()) + 1;
  if (a.base_twist.size() != S || a.free_twist.size() != S - 1 || a.mobility.size() != S - 1 ||
      a.wrench.size() != S - 1 || a.tau.size() != a.q_next.size() ||
      a.tau.size() != a.v_next.size() ||
      static_cast<std::size_t>(a.tau.size()) != a.joint_index.size())
    return false;
  for (int i = 0; i < num_solvers(); ++i) {
    if (scenario_.solvers[i] != a.subsystem) continue;
    if (answered_[i]) return false;  // a duplicate
    answers_[i] = a;
    answered_[i] = true;
    return true;
  }
  return false;
}

bool Coordinator::all_answered() const {
  for (bool a : answered_) {
    if (!a) return false;
  }
  return true;
}

std::vector<std::string> Coordinator::missing() const {
  std::vector<std::string> m;
  for (int i = 0; i < num_solvers(); ++i) {
    if (!answered_[i]) m.push_back(scenario_.solvers[i]);
  }
  return m;
}

void Coordinator::stitch(const control::SubsystemSolution& a) {
  control::JointCommand& c = record_.command;
  const int nj = robot_.num_joints();
  for (std::size_t j = 0; j < a.joint_index.size(); ++j) {
    const int at = a.joint_index[j];
    if (at < 0 || at >= nj) continue;  // not a joint of this robot: never applied
    c.tau_ff[at] = a.tau[j];
    c.q_des[at] = a.q_next[j];
    c.v_des[at] = a.v_next[j];
  }
}

bool Coordinator::end_iteration(double round_trip_s) {
  const auto t0 = clock::Steady::now();
  record_.round_trip.push_back(round_trip_s);
  bool more = false;
  if (take_answers()) {
    more = update_admm();
  } else {
    // A missing, failed or held-back subsystem ends the tick without an ADMM update, so that one
    // bad or missing iterate does not poison the duals; its joints follow its last plan meanwhile.
    judge_missing();
  }
  record_.coordinator_time += clock::seconds_since(t0);
  return more;
}

bool Coordinator::take_answers() {
  control::TickRecord& r = record_;
  double critical = 0, critical_cpu = 0;
  bool ok = true;
  for (int i = 0; i < num_solvers(); ++i) {
    if (!answered_[i]) {
      ++r.missing_answers;
      r.stop_reason = StopReason::kSolverTimeout;
      ok = false;
      continue;
    }
    silent_[i].answered(health_);
    const control::SubsystemSolution& a = answers_[i];
    r.solve_time[i] += a.solve_time;
    r.solver_busy_time[i] += a.receive_to_send;
    critical = std::max(critical, a.receive_to_send);
    critical_cpu = std::max(critical_cpu, a.receive_to_send_cpu);
    if (probation_[i].holds_back(a.cold_start, first_tick_.cold(), health_)) {
      ok = false;  // its joints from its plan, no ADMM update
      continue;
    }
    if (a.usable) {
      stitch(a);
      plans_[i].keep(a, r.sim_time);
    } else {
      r.stop_reason = StopReason::kSolverFailed;
      ok = false;
    }
  }
  r.critical_compute.push_back(critical);
  r.critical_cpu.push_back(critical_cpu);
  return ok;
}

void Coordinator::judge_missing() {
  const double now = record_.sim_time;
  for (int i = 0; i < num_solvers(); ++i) {
    PlanHold& plan = plans_[i];
    if (plan.plan_time() == now) continue;  // its answer of this tick is in the command
    const bool missing = !answered_[i];
    const char* why = missing              ? "no answer"
                      : answers_[i].usable ? "a cold start, on probation"
                                           : "an unusable answer";
    if (missing && silent_[i].missed(plan.plan_time(), health_)) loss_.lost();
    if (!plan.command(now, why, record_.command, health_) && first_tick_.have_command())
      stop_safely(scenario_.solvers[i], plan.ran_out());
  }
}

bool Coordinator::update_admm() {
  control::TickRecord& r = record_;
  admm_.update(answers_);
  r.primal_residual.push_back(admm_.primal_residual());
  r.dual_residual.push_back(admm_.dual_residual());
  r.rho.push_back(admm_.rho());
  ++iteration_;
  r.converged = admm_.converged();
  bool more = iteration_ < planned_;
  if (r.converged && !first_tick_.cold()) {
    r.stop_reason = StopReason::kConverged;
    more = false;
  } else if (!more) {
    r.stop_reason = r.converged ? StopReason::kConverged : StopReason::kIterationCap;
  }
  if (more) fill_iterates();
  return more;
}

const control::TickRecord& Coordinator::finish_tick(double tick_time_s) {
  control::TickRecord& r = record_;
  if (!first_tick_.cold() && loss_.end_tick()) stop_safely("coordinator", loss_.why());
  // No solver answered at all in the tick (every one missed its first iteration: a missing
  // answer ends the tick). A tick that ended on a timeout while another solver answered is not
  // one: the first tick is over, and a solver still without a plan means the safe stop.
  const bool nobody_answered = iteration_ == 0 && r.missing_answers == num_solvers();
  first_tick_.end_tick(nobody_answered);
  r.iterations = iteration_;
  r.tick_time = tick_time_s;
  return r;
}

}  // namespace concord::coordinator
