#pragma once
// The plan-fallback rule for one solver: its last usable answer is kept; while its answer is
// missing, unusable or on probation, its joints follow that plan at the current tick's time
// (command_from_plan, plan_fallback.hpp) for at most plan_hold s, named on HEALTH once per
// simulated second with the count. Beyond that, or without any plan, it can command nothing: the
// coordinator then commands the safe stop (ran_out() says why).

#include <string>
#include <vector>

#include "common/control/health_event.hpp"
#include "common/control/robot_state.hpp"
#include "common/control/subsystem_io.hpp"
#include "coordinator/fault_rules/line_throttle.hpp"

namespace concord::coordinator {

class PlanHold {
 public:
  /// stage_dt: the OCP's N stage durations (s); hold: the scenario's plan_hold (s).
  PlanHold(std::string name, std::vector<double> stage_dt, double hold);
  /// A usable answer of the tick at sim time sim_time: its plan replaces the last one.
  void keep(const control::SubsystemSolution& answer, double sim_time);
  /// s, the sim time of the tick of the last plan kept (-1: none since the last reset).
  double plan_time() const { return plan_time_; }
  /// Commands the solver's joints in `command` from its last plan at sim time sim_time and names
  /// it (why: "no answer", ...), throttled. False, and nothing written or named, when there is no
  /// plan or it ran out.
  bool command(double sim_time, const char* why, control::JointCommand& command,
               std::vector<control::HealthEvent>& health);
  /// The safe stop's reason when command() returned false.
  std::string ran_out() const;
  /// A new run: the plan forgotten (the line throttle is not).
  void reset() { plan_time_ = -1; }

 private:
  std::string name_;
  std::vector<double> stage_dt_;
  double hold_;
  control::SubsystemSolution plan_;
  double plan_time_ = -1;
  LineThrottle lines_;
};

}  // namespace concord::coordinator
