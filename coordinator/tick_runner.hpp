#pragma once
// The coordinator's rules around the ADMM logic, written once for every way of reaching the
// solvers: dispatch (parallel or sequential), the wait for answers with its timeout and fallback,
// the re-sends of the first tick, a repeated tick (re-send the command) and a tick that goes back
// (start cold). CoordinatorNode runs it over LCM; the in-process harnesses and the offline
// re-solve run it over direct calls.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/clock/clock.hpp"
#include "common/config/scenario.hpp"
#include "coordinator/coordinator.hpp"
#include "coordinator/fault_rules/lateness.hpp"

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

/// How long the runner waits for answers (s), by the simulator's clock.
struct Deadlines {
  double answer = 2.0;   ///< per ADMM iteration, then the fallback
  double startup = 60;   ///< the same on the cold first tick (the solvers may still be starting)
  double resend = 0.05;  ///< re-send an iterate to a solver that has not answered after this long
  /// Realtime: the control period; a tick that takes longer is late (see TickRunner). 0: lockstep,
  /// where the simulator waits for every command and no tick is late.
  double period = 0;
  /// Lockstep: the scenario's solver_timeout, startup_timeout and resend_period.
  static Deadlines lockstep(const config::Scenario& scenario);
  /// Realtime: sized to the control period T = 1 / mpc_rate in wall-clock time, T / f at the
  /// simulator's real-time factor f: answer 1.5 T, re-send 0.5 T (a lost datagram costs a
  /// re-send, a lost re-send one tick's fallback; an answer a little late is better than the plan,
  /// and the simulator applies the last command meanwhile); startup as in lockstep; period T.
  static Deadlines realtime(const config::Scenario& scenario, double real_time_factor = 1);
};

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

  /// coordinator and link must outlive the runner; deadlines default to the lockstep ones.
  TickRunner(Coordinator& coordinator, SolverLink& link, Dispatch dispatch, Output output = {});
  TickRunner(Coordinator& coordinator, SolverLink& link, Dispatch dispatch,
             const Deadlines& deadlines, Output output = {});

  /// The coordinator's rules for the robot state of tick `tick`. In real time, every tick after
  /// the first in which every solver answered is judged by the lateness rule
  /// (fault_rules/lateness.hpp: late ticks named, too many on average the safe stop).
  Outcome on_state(const control::RobotState& state, std::int64_t tick);
  /// The last tick that ran.
  const control::TickRecord& record() const { return *record_; }

  std::int64_t ticks() const { return ticks_; }
  std::int64_t fallbacks() const { return fallbacks_; }  ///< iterations with a missing answer
  std::int64_t resends() const { return resends_; }      ///< iterates sent again
  Dispatch dispatch() const { return dispatch_; }
  const Deadlines& deadlines() const { return deadlines_; }
  /// s between re-sends on the cold first tick (its calls take long; the solvers may be starting).
  static constexpr double kStartupResend = 0.5;
  static constexpr double kLateWindow = Lateness::kWindow;  ///< s of ticks
  std::int64_t late_ticks() const { return lateness_ ? lateness_->late_ticks() : 0; }

 private:
  /// One ADMM iteration: send, wait, end it; false when the tick is done.
  bool iterate(double timeout);
  /// Waits until solver `only` (-1: every solver) has answered, or timeout s after t0, re-sending
  /// to those that have not answered every deadlines().resend s; a silent solver (no answer in its
  /// last tick) is waited for at most one re-send period beyond the others.
  void await(int only, clock::Steady::time_point t0, double timeout);
  void send(int only);
  bool pending(int only) const;
  /// Whether some solver of `only` that is not silent has not answered.
  bool pending_voiced(int only) const;
  /// The lateness rule for a tick of tick_time_s in which every solver answered.
  void judge_lateness(double tick_time_s);

  Coordinator& coordinator_;
  SolverLink& link_;
  Dispatch dispatch_;
  Deadlines deadlines_;
  Output output_;
  const control::TickRecord* record_ = nullptr;
  std::int64_t last_tick_ = -1, ticks_ = 0, fallbacks_ = 0, resends_ = 0;
  bool missing_this_tick_ = false;    ///< some iteration of the tick lacked an answer
  std::optional<Lateness> lateness_;  ///< realtime only (deadlines().period > 0)
};

}  // namespace concord::coordinator
