#pragma once
// The coordinator's rules around the ADMM logic, written once for every way of reaching the
// solvers: dispatch (parallel or sequential), the wait for answers with its timeout and fallback,
// the re-sends of the first tick, a repeated tick (re-send the command) and a tick that goes back
// (start cold). CoordinatorNode runs it over LCM; the in-process harnesses and the offline
// re-solve run it over direct calls.

#include <cstdint>
#include <functional>
#include <string>

#include "common/clock/clock.hpp"
#include "coordinator/coordinator.hpp"

namespace concord::coordinator {

/// How the coordinator reaches its solvers.
class SolverLink {
 public:
  virtual ~SolverLink() = default;
  /// Sends solver i its iterate.
  virtual void send(int solver, const control::AdmmIterate& iterate) = 0;
  /// Waits at most max_wait_s for answers and offers each one to the coordinator
  /// (Coordinator::accept). May return earlier.
  virtual void receive(double max_wait_s) = 0;
  /// True once the process is asked to stop: a wait then ends at once.
  virtual bool stopping() const { return false; }
};

enum class Dispatch {
  kParallel,    ///< every solver gets its iterate at once (the product)
  kSequential,  ///< one solver at a time, each after the previous answered: the same iterates,
                ///< but each solver computes alone, as with a core per subsystem (a measurement)
};

/// Parses "parallel" or "sequential"; throws std::invalid_argument otherwise.
Dispatch dispatch_from(const std::string& name);
const char* to_string(Dispatch dispatch);

class TickRunner {
 public:
  /// What became of a robot state.
  enum class Outcome {
    kCommand,        ///< a new tick ran: publish record().command and its status and timing
    kRepeatCommand,  ///< the same tick again (the simulator did not get the command): re-send it
    kStopped,        ///< the link is stopping: the tick was cut short, publish nothing
  };

  /// Lines for the process's outputs (progress and events such as a fallback).
  struct Output {
    std::function<void(const std::string&)> info, event;
  };

  /// coordinator and link must outlive the runner.
  TickRunner(Coordinator& coordinator, SolverLink& link, Dispatch dispatch, Output output = {});

  /// The coordinator's rules for the robot state of tick `tick`.
  Outcome on_state(const control::RobotState& state, std::int64_t tick);
  /// The last tick that ran.
  const control::TickRecord& record() const { return *record_; }

  std::int64_t ticks() const { return ticks_; }
  std::int64_t fallbacks() const { return fallbacks_; }  ///< iterations with a missing answer
  Dispatch dispatch() const { return dispatch_; }
  /// Seconds between re-sends of a first-tick iterate to solvers that have not answered (they may
  /// still be starting).
  static constexpr double kResendPeriod = 1.0;

 private:
  /// One ADMM iteration: send, wait, end it; false when the tick is done.
  bool iterate(double timeout);
  /// Waits until solver `only` (-1: every solver) has answered, or timeout s after t0.
  void await(int only, clock::Steady::time_point t0, double timeout);
  void send(int only);
  bool pending(int only) const;

  Coordinator& coordinator_;
  SolverLink& link_;
  Dispatch dispatch_;
  Output output_;
  const control::TickRecord* record_ = nullptr;
  std::int64_t last_tick_ = -1, ticks_ = 0, fallbacks_ = 0;
};

}  // namespace concord::coordinator
