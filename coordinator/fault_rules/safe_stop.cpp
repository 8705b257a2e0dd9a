#include "coordinator/fault_rules/safe_stop.hpp"

namespace concord::coordinator {

bool SafeStop::command(const std::string& subject, const std::string& why,
                       std::vector<control::HealthEvent>& health) {
  if (commanded_) return false;  // said once
  commanded_ = true;
  health.push_back({control::HealthKind::kSafeStop, subject, why});
  return true;
}

}  // namespace concord::coordinator
