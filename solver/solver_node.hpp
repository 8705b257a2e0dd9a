#pragma once
// The solver process's LCM wiring around SolverCore: answers every admm_iterate_t on
// ADMM_ITERATE_<NAME> with a subsystem_solution_t on SUBSYSTEM_SOLUTION_<NAME>. Iterates are
// decoded with lcmutil::decode and counted and dropped by a MessageFilter when undecodable,
// invalid for the robot's sizes, stale, of another run (foreign: its run_id is not the node's), or
// addressed to another subsystem; answers carry the node's run id. Runs on the caller's
// thread; works on any LCM URL (memq:// in tests).

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include <concord/admm_iterate_t.hpp>
#include <concord/subsystem_solution_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include "concord/lcm/message_filter.hpp"
#include "concord/lcm/receive.hpp"
#include "solver/solver_core.hpp"

namespace concord::solver {

class SolverNode {
 public:
  /// Lines for the process's outputs (events: dropped messages, unusable results).
  using Output = std::function<void(const std::string&)>;

  /// Subscribes on lcm (which must be good() and outlive the node). run_id: the launch's run id,
  /// stamped on every answer; iterates of another run are dropped (foreign).
  SolverNode(lcm::LCM& lcm, SolverCore& core, Output events = {}, std::int64_t run_id = 0);
  ~SolverNode();
  SolverNode(const SolverNode&) = delete;
  SolverNode& operator=(const SolverNode&) = delete;

  /// Handles messages until *stop is true.
  void run(const std::atomic<bool>& stop);
  /// Handles at most one message, waiting at most timeout_ms for it.
  void spin_once(int timeout_ms);

  const std::string& channel() const { return in_channel_; }
  const lcmutil::MessageFilter& filter() const { return filter_; }
  /// The exit lines: answers and drops, where the one-iteration calls' time went, the KKT cache.
  std::string summary() const;

 private:
  void on_iterate(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  lcm::LCM& lcm_;
  SolverCore& core_;
  Output events_;
  const std::int64_t run_id_;
  static constexpr lcmutil::Throttle kDropLines{};  ///< the first 10 drops, then every 100th
  std::string in_channel_, out_channel_;
  lcm::Subscription* subscription_ = nullptr;
  lcmutil::MessageFilter filter_;
  concord::admm_iterate_t in_msg_;
  concord::subsystem_solution_t out_msg_;
  control::AdmmIterate iterate_;
  std::int64_t seq_ = 0;
};

}  // namespace concord::solver
