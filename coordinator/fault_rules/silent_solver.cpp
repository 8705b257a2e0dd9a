#include "coordinator/fault_rules/silent_solver.hpp"

#include <cstdio>

namespace concord::coordinator {

void SilentSolver::answered(std::vector<control::HealthEvent>& health) {
  if (ticks_without_ == 0) return;
  if (ticks_without_ >= kTicks) {
    health.push_back({control::HealthKind::kPeerBack, name_,
                      "answers again after " + std::to_string(ticks_without_) + " ticks without"});
  }
  ticks_without_ = 0;
}

bool SilentSolver::missed(double last_plan_time, std::vector<control::HealthEvent>& health) {
  const bool first = ticks_without_ == 0;
  if (++ticks_without_ == kTicks) {
    char text[120];
    std::snprintf(text, sizeof text, "no answer for %d ticks (the last usable at t = %.3f s)",
                  kTicks, last_plan_time);
    health.push_back({control::HealthKind::kPeerSilent, name_, text});
  }
  return first;
}

}  // namespace concord::coordinator
