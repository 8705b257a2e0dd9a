#include "coordinator/coordinator_node.hpp"

#include <cstdio>

#include <concord/health_t.hpp>

#include "common/clock/clock.hpp"
#include "common/messages/translate.hpp"
#include "concord/lcm/channels.hpp"
#include "concord/lcm/receive.hpp"

namespace concord::coordinator {

CoordinatorNode::CoordinatorNode(lcm::LCM& lcm, Coordinator& coordinator, Dispatch dispatch,
                                 TickRunner::Output output)
    : CoordinatorNode(lcm, coordinator, dispatch, Deadlines::lockstep(coordinator.scenario()),
                      std::move(output)) {}

CoordinatorNode::CoordinatorNode(lcm::LCM& lcm, Coordinator& coordinator, Dispatch dispatch,
                                 const Deadlines& deadlines, TickRunner::Output output,
                                 std::int64_t run_id)
    : lcm_(lcm),
      coordinator_(coordinator),
      runner_(coordinator, *this, dispatch, deadlines, output),
      output_(std::move(output)),
      run_id_(run_id),
      filter_(run_id) {
  subscriptions_.push_back(lcm_.subscribe(channels::ROBOT_STATE, &CoordinatorNode::on_state, this));
  subscriptions_.push_back(
      lcm_.subscribe(channels::MOTION_COMMAND, &CoordinatorNode::on_motion_command, this));
  for (const auto& s : coordinator_.solvers()) {
    subscriptions_.push_back(
        lcm_.subscribe(channels::subsystem_solution(s), &CoordinatorNode::on_answer, this));
    iterate_channels_.push_back(channels::admm_iterate(s));
  }
  iterate_msgs_.resize(coordinator_.solvers().size());
  iterate_seq_.assign(coordinator_.solvers().size(), 0);
}

CoordinatorNode::~CoordinatorNode() {
  for (auto* s : subscriptions_) lcm_.unsubscribe(s);
}

void CoordinatorNode::on_state(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  // Checked as it arrives, so that only a usable state replaces the one waiting: only the newest
  // matters, but a hostile or stale message must not push a real one out.
  const int nj = coordinator_.robot().num_joints();
  const int nf = static_cast<int>(coordinator_.scenario().config.robot.feet.size());
  const lcmutil::Receipt r = lcmutil::receive(filter_, channels::ROBOT_STATE, rbuf->data,
                                              rbuf->data_size, incoming_, nj, nf);
  if (r.ok()) {
    std::swap(state_msg_, incoming_);
    state_pending_ = true;
  } else if (r.verdict == lcmutil::Verdict::kForeign) {
    tell_foreign("robot state", channels::ROBOT_STATE);
  } else if (r.verdict == lcmutil::Verdict::kInvalid && !r.undecodable && output_.event &&
             lcmutil::Throttle{10, 0}.tells(++told_invalid_states_)) {
    output_.event("dropped a robot state: " + r.error);
  }
}

void CoordinatorNode::on_answer(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  // Every answer counts: they must not overwrite each other.
  answer_queue_.emplace_back(channel,
                             std::string(static_cast<const char*>(rbuf->data), rbuf->data_size));
}

void CoordinatorNode::on_motion_command(const lcm::ReceiveBuffer* rbuf,
                                        const std::string& channel) {
  const lcmutil::Receipt r =
      lcmutil::receive(filter_, channel, rbuf->data, rbuf->data_size, motion_msg_);
  if (r.undecodable) return;
  if (r.verdict == lcmutil::Verdict::kForeign) {
    tell_foreign("motion command", channel);
    return;
  }
  if (!r.ok()) {
    if (output_.event)
      output_.event("dropped a motion command: " + filter_.counts(channel).last_error);
    return;
  }
  control::MotionCommand c;
  messages::from_message(motion_msg_, c);
  coordinator_.set_live_command(c);
}

bool CoordinatorNode::stopping() const { return stop_ && stop_->load(); }

void CoordinatorNode::tell_foreign(const std::string& what, const std::string& channel) {
  const std::uint64_t n = filter_.total_foreign();
  if (!output_.event || !kDropLines.tells(n)) return;
  output_.event("dropped a " + what + " of another run on " + channel + " (run id " +
                std::to_string(filter_.counts(channel).last_foreign_run_id) + ", this run's " +
                std::to_string(run_id_) + ") [" + std::to_string(n) + " of another run so far" +
                (kDropLines.last_one_by_one(n) ? "; from now on every 100th is told" : "") + "]");
}

void CoordinatorNode::send(int i, const control::AdmmIterate& iterate) {
  concord::admm_iterate_t& m = iterate_msgs_[i];
  messages::to_message(iterate, m);
  m.utime = clock::wall_utime();
  m.seq = iterate_seq_[i]++;
  m.run_id = run_id_;
  lcm_.publish(iterate_channels_[i], &m);
}

void CoordinatorNode::receive(double max_wait_s) {
  lcm_.handleTimeout(std::max(1, static_cast<int>(1000 * max_wait_s)));
  take_answers();
}

void CoordinatorNode::take_answers() {
  for (const auto& [channel, bytes] : answer_queue_) {
    const lcmutil::Receipt r =
        lcmutil::receive(filter_, channel, bytes.data(), bytes.size(), answer_msg_);
    if (r.undecodable) continue;
    if (r.verdict == lcmutil::Verdict::kForeign) {
      tell_foreign("solver answer", channel);
      continue;
    }
    if (!r.ok()) {
      // Told for the first ones and every 100th: a flood must not flood the log.
      const std::uint64_t n = filter_.total_dropped();
      if (output_.event && r.verdict == lcmutil::Verdict::kInvalid && kDropLines.tells(n))
        output_.event("dropped an invalid message on " + channel + ": " + r.error + " [" +
                      std::to_string(n) + " dropped so far]");
      continue;
    }
    messages::from_message(answer_msg_, answer_);
    coordinator_.accept(answer_);  // answers to other ticks or iterations are late: ignored
  }
  answer_queue_.clear();
}

bool CoordinatorNode::handle_state() {
  state_pending_ = false;
  messages::from_message(state_msg_, state_);
  switch (runner_.on_state(state_, state_msg_.tick)) {
    case TickRunner::Outcome::kCommand:
      publish_tick();
      return true;
    case TickRunner::Outcome::kRepeatCommand:
      publish_command();
      return true;
    case TickRunner::Outcome::kStopped:
      return false;
  }
  return false;
}

void CoordinatorNode::publish_command() {
  command_msg_.utime = clock::wall_utime();
  command_msg_.seq = seq_command_++;
  command_msg_.run_id = run_id_;
  lcm_.publish(channels::JOINT_COMMAND, &command_msg_);
}

void CoordinatorNode::publish_tick() {
  const control::TickRecord& r = runner_.record();
  // The scenario's pushes, before this tick's command: a lockstep simulator reads them before it
  // steps on the command.
  for (const config::Push& p :
       config::take_due_pushes(coordinator_.scenario().pushes, r.sim_time, next_push_)) {
    concord::sim_control_t m{};
    m.utime = clock::wall_utime();
    m.seq = seq_push_++;
    m.run_id = run_id_;
    m.action = concord::sim_control_t::ACTION_PUSH;
    for (int d = 0; d < 3; ++d) m.force[d] = p.force[d];
    m.duration = p.duration;
    lcm_.publish(channels::SIM_CONTROL, &m);
    if (output_.event) {
      char text[160];
      std::snprintf(text, sizeof text, "push (%.0f, %.0f, %.0f) N for %.2f s at t = %.2f s",
                    p.force[0], p.force[1], p.force[2], p.duration, r.sim_time);
      output_.event(text);
    }
  }
  messages::to_message(r.command, r.tick, command_msg_);
  publish_command();
  for (const control::HealthEvent& e : coordinator_.health_events()) {
    concord::health_t m;
    m.utime = clock::wall_utime();
    m.seq = seq_health_++;
    m.run_id = run_id_;
    messages::to_message(e, "coordinator", r.sim_time, r.tick, m);
    lcm_.publish(channels::HEALTH, &m);
    if (output_.event) output_.event(e.subject + ": " + e.detail);
  }
  messages::to_message(r, static_cast<std::int64_t>(filter_.total_dropped()), status_msg_);
  status_msg_.utime = clock::wall_utime();
  status_msg_.seq = seq_status_++;
  status_msg_.run_id = run_id_;
  lcm_.publish(channels::ADMM_STATUS, &status_msg_);
  if (coordinator_.command_changed()) {
    messages::to_message(coordinator_.active_command(), r.sim_time, active_msg_);
    active_msg_.utime = clock::wall_utime();
    active_msg_.seq = seq_active_++;
    active_msg_.run_id = run_id_;
    lcm_.publish(channels::MOTION_COMMAND_ACTIVE, &active_msg_);
  }
  messages::to_message(r, timing_msg_);
  timing_msg_.utime = clock::wall_utime();
  timing_msg_.seq = seq_timing_++;
  timing_msg_.run_id = run_id_;
  lcm_.publish(channels::MPC_TIMING, &timing_msg_);
  if (output_.info && runner_.ticks() % 100 == 0) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "tick %lld t %.2f s: %d ADMM iterations, tick %.2f ms, primal residual %.2e",
                  static_cast<long long>(r.tick), r.sim_time, r.iterations, 1e3 * r.tick_time,
                  r.primal_residual.empty() ? 0.0 : r.primal_residual.back());
    output_.info(text);
  }
}

bool CoordinatorNode::spin_once(int timeout_ms) {
  if (!state_pending_) {
    lcm_.handleTimeout(timeout_ms);
    take_answers();  // late answers: offered, and ignored
  }
  return state_pending_ && !stopping() && handle_state();
}

void CoordinatorNode::run() {
  while (!stopping() && !safe_stopped()) spin_once(100);
}

std::string CoordinatorNode::summary() const {
  char text[200];
  std::snprintf(text, sizeof text,
                "%lld ticks, %lld with a solver fallback, %lld iterates re-sent, dropped %llu "
                "messages (%llu of another run)%s",
                static_cast<long long>(runner_.ticks()),
                static_cast<long long>(runner_.fallbacks()),
                static_cast<long long>(runner_.resends()),
                static_cast<unsigned long long>(filter_.total_dropped()),
                static_cast<unsigned long long>(filter_.total_foreign()),
                safe_stopped() ? "; ended in the safe stop" : "");
  return text;
}

}  // namespace concord::coordinator
