#pragma once
// The simulator process's LCM wiring and clocks around SimulatorCore: publishes robot_state_t on
// ROBOT_STATE, receives joint_command_t on JOINT_COMMAND and sim_control_t on SIM_CONTROL (raw
// subscriptions, lcmutil::decode, MessageFilter: invalid, stale, mismatched and foreign messages
// are counted and dropped, never applied). Every message it publishes carries its run id. Runs on
// the caller's thread; works on any LCM URL (memq:// in tests).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "concord/lcm/message_filter.hpp"
#include "simulator/simulator_core.hpp"

namespace concord::simulator {

/// Exit code of run() when the lockstep clock waited options().command_timeout for a command.
inline constexpr int EXIT_COMMAND_TIMEOUT = 3;

class SimulatorNode {
 public:
  /// Subscribes on lcm (which must be good() and outlive the node) and drives core. run_id: the
  /// launch's run id, stamped on every message published; received ones of another run are
  /// dropped (foreign).
  SimulatorNode(lcm::LCM& lcm, SimulatorCore& core, std::int64_t run_id = 0);
  ~SimulatorNode();
  SimulatorNode(const SimulatorNode&) = delete;
  SimulatorNode& operator=(const SimulatorNode&) = delete;

  /// A flag checked between steps and while waiting (a signal handler sets it): once true, run()
  /// returns 0 at the next occasion.
  void set_stop_flag(const std::atomic<bool>* stop) { stop_ = stop; }
  /// Called on the run() thread about every `period` s wall clock (less often when it is slow: it
  /// gets at most a fifth of the time), between steps and while waiting (the viewer); returning
  /// false stops the run as the stop flag does.
  void set_frame_callback(std::function<bool()> frame, double period = 1.0 / 60);

  /// Runs the configured clock until options().duration is simulated or a stop: returns 0, or
  /// EXIT_COMMAND_TIMEOUT when the lockstep clock waited options().command_timeout s (wall clock)
  /// for the command of a tick (with a message on the event output). The caller prints the summary.
  /// Throws std::runtime_error when LCM fails.
  ///
  /// Lockstep: publish the state of tick k; wait for a command with tick == k (other ticks are
  /// dropped as mismatched), re-publishing the same state (new seq) every republish_period s;
  /// apply it; step one control period; publish tick k + 1. Without a command for
  /// command_timeout s: the safe stop, run until the robot rests, then EXIT_COMMAND_TIMEOUT. In the
  /// safe stop nothing is waited for: the ticks follow the wall clock (so the logger keeps up).
  /// Realtime: the state of tick 0 published (and re-published) until its command, as in
  /// lockstep (the cold first tick takes seconds); from then on one timestep per timestep of wall
  /// clock (slept to), a state every control period, the newest valid command applied as it
  /// arrives, SimulatorCore::check_deadline at each step.
  int run();

  /// Publishes a health_t on HEALTH (source "simulator", the current tick and sim time).
  void publish_health(const HealthEvent& event);
  /// robot_state_t messages published so far (the next seq).
  std::int64_t published() const { return seq_; }
  const lcmutil::MessageFilter& filter() const { return filter_; }
  /// Times the realtime clock fell more than a control period behind the wall clock.
  int behind_count() const { return behind_count_; }

 private:
  using SteadyClock = std::chrono::steady_clock;

  void on_command(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_control(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void publish_state();
  bool stopping() const;
  /// s of the realtime clock: wall-clock seconds since the start times the real-time factor.
  double clock_now() const;
  /// Handles messages until `until` (wall clock), or earlier once done() is true or a stop.
  void pump(SteadyClock::time_point until, const std::function<bool()>& done = {});
  /// Calls the frame callback when due; false when it asked to stop.
  void maybe_frame();
  int run_lockstep();
  int run_realtime();
  /// Waits for the command of the current tick, re-publishing the state; true once it came and was
  /// applied. After command_timeout: the safe stop (timed_out_), false; false on a stop too.
  bool await_command();
  /// One paced tick of the safe stop; false once it rests after a timeout (time to exit 3).
  bool run_safe_stop_tick(SteadyClock::duration period);

  lcm::LCM& lcm_;
  SimulatorCore& core_;
  const std::int64_t run_id_;
  lcmutil::MessageFilter filter_;
  lcm::Subscription* command_sub_ = nullptr;
  lcm::Subscription* control_sub_ = nullptr;
  const std::atomic<bool>* stop_ = nullptr;
  std::function<bool()> frame_;
  SteadyClock::duration frame_period_{};
  SteadyClock::time_point next_frame_{};
  bool frame_stop_ = false;
  SteadyClock::time_point start_;
  std::int64_t seq_ = 0, health_seq_ = 0;
  // Lockstep: the tick whose command is awaited, and whether it came.
  bool awaiting_ = false;
  std::int64_t awaited_tick_ = 0;
  bool got_command_ = false;
  bool state_changed_ = false;  ///< a reset while waiting: re-publish the state at once
  bool timed_out_ = false;      ///< no command within command_timeout: exit 3 at rest
  int behind_count_ = 0;
};

}  // namespace concord::simulator
