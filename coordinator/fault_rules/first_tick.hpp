#pragma once
// The first-tick rule: the first tick after a start or a reset is cold (more ADMM and Ipopt
// iterations, the startup timeout: the solvers may still be starting); it is repeated, cold, until
// a tick in which some solver answered. Until some solver has answered, the joints hold the
// measured posture and a solver without a plan is no reason for the safe stop.

namespace concord::coordinator {

class FirstTick {
 public:
  /// Whether the current tick is the cold first tick.
  bool cold() const { return cold_; }
  /// Whether some solver has answered since the start or the last reset.
  bool have_command() const { return have_command_; }
  /// Ends a tick; nobody_answered: no solver answered in it.
  void end_tick(bool nobody_answered) {
    have_command_ = have_command_ || !nobody_answered;
    cold_ = cold_ && nobody_answered;  // retry cold if nobody answered
  }
  /// A new run.
  void reset() {
    cold_ = true;
    have_command_ = false;
  }

 private:
  bool cold_ = true;
  bool have_command_ = false;
};

}  // namespace concord::coordinator
