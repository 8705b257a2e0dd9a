#include "coordinator/coordinator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/clock/clock.hpp"
#include "coordinator/plan_fallback.hpp"

namespace concord::coordinator {

using control::StopReason;

Coordinator::Coordinator(const config::Scenario& scenario)
    : scenario_(scenario),
      robot_(rbd::build_model(scenario.config.robot.urdf, {{}, 1.0, scenario.config.robot.feet})),
      admm_(scenario.admm, static_cast<int>(scenario.solvers.size()), scenario.config.ocp.stage_dt),
      commands_(scenario) {
  references_ = std::make_unique<ReferenceGenerator>(scenario_.config, robot_);
  references_->scheduler().start(scenario_.stand);
  const int n = num_solvers();
  iterates_.resize(n);
  for (int i = 0; i < n; ++i) iterates_[i].subsystem = scenario_.solvers[i];
  answers_.resize(n);
  answered_.assign(n, false);
  plans_.resize(n);
  plan_time_.assign(n, -1.0);
  missed_ticks_.assign(n, 0);
  told_fallback_at_.assign(n, -1.0);
  fallbacks_since_told_.assign(n, 0);
  probation_.assign(n, 0);
  lost_.assign(
      static_cast<std::size_t>(std::max(1.0, std::round(kLossWindow * scenario_.mpc_rate))), false);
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
  first_ = true;
  have_command_ = false;
  last_ref_twist_.clear();
  plan_time_.assign(plan_time_.size(), -1.0);
  missed_ticks_.assign(missed_ticks_.size(), 0);
  probation_.assign(probation_.size(), 0);
  lost_next_ = lost_filled_ = lost_in_window_ = 0;
  record_.command.safe_stop = false;
}

bool Coordinator::losing_too_many() {
  if (lost_filled_ == lost_.size()) {
    lost_in_window_ -= lost_[lost_next_] ? 1 : 0;
  } else {
    ++lost_filled_;
  }
  lost_[lost_next_] = lost_this_tick_;
  lost_in_window_ += lost_this_tick_ ? 1 : 0;
  lost_next_ = (lost_next_ + 1) % lost_.size();
  lost_this_tick_ = false;
  return static_cast<double>(lost_in_window_) > kLossShare * static_cast<double>(lost_.size());
}

void Coordinator::health(control::HealthKind kind, const std::string& subject,
                         const std::string& detail) {
  health_.push_back({kind, subject, detail});
}

void Coordinator::stop_safely(const std::string& subject, const std::string& why) {
  if (record_.command.safe_stop) return;  // said once
  record_.command.safe_stop = true;
  health(control::HealthKind::kSafeStop, subject, why);
}

void Coordinator::shift_consensus(const std::vector<control::StageReference>& ref) {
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

int Coordinator::begin_tick(const control::RobotState& s, std::int64_t tick) {
  const auto t0 = clock::Steady::now();
  start_record(tick, s.time);
  iteration_ = 0;
  planned_ = first_ ? scenario_.admm.first_tick_iterations : scenario_.admm.max_iterations;
  const int nj = robot_.num_joints();
  if (!have_command_) record_.command.q_des = s.q.tail(nj);  // hold the posture until answered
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
    it.admm.wrench_weight = scenario_.admm.wrench_weight_of(it.subsystem);
    it.max_ipopt_iterations =
        first_ ? scenario_.admm.first_tick_ipopt_iterations : scenario_.admm.ipopt_iterations;
    it.cold_ipopt_iterations = scenario_.admm.first_tick_ipopt_iterations;  // a (re)started solver
    it.time_budget = 0;
  }
}

void Coordinator::fill_iterates() {
  const int S = admm_.num_stages() + 1;
  for (std::size_t i = 0; i < iterates_.size(); ++i) {
    control::AdmmInputs& a = iterates_[i].admm;
    iterates_[i].iteration = iteration_;
    a.rho = admm_.rho();
    a.z.resize(S);
    a.y.resize(S);
    a.wrench.resize(S - 1);
    for (int k = 0; k < S; ++k) {
      a.z[k] = admm_.z(k);
      a.y[k] = admm_.y(static_cast<int>(i), k);
      if (k < S - 1) a.wrench[k] = admm_.wrench(static_cast<int>(i), k);
    }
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

bool Coordinator::fall_back(int i) {
  if (plan_time_[i] < 0) return false;
  return command_from_plan(plans_[i], scenario_.config.ocp.stage_dt,
                           record_.sim_time - plan_time_[i], scenario_.plan_hold, record_.command);
}

bool Coordinator::end_iteration(double round_trip_s) {
  const auto t0 = clock::Steady::now();
  control::TickRecord& r = record_;
  r.round_trip.push_back(round_trip_s);
  double critical = 0, critical_cpu = 0;
  bool ok = true;
  for (int i = 0; i < num_solvers(); ++i) {
    const std::string& name = scenario_.solvers[i];
    if (answered_[i] && missed_ticks_[i] > 0) {
      if (missed_ticks_[i] >= kSilentTicks) {
        health(control::HealthKind::kPeerBack, name,
               "answers again after " + std::to_string(missed_ticks_[i]) + " ticks without");
      }
      missed_ticks_[i] = 0;
    }
    if (!answered_[i]) {
      ++r.missing_answers;
      r.stop_reason = StopReason::kSolverTimeout;
      ok = false;
      continue;
    }
    const control::SubsystemSolution& a = answers_[i];
    r.solve_time[i] += a.solve_time;
    r.solver_busy_time[i] += a.receive_to_send;
    critical = std::max(critical, a.receive_to_send);
    critical_cpu = std::max(critical_cpu, a.receive_to_send_cpu);
    if (a.cold_start && !first_ && probation_[i] == 0) {
      probation_[i] = kProbationTicks;
      health(control::HealthKind::kPeerBack, name,
             "a cold start (a new process?): its answers used after " +
                 std::to_string(kProbationTicks) + " ticks");
    }
    if (probation_[i] > 0) {
      --probation_[i];
      ok = false;  // its joints from its plan, no ADMM update (below)
      continue;
    }
    if (a.usable) {
      stitch(a);
      plans_[i] = a;
      plan_time_[i] = r.sim_time;
    } else {
      r.stop_reason = StopReason::kSolverFailed;
      ok = false;
    }
  }
  r.critical_compute.push_back(critical);
  r.critical_cpu.push_back(critical_cpu);
  if (!ok) {
    // A missing or failed subsystem ends the tick without an ADMM update, so that one bad or
    // missing iterate does not poison the duals; its joints follow its last plan meanwhile.
    for (int i = 0; i < num_solvers(); ++i) {
      if (plan_time_[i] == r.sim_time) continue;  // its answer of this tick is in the command
      const std::string& name = scenario_.solvers[i];
      const bool missing = !answered_[i];
      const char* why = missing              ? "no answer"
                        : answers_[i].usable ? "a cold start, on probation"
                                             : "an unusable answer";
      if (missing && missed_ticks_[i] == 0) lost_this_tick_ = true;
      if (missing && ++missed_ticks_[i] == kSilentTicks) {
        char text[120];
        std::snprintf(text, sizeof text, "no answer for %d ticks (the last usable at t = %.3f s)",
                      kSilentTicks, plan_time_[i]);
        health(control::HealthKind::kPeerSilent, name, text);
      }
      if (fall_back(i)) {
        // One line per solver and second of fallbacks, with their count.
        ++fallbacks_since_told_[i];
        if (told_fallback_at_[i] < 0 || r.sim_time >= told_fallback_at_[i] + 1.0) {
          char text[200];
          std::snprintf(text, sizeof text,
                        "%s: its joints from its plan of t = %.3f s (%d tick(s) from its plans "
                        "since the last such line)",
                        why, plan_time_[i], fallbacks_since_told_[i]);
          health(control::HealthKind::kFallback, name, text);
          told_fallback_at_[i] = r.sim_time;
          fallbacks_since_told_[i] = 0;
        }
      } else if (have_command_) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "%s has not answered usably since t = %.3f s: its plan ran out (plan_hold "
                      "%.2f s)",
                      name.c_str(), plan_time_[i], scenario_.plan_hold);
        stop_safely(name, text);
      }
    }
    r.coordinator_time += clock::seconds_since(t0);
    return false;
  }
  admm_.update(answers_);
  r.primal_residual.push_back(admm_.primal_residual());
  r.dual_residual.push_back(admm_.dual_residual());
  r.rho.push_back(admm_.rho());
  ++iteration_;
  r.converged = admm_.converged();
  bool more = iteration_ < planned_;
  if (r.converged && !first_) {
    r.stop_reason = StopReason::kConverged;
    more = false;
  } else if (!more) {
    r.stop_reason = r.converged ? StopReason::kConverged : StopReason::kIterationCap;
  }
  if (more) fill_iterates();
  r.coordinator_time += clock::seconds_since(t0);
  return more;
}

const control::TickRecord& Coordinator::finish_tick(double tick_time_s) {
  control::TickRecord& r = record_;
  if (!first_ && losing_too_many()) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "answers lost in %zu of the last %zu ticks (more than %.0f %%): the links lose "
                  "too much to control the robot",
                  lost_in_window_, lost_.size(), 100 * kLossShare);
    stop_safely("coordinator", text);
  }
  const bool nobody_answered = r.stop_reason == StopReason::kSolverTimeout;
  have_command_ = have_command_ || !nobody_answered;
  first_ = first_ && nobody_answered;  // retry cold if nobody answered
  r.iterations = iteration_;
  r.tick_time = tick_time_s;
  return r;
}

}  // namespace concord::coordinator
