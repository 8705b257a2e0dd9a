#include "simulator/simulator_node.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include <concord/health_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/sim_control_t.hpp>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/receive.hpp"
#include "concord/lcm/validate.hpp"
#include "common/clock/clock.hpp"
#include "common/messages/translate.hpp"

namespace concord::simulator {

namespace {

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

}  // namespace

SimulatorNode::SimulatorNode(lcm::LCM& lcm, SimulatorCore& core, std::int64_t run_id)
    : lcm_(lcm), core_(core), run_id_(run_id), filter_(run_id), start_(SteadyClock::now()) {
  if (!lcm_.good()) throw std::runtime_error("LCM is not initialized (bad URL or no network)");
  command_sub_ = lcm_.subscribe(channels::JOINT_COMMAND, &SimulatorNode::on_command, this);
  control_sub_ = lcm_.subscribe(channels::SIM_CONTROL, &SimulatorNode::on_control, this);
  if (!command_sub_ || !control_sub_) throw std::runtime_error("LCM subscription failed");
}

SimulatorNode::~SimulatorNode() {
  if (command_sub_) lcm_.unsubscribe(command_sub_);
  if (control_sub_) lcm_.unsubscribe(control_sub_);
}

void SimulatorNode::set_frame_callback(std::function<bool()> frame, double period) {
  frame_ = std::move(frame);
  frame_period_ = seconds(period);
  next_frame_ = SteadyClock::now();
}

bool SimulatorNode::stopping() const {
  return frame_stop_ || (stop_ && stop_->load(std::memory_order_relaxed));
}

double SimulatorNode::clock_now() const {
  return core_.options().real_time_factor * clock::seconds_since(start_);
}

void SimulatorNode::on_command(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  concord::joint_command_t msg;
  const lcmutil::Receipt r =
      lcmutil::receive(filter_, channel, rbuf->data, rbuf->data_size, msg, core_.num_joints());
  switch (r.verdict) {
    case lcmutil::Verdict::kInvalid:
      core_.drop(Drop::kInvalid, r.error);
      return;
    case lcmutil::Verdict::kStale:
      core_.drop(Drop::kStale, "seq " + std::to_string(msg.seq) + " after seq " +
                                   std::to_string(r.last_seq.value_or(-1)));
      return;
    case lcmutil::Verdict::kForeign:
      core_.drop(Drop::kForeign, "run id " + std::to_string(msg.run_id) + ", this run's " +
                                     std::to_string(run_id_));
      return;
    case lcmutil::Verdict::kOk:
      break;
  }
  // Lockstep waits for every tick's command, realtime for the first one's.
  if (core_.options().clock == Clock::kLockstep || awaiting_) {
    if (!awaiting_ || msg.tick != awaited_tick_) {
      core_.drop(Drop::kMismatched, "tick " + std::to_string(msg.tick) + " while awaiting tick " +
                                        std::to_string(awaited_tick_));
      return;
    }
    awaiting_ = false;
    got_command_ = true;
  }
  JointCommand command;
  messages::from_message(msg, command);
  core_.apply(command, clock_now(), msg.tick);
}

void SimulatorNode::on_control(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  concord::sim_control_t msg;
  const lcmutil::Receipt r = lcmutil::receive(filter_, channel, rbuf->data, rbuf->data_size, msg);
  switch (r.verdict) {
    case lcmutil::Verdict::kInvalid:
      core_.drop_control(r.error);
      return;
    case lcmutil::Verdict::kStale:
      core_.drop_control("stale: seq " + std::to_string(msg.seq) + " after seq " +
                         std::to_string(r.last_seq.value_or(-1)));
      return;
    case lcmutil::Verdict::kForeign:
      core_.drop_control("foreign: run id " + std::to_string(msg.run_id) + ", this run's " +
                         std::to_string(run_id_));
      return;
    case lcmutil::Verdict::kOk:
      break;
  }
  if (msg.action == concord::sim_control_t::ACTION_RESET) {
    try {
      core_.reset(msg.keyframe);
    } catch (const std::exception& e) {
      core_.drop_control(e.what());
      return;
    }
    state_changed_ = true;
  } else {
    core_.push(Eigen::Vector3d(msg.force[0], msg.force[1], msg.force[2]), msg.duration);
  }
}

void SimulatorNode::publish_state() {
  concord::robot_state_t msg;
  messages::to_message(core_.state(), core_.tick(), msg);
  msg.seq = seq_;
  msg.run_id = run_id_;
  msg.utime = clock::wall_utime();
  if (lcm_.publish(channels::ROBOT_STATE, &msg) != 0)
    throw std::runtime_error(std::string("LCM cannot publish on ") + channels::ROBOT_STATE);
  ++seq_;
}

void SimulatorNode::publish_health(const HealthEvent& e) {
  concord::health_t msg;
  msg.utime = clock::wall_utime();
  msg.seq = health_seq_++;
  msg.run_id = run_id_;
  messages::to_message(e, "simulator", core_.sim_time(), core_.tick(), msg);
  lcm_.publish(channels::HEALTH, &msg);  // best effort: the event line is printed as well
}

void SimulatorNode::maybe_frame() {
  if (!frame_ || frame_stop_) return;
  const SteadyClock::time_point now = SteadyClock::now();
  if (now < next_frame_) return;
  if (!frame_()) frame_stop_ = true;
  // A slow display (software OpenGL) gets at most a fifth of the time, so the simulation goes on.
  const SteadyClock::time_point end = SteadyClock::now();
  next_frame_ = end + std::max(frame_period_, 4 * (end - now));
}

void SimulatorNode::pump(SteadyClock::time_point until, const std::function<bool()>& done) {
  for (;;) {
    if ((done && done()) || stopping()) return;
    const SteadyClock::time_point now = SteadyClock::now();
    if (now >= until) return;
    const auto remaining = std::chrono::duration_cast<std::chrono::microseconds>(until - now);
    const int ms = static_cast<int>(remaining.count() / 1000);
    errno = 0;
    const int handled = lcm_.handleTimeout(ms);
    if (handled < 0) {
      if (errno == EINTR || stopping()) continue;
      throw std::runtime_error("LCM failed while receiving messages");
    }
    // Below a millisecond handleTimeout(0) only polls: sleep the rest.
    if (handled == 0 && ms == 0) std::this_thread::sleep_until(until);
  }
}

int SimulatorNode::run() {
  start_ = SteadyClock::now();
  return core_.options().clock == Clock::kLockstep ? run_lockstep() : run_realtime();
}

bool SimulatorNode::await_command() {
  const SimulatorOptions& options = core_.options();
  awaiting_ = true;
  awaited_tick_ = core_.tick();
  got_command_ = false;
  const SteadyClock::time_point wait_start = SteadyClock::now();
  const SteadyClock::time_point give_up = wait_start + seconds(options.command_timeout);
  SteadyClock::time_point republish = wait_start + seconds(options.republish_period);
  while (!got_command_) {
    SteadyClock::time_point until = std::min(republish, give_up);
    if (frame_) until = std::min(until, next_frame_);
    pump(until, [this] { return got_command_ || state_changed_; });
    if (stopping() || got_command_) break;
    const SteadyClock::time_point now = SteadyClock::now();
    if (state_changed_ || now >= republish) {
      state_changed_ = false;
      publish_state();  // same tick, new seq
      republish = now + seconds(options.republish_period);
    }
    if (now >= give_up) {
      char line[160];
      std::snprintf(
          line, sizeof(line), "no joint command for tick %lld in %g s (%s clock; exit 3 at rest)",
          static_cast<long long>(awaited_tick_), options.command_timeout, to_string(options.clock));
      publish_health({control::HealthKind::kPeerSilent, "coordinator", line});
      core_.safe_stop(line);
      timed_out_ = true;
      break;
    }
    maybe_frame();
  }
  awaiting_ = false;
  state_changed_ = false;
  return got_command_;
}

bool SimulatorNode::run_safe_stop_tick(SteadyClock::duration period) {
  if (timed_out_ && core_.at_rest()) return false;
  pump(SteadyClock::now() + period);  // resets and pushes still count; commands are ignored
  if (stopping()) return true;
  core_.advance_tick();
  publish_state();
  maybe_frame();
  return true;
}

int SimulatorNode::run_lockstep() {
  const SteadyClock::duration period = seconds(core_.substeps() * core_.timestep());
  publish_state();
  for (;;) {
    if (core_.finished() || stopping()) return timed_out_ ? EXIT_COMMAND_TIMEOUT : 0;
    if (core_.in_safe_stop()) {
      // Nobody is waited for: the ticks follow the wall clock, so that the logger keeps up.
      if (!run_safe_stop_tick(period)) return EXIT_COMMAND_TIMEOUT;
      continue;
    }
    if (!await_command()) continue;  // a stop, or the safe stop
    core_.advance_tick();
    publish_state();
    maybe_frame();
  }
}

int SimulatorNode::run_realtime() {
  // Wall-clock seconds per timestep: the timestep slowed (or sped up) by the real-time factor.
  const double dt = core_.timestep() / core_.options().real_time_factor;
  const SteadyClock::duration period = seconds(core_.substeps() * dt);
  // The clock starts with the first command: the controller's cold first tick (seconds) must not
  // eat into the run.
  publish_state();
  if (!await_command()) {
    while (core_.in_safe_stop() && !stopping() && !core_.finished() && run_safe_stop_tick(period)) {
    }
    return timed_out_ ? EXIT_COMMAND_TIMEOUT : 0;
  }
  SteadyClock::time_point t0 = SteadyClock::now();
  std::int64_t i = 0;  // timesteps since t0
  while (!core_.finished() && !stopping()) {
    // Timestep i covers [i dt, (i + 1) dt]: take it once the wall clock is there.
    const SteadyClock::time_point due = t0 + seconds(static_cast<double>(i + 1) * dt);
    pump(due);
    if (stopping()) break;
    const SteadyClock::time_point now = SteadyClock::now();
    if (now - due > period) {
      if (behind_count_++ == 0) {
        char line[160];
        std::snprintf(line, sizeof(line),
                      "running behind its clock (%.0f ms late at t = %.3f s); continuing at the "
                      "pace the machine allows",
                      std::chrono::duration<double, std::milli>(now - due).count(),
                      core_.sim_time());
        core_.event(line);
      }
      t0 += now - due;  // do not race to catch up
    }
    core_.check_deadline(clock_now());
    if (core_.step()) publish_state();
    ++i;
    maybe_frame();
  }
  return 0;
}

}  // namespace concord::simulator
