#include "coordinator/fault_rules/probation.hpp"

namespace concord::coordinator {

bool Probation::holds_back(bool cold_start, bool first_tick,
                           std::vector<control::HealthEvent>& health) {
  if (cold_start && !first_tick && ticks_left_ == 0) {
    ticks_left_ = kTicks;
    health.push_back({control::HealthKind::kPeerBack, name_,
                      "a cold start (a new process?): its answers used after " +
                          std::to_string(kTicks) + " ticks"});
  }
  if (ticks_left_ == 0) return false;
  --ticks_left_;
  return true;
}

}  // namespace concord::coordinator
