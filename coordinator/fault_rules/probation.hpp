#pragma once
// The probation rule for one solver: a solver that answers from a cold start after the first
// tick has (re)started; its first, cold answers are far from the optimum, so its next kTicks
// answered ticks are not used (its joints follow its last plan, no ADMM update), named once on
// HEALTH.

#include <string>
#include <utility>
#include <vector>

#include "common/control/health_event.hpp"

namespace concord::coordinator {

class Probation {
 public:
  /// Answered ticks a (re)started solver spends on probation.
  static constexpr int kTicks = 5;

  explicit Probation(std::string name) : name_(std::move(name)) {}
  /// An answer of the solver (cold_start: it says it started cold; first_tick: the coordinator's
  /// cold first tick, when every answer is cold). Returns true when the answer is held back.
  bool holds_back(bool cold_start, bool first_tick, std::vector<control::HealthEvent>& health);
  /// Answered ticks of probation left.
  int ticks_left() const { return ticks_left_; }
  void reset() { ticks_left_ = 0; }

 private:
  std::string name_;
  int ticks_left_ = 0;
};

}  // namespace concord::coordinator
