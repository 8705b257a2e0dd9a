#include "coordinator/fault_rules/plan_hold.hpp"

#include <cstdio>
#include <utility>

#include "coordinator/plan_fallback.hpp"

namespace concord::coordinator {

PlanHold::PlanHold(std::string name, std::vector<double> stage_dt, double hold)
    : name_(std::move(name)), stage_dt_(std::move(stage_dt)), hold_(hold) {}

void PlanHold::keep(const control::SubsystemSolution& answer, double sim_time) {
  plan_ = answer;
  plan_time_ = sim_time;
}

bool PlanHold::command(double sim_time, const char* why, control::JointCommand& command,
                       std::vector<control::HealthEvent>& health) {
  if (plan_time_ < 0 || !command_from_plan(plan_, stage_dt_, sim_time - plan_time_, hold_, command))
    return false;
  if (const int n = lines_.count(sim_time)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "%s: its joints from its plan of t = %.3f s (%d tick(s) from its plans since "
                  "the last such line)",
                  why, plan_time_, n);
    health.push_back({control::HealthKind::kFallback, name_, text});
  }
  return true;
}

std::string PlanHold::ran_out() const {
  char text[160];
  if (plan_time_ < 0) {
    std::snprintf(text, sizeof text,
                  "%s has not answered usably since the start: it has no plan (plan_hold %.2f s)",
                  name_.c_str(), hold_);
    return text;
  }
  std::snprintf(text, sizeof text,
                "%s has not answered usably since t = %.3f s: its plan ran out (plan_hold %.2f s)",
                name_.c_str(), plan_time_, hold_);
  return text;
}

}  // namespace concord::coordinator
