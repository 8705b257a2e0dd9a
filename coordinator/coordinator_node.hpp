#pragma once
// The coordinator process's LCM wiring around TickRunner: subscribes to ROBOT_STATE (the newest
// state only) and to every solver's SUBSYSTEM_SOLUTION_<NAME> (all queued), sends the iterates on
// ADMM_ITERATE_<NAME>, and publishes JOINT_COMMAND, ADMM_STATUS and MPC_TIMING; takes live motion
// commands on MOTION_COMMAND and publishes the one it follows on MOTION_COMMAND_ACTIVE whenever
// that changes. Messages are
// decoded with lcmutil::decode and counted and dropped by a MessageFilter when undecodable,
// invalid, stale or foreign (of another run: every message carries its launch's run id, and the
// node stamps its own on all it publishes). Runs on the caller's thread; works on any LCM URL
// (memq:// in tests).

#include <atomic>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/motion_command_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/sim_control_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/subsystem_solution_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include "concord/lcm/message_filter.hpp"
#include "concord/lcm/receive.hpp"
#include "coordinator/tick_runner.hpp"

namespace concord::coordinator {

class CoordinatorNode : private SolverLink {
 public:
  /// Subscribes on lcm (which must be good() and outlive the node). Deadlines: the lockstep ones
  /// unless given. run_id: the launch's run id, stamped on every message published; received ones
  /// of another run are dropped (foreign).
  CoordinatorNode(lcm::LCM& lcm, Coordinator& coordinator, Dispatch dispatch,
                  TickRunner::Output output = {});
  CoordinatorNode(lcm::LCM& lcm, Coordinator& coordinator, Dispatch dispatch,
                  const Deadlines& deadlines, TickRunner::Output output, std::int64_t run_id = 0);
  ~CoordinatorNode() override;
  CoordinatorNode(const CoordinatorNode&) = delete;
  CoordinatorNode& operator=(const CoordinatorNode&) = delete;

  /// Once *stop is true, run() and spin_once() return at the next occasion.
  void set_stop_flag(const std::atomic<bool>* stop) { stop_ = stop; }
  /// Handles messages, and runs a tick for every new robot state, until the stop flag or a safe
  /// stop was commanded (then safe_stopped()).
  void run();
  /// Whether the coordinator commanded the safe stop (a subsystem's plan ran out): it is done.
  bool safe_stopped() const { return coordinator_.safe_stop(); }
  /// Waits at most timeout_ms for a message and, if a robot state is pending, handles it (a whole
  /// tick). Returns true when a tick ran or a command was re-sent.
  bool spin_once(int timeout_ms);

  const TickRunner& runner() const { return runner_; }
  const lcmutil::MessageFilter& filter() const { return filter_; }
  /// "N ticks, M with a solver fallback, R iterates re-sent, dropped K messages (F of another
  /// run)"
  std::string summary() const;

 private:
  void send(int solver, const control::AdmmIterate& iterate) override;
  void receive(double max_wait_s) override;
  bool stopping() const override;
  void on_state(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_answer(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  /// A live motion command: checked, then handed to the coordinator for its next tick.
  void on_motion_command(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  /// Offers the queued answers to the coordinator.
  void take_answers();
  /// Decodes and checks the pending robot state and runs the runner on it.
  bool handle_state();
  void publish_tick();
  void publish_command();
  /// Tells a foreign message (what: "robot state", ...) on the event output: the first ones and
  /// every 100th, so that a replayed log does not flood the output.
  void tell_foreign(const std::string& what, const std::string& channel);

  lcm::LCM& lcm_;
  Coordinator& coordinator_;
  TickRunner runner_;
  TickRunner::Output output_;
  const std::atomic<bool>* stop_ = nullptr;
  const std::int64_t run_id_;
  lcmutil::MessageFilter filter_;
  std::vector<lcm::Subscription*> subscriptions_;
  std::vector<std::string> iterate_channels_;
  concord::robot_state_t incoming_;        ///< decoded and checked on arrival
  bool state_pending_ = false;             ///< state_msg_ holds a usable state not yet handled
  std::uint64_t told_invalid_states_ = 0;  ///< invalid robot states told (the first 10 only)
  static constexpr lcmutil::Throttle kDropLines{};  ///< the first 10, then every 100th
  std::vector<std::pair<std::string, std::string>> answer_queue_;  ///< channel, bytes
  // Outgoing and incoming messages, kept so that their arrays keep their capacity.
  std::vector<concord::admm_iterate_t> iterate_msgs_;
  std::vector<std::int64_t> iterate_seq_;
  concord::robot_state_t state_msg_;
  concord::subsystem_solution_t answer_msg_;
  concord::joint_command_t command_msg_;
  concord::admm_status_t status_msg_;
  concord::mpc_timing_t timing_msg_;
  concord::motion_command_t motion_msg_, active_msg_;
  std::int64_t seq_active_ = 0;
  std::int64_t seq_push_ = 0;
  std::size_t next_push_ = 0;  ///< the scenario's next push (config::take_due_pushes)
  control::RobotState state_;
  control::SubsystemSolution answer_;
  std::int64_t seq_command_ = 0, seq_status_ = 0, seq_timing_ = 0, seq_health_ = 0;
};

}  // namespace concord::coordinator
