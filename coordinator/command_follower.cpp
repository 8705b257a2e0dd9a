#include "coordinator/command_follower.hpp"

#include <algorithm>

namespace concord::coordinator {
namespace {

/// x moved toward target by at most rate * dt (rate 0: at once).
double approach(double x, double target, double rate, double dt) {
  if (rate <= 0) return target;
  const double step = rate * dt;
  return x + std::clamp(target - x, -step, step);
}

}  // namespace

CommandFollower::CommandFollower(const config::Scenario& scenario)
    : timeline_(scenario.commands),
      limits_(scenario.command_limits),
      base_height_(scenario.config.gait.base_height) {}

void CommandFollower::reset() {
  live_.reset();
  last_t_.reset();
  active_ = smoothed_ = {};
}

void CommandFollower::set_live(const control::MotionCommand& command, double t) {
  live_ = command;
  live_time_ = t;
}

control::MotionCommand CommandFollower::in_force(double t) const {
  if (live_) {
    control::MotionCommand c = *live_;
    if (c.deadman_timeout > 0 && t - live_time_ > c.deadman_timeout) {
      c.stop = true;  // the stream went silent: a stand
      c.source += " (dead-man timeout)";
    }
    return c;
  }
  control::MotionCommand c;
  for (const auto& e : timeline_) {
    if (t >= e.t) c = e.command;
  }
  return c;
}

const control::MotionCommand& CommandFollower::update(double t) {
  control::MotionCommand target = in_force(t);
  changed_ = !last_t_ || !target.same_request(active_) || target.source != active_.source;
  active_ = target;
  if (target.stop) target.forward = target.lateral = target.yaw_rate = 0;
  if (target.trunk_height == 0) target.trunk_height = base_height_;
  if (!last_t_) {
    smoothed_ = target;  // the first tick starts at the command
  } else {
    const double dt = std::max(0.0, t - *last_t_);
    const config::CommandLimits& l = limits_;
    smoothed_.forward = approach(smoothed_.forward, target.forward, l.linear_acceleration, dt);
    smoothed_.lateral = approach(smoothed_.lateral, target.lateral, l.linear_acceleration, dt);
    smoothed_.yaw_rate = approach(smoothed_.yaw_rate, target.yaw_rate, l.yaw_acceleration, dt);
    smoothed_.trunk_height =
        approach(smoothed_.trunk_height, target.trunk_height, l.height_rate, dt);
    smoothed_.roll = approach(smoothed_.roll, target.roll, l.angle_rate, dt);
    smoothed_.pitch = approach(smoothed_.pitch, target.pitch, l.angle_rate, dt);
    smoothed_.stop = target.stop;
    smoothed_.gait = target.gait;
    // The end effector's own path is smooth (a circle's radius ramps in): taken as it is.
    smoothed_.end_effector = target.end_effector;
    smoothed_.end_effector_trajectory = target.end_effector_trajectory;
    smoothed_.end_effector_radius = target.end_effector_radius;
    smoothed_.end_effector_frequency = target.end_effector_frequency;
  }
  last_t_ = t;
  return smoothed_;
}

}  // namespace concord::coordinator
