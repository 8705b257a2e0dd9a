#pragma once
// The silent-solver rule for one solver: the consecutive ticks in which it did not answer. One
// tick without is a missed deadline; after kTicks ticks it is silent, named once on HEALTH; when
// it answers again after being silent, that is named too. A solver that missed its last tick is
// waited for no longer than one re-send period beyond the others (TickRunner).

#include <string>
#include <utility>
#include <vector>

#include "common/control/health_event.hpp"

namespace concord::coordinator {

class SilentSolver {
 public:
  /// Ticks without an answer before a solver is named silent.
  static constexpr int kTicks = 3;

  /// name: the solver's subsystem (the subject of its health lines).
  explicit SilentSolver(std::string name) : name_(std::move(name)) {}
  /// It answered in this iteration: "answers again after N ticks without" when it was silent.
  void answered(std::vector<control::HealthEvent>& health);
  /// Its answer is missing in this tick (last_plan_time: s, the sim time of its last usable
  /// answer, for the line). Returns true when it answered the tick before: the first tick
  /// without, a lost answer to the loss rule (loss_share.hpp) rather than a dead solver.
  bool missed(double last_plan_time, std::vector<control::HealthEvent>& health);
  /// Whether it missed its answer in the last tick (and has not answered since).
  bool missed_last_tick() const { return ticks_without_ > 0; }
  int ticks_without() const { return ticks_without_; }
  /// A new run.
  void reset() { ticks_without_ = 0; }

 private:
  std::string name_;
  int ticks_without_ = 0;  ///< consecutive ticks without its answer
};

}  // namespace concord::coordinator
