#include "coordinator/tick_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/clock/clock.hpp"

namespace concord::coordinator {

Dispatch dispatch_from(const std::string& name) {
  if (name == "parallel") return Dispatch::kParallel;
  if (name == "sequential") return Dispatch::kSequential;
  throw std::invalid_argument("dispatch " + name + ": must be parallel or sequential");
}

const char* to_string(Dispatch d) { return d == Dispatch::kParallel ? "parallel" : "sequential"; }

Deadlines Deadlines::lockstep(const config::Scenario& s) {
  return {s.solver_timeout, s.startup_timeout, s.resend_period, 0.0};
}

Deadlines Deadlines::realtime(const config::Scenario& s, double real_time_factor) {
  if (!(std::isfinite(real_time_factor) && real_time_factor > 0))
    throw std::invalid_argument("real-time factor " + std::to_string(real_time_factor) +
                                ": must be > 0");
  const double period = 1.0 / (s.mpc_rate * real_time_factor);
  return {1.5 * period, s.startup_timeout, 0.5 * period, period};
}

TickRunner::TickRunner(Coordinator& coordinator, SolverLink& link, Dispatch dispatch, Output output)
    : TickRunner(coordinator, link, dispatch, Deadlines::lockstep(coordinator.scenario()),
                 std::move(output)) {}

TickRunner::TickRunner(Coordinator& coordinator, SolverLink& link, Dispatch dispatch,
                       const Deadlines& deadlines, Output output)
    : coordinator_(coordinator),
      link_(link),
      dispatch_(dispatch),
      deadlines_(deadlines),
      output_(std::move(output)) {
  if (deadlines_.period > 0) lateness_.emplace(deadlines_.period);
}

TickRunner::Outcome TickRunner::on_state(const control::RobotState& state, std::int64_t tick) {
  if (tick == last_tick_) return Outcome::kRepeatCommand;
  if (tick < last_tick_) {
    if (output_.info) {
      output_.info("the robot state's tick went back (" + std::to_string(tick) + " after " +
                   std::to_string(last_tick_) + "): starting cold");
    }
    coordinator_.reset();
  }
  const auto t_tick = clock::Steady::now();
  coordinator_.begin_tick(state, tick);
  const bool cold = coordinator_.first_tick();
  const double timeout = cold ? deadlines_.startup : deadlines_.answer;
  missing_this_tick_ = false;
  while (iterate(timeout)) {
  }
  if (link_.stopping()) return Outcome::kStopped;  // no fallback reported for a wait cut short
  const double tick_time = clock::seconds_since(t_tick);
  record_ = &coordinator_.finish_tick(tick_time);
  // A tick with a missing answer waited for its deadline: the loss rules judge it, not this one.
  if (lateness_ && !cold && !missing_this_tick_) judge_lateness(tick_time);
  last_tick_ = tick;
  ++ticks_;
  return Outcome::kCommand;
}

void TickRunner::judge_lateness(double tick_time_s) {
  const Lateness::Verdict v = lateness_->judge(tick_time_s, record_->sim_time, coordinator_.tick());
  if (!v.late_line.empty()) {
    coordinator_.health(control::HealthKind::kLate, "coordinator", v.late_line);
    if (output_.event) output_.event(v.late_line);
  }
  if (!v.stop_why.empty()) coordinator_.stop_safely("coordinator", v.stop_why);
}

bool TickRunner::iterate(double timeout) {
  const int n = coordinator_.num_solvers();
  double round_trip = 0;
  if (dispatch_ == Dispatch::kSequential) {
    // One solver at a time, each with the whole timeout; the iteration's round trip is the
    // longest single one. A solver that does not answer in time ends the iteration (the fallback
    // below), so that no late answer is taken while the next solver computes.
    for (int i = 0; i < n; ++i) {
      const auto t_solver = clock::Steady::now();
      send(i);
      await(i, t_solver, timeout);
      round_trip = std::max(round_trip, clock::seconds_since(t_solver));
      if (link_.stopping() || !coordinator_.answered(i)) break;
    }
  } else {
    const auto t_iteration = clock::Steady::now();
    send(-1);
    await(-1, t_iteration, timeout);
    round_trip = clock::seconds_since(t_iteration);
  }
  if (link_.stopping()) return false;
  if (!coordinator_.all_answered()) {
    missing_this_tick_ = true;
    ++fallbacks_;
    if (output_.event) {
      std::string who;
      for (const auto& m : coordinator_.missing()) who += " " + m;
      char text[96];
      std::snprintf(text, sizeof text, " within %.1f ms: fallback", 1e3 * timeout);
      output_.event("tick " + std::to_string(coordinator_.tick()) + " iteration " +
                    std::to_string(coordinator_.iteration()) + ": no answer from" + who + text);
    }
  }
  return coordinator_.end_iteration(round_trip);
}

bool TickRunner::pending(int only) const {
  return only < 0 ? !coordinator_.all_answered() : !coordinator_.answered(only);
}

bool TickRunner::pending_voiced(int only) const {
  for (int i = 0; i < coordinator_.num_solvers(); ++i) {
    if ((only < 0 || i == only) && !coordinator_.answered(i) && !coordinator_.silent(i))
      return true;
  }
  return false;
}

void TickRunner::send(int only) {
  for (int i = 0; i < coordinator_.num_solvers(); ++i) {
    if ((only < 0 || i == only) && !coordinator_.answered(i))
      link_.send(i, coordinator_.iterate(i));
  }
}

void TickRunner::await(int only, clock::Steady::time_point t0, double timeout) {
  auto last_send = clock::Steady::now();
  bool voiced_done = false;
  clock::Steady::time_point voiced_done_at{};
  while (pending(only) && !link_.stopping()) {
    double left = timeout - clock::seconds_since(t0);
    if (!pending_voiced(only)) {
      // Only silent solvers are left: a re-send period more, not the whole deadline.
      if (!voiced_done) voiced_done_at = clock::Steady::now();
      voiced_done = true;
      left = std::min(left, deadlines_.resend - clock::seconds_since(voiced_done_at));
    }
    if (left <= 0) break;
    // The cold first tick's calls take long (several Ipopt iterations, solvers still starting):
    // re-sent only every startup_resend.
    const double resend = coordinator_.first_tick() ? kStartupResend : deadlines_.resend;
    const double to_resend = resend - clock::seconds_since(last_send);
    link_.receive(std::max(1e-4, std::min({0.1, left, to_resend})));
    if (clock::seconds_since(last_send) >= resend && pending(only)) {
      send(only);  // a lost iterate or answer, or a solver still starting
      ++resends_;
      last_send = clock::Steady::now();
    }
  }
}

}  // namespace concord::coordinator
