#pragma once
// The safe stop, the last word of every rule that finds the robot cannot be controlled (a plan
// that ran out, answers lost too often, ticks too late): once commanded, every command of the
// coordinator is the safe stop until a reset, and the controller is done. Named once on HEALTH,
// by the rule that commanded it first.

#include <string>
#include <vector>

#include "common/control/health_event.hpp"

namespace concord::coordinator {

class SafeStop {
 public:
  /// Commands the safe stop (subject: who asks, why: one line); true the first time, when it is
  /// named on HEALTH; false, and nothing named, when it was commanded already.
  bool command(const std::string& subject, const std::string& why,
               std::vector<control::HealthEvent>& health);
  bool commanded() const { return commanded_; }
  /// A new run.
  void reset() { commanded_ = false; }

 private:
  bool commanded_ = false;
};

}  // namespace concord::coordinator
