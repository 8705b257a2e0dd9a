#pragma once
// The loss-share rule: answers lost too often. A tick counts as lost when a solver that had
// answered the tick before did not answer (a lossy link, not a dead solver: that is the plan
// fallback's). When more than kShare of the ticks of the last kWindow s are lost, the links lose
// too much to control the robot: the coordinator commands the safe stop.

#include <cstddef>
#include <string>
#include <vector>

namespace concord::coordinator {

class LossShare {
 public:
  static constexpr double kWindow = 2.0;  ///< s
  static constexpr double kShare = 0.04;

  /// mpc_rate: ticks per second (Hz): the window holds kWindow * mpc_rate ticks (at least 1).
  explicit LossShare(double mpc_rate);
  /// An answer was lost in the current tick.
  void lost() { lost_this_tick_ = true; }
  /// Ends the tick: counts it in the window. True when more than kShare of the window's ticks
  /// were lost (a window not yet full counts as full of good ticks).
  bool end_tick();
  /// The safe stop's reason when end_tick() returned true.
  std::string why() const;
  std::size_t lost_in_window() const { return lost_in_window_; }
  std::size_t window_ticks() const { return lost_.size(); }
  /// A new run: the window emptied (a loss noted in the current tick stays noted).
  void reset() { next_ = filled_ = lost_in_window_ = 0; }

 private:
  std::vector<bool> lost_;  ///< ring over the window's ticks: an answer lost?
  std::size_t next_ = 0, filled_ = 0, lost_in_window_ = 0;
  bool lost_this_tick_ = false;
};

}  // namespace concord::coordinator
