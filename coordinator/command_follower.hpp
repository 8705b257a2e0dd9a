#pragma once
// Which motion command the coordinator follows, and how its references get there: the scenario's
// timeline, overridden by a live command (MOTION_COMMAND) from its arrival on; a live command
// whose stream goes silent past its dead-man timeout becomes a stand; the references move toward
// the command within the scenario's command_limits (a step in the command is not a step in the
// reference). All times are simulated time, so a lockstep run stays deterministic.

#include <optional>

#include "common/config/scenario.hpp"

namespace concord::coordinator {

class CommandFollower {
 public:
  explicit CommandFollower(const config::Scenario& scenario);

  /// A live command, received when the simulation was at time t (s).
  void set_live(const control::MotionCommand& command, double t);
  /// Advances to time t: the command in force and the smoothed one. Returns the smoothed command
  /// (what the references follow), its trunk_height resolved (never 0).
  const control::MotionCommand& update(double t);
  /// The command in force since the last update (raw, not smoothed).
  const control::MotionCommand& active() const { return active_; }
  /// Whether the last update changed the command in force (the first one does).
  bool changed() const { return changed_; }
  /// Back to the start of the timeline, no live command (a new run).
  void reset();

 private:
  control::MotionCommand in_force(double t) const;

  std::vector<control::TimedCommand> timeline_;
  config::CommandLimits limits_;
  double base_height_;  ///< m, the config's: what trunk_height 0 means
  std::optional<control::MotionCommand> live_;
  double live_time_ = 0;
  control::MotionCommand active_, smoothed_;
  std::optional<double> last_t_;
  bool changed_ = false;
};

}  // namespace concord::coordinator
