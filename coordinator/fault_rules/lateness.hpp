#pragma once
// The lateness rule (real time): judged on every tick in which every solver answered (a tick
// with a missing answer waited for its deadline: the loss and fallback rules judge it). A tick
// longer than the control period is late: named on HEALTH once per simulated second, with the
// count. When the ticks of the last kWindow s took longer than the period on average, the round
// trip to the solvers has outgrown the period and the controller falls behind the robot for good:
// the coordinator commands the safe stop. A late tick now and then only skips a state.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coordinator/fault_rules/line_throttle.hpp"

namespace concord::coordinator {

class Lateness {
 public:
  static constexpr double kWindow = 0.5;  ///< s of ticks (at the control period)

  /// What a judged tick calls for (empty strings: nothing).
  struct Verdict {
    std::string late_line;  ///< the "late" health line
    std::string stop_why;   ///< the safe stop's reason
  };

  /// period_s: the control period (s, wall clock), > 0.
  explicit Lateness(double period_s);
  /// Judges a tick of tick_time_s (wall clock) at sim time sim_time_s.
  Verdict judge(double tick_time_s, double sim_time_s, std::int64_t tick);
  /// Ticks judged late so far.
  std::int64_t late_ticks() const { return late_ticks_; }

 private:
  double period_;
  std::vector<double> times_;  ///< ring of the tick times (s) of the last kWindow s
  std::size_t next_ = 0, count_ = 0;
  double sum_ = 0;
  std::int64_t late_ticks_ = 0;
  LineThrottle lines_;
};

}  // namespace concord::coordinator
