// The motion commands the coordinator follows: the scenario's timeline by simulated time, a live
// command overriding it, the dead-man stand of a silent live stream, and references that follow a
// step in the command within the scenario's limits.
#include <gtest/gtest.h>

#include "coordinator/command_follower.hpp"

namespace concord {
namespace {

config::Scenario scenario_with(std::vector<control::TimedCommand> timeline,
                               config::CommandLimits limits = {}) {
  config::Scenario sc = config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                              "/scenarios/quadruped_trot_distributed.yaml");
  sc.commands = std::move(timeline);
  sc.command_limits = limits;
  return sc;
}

control::MotionCommand forward(double v, const std::string& source = "scenario") {
  control::MotionCommand c;
  c.forward = v;
  c.source = source;
  return c;
}

TEST(CommandFollower, FollowsTheTimelineBySimulatedTime) {
  const config::Scenario sc = scenario_with({{0.0, forward(0)}, {1.0, forward(0.3)}});
  coordinator::CommandFollower f(sc);
  EXPECT_EQ(f.update(0.0).forward, 0.0);
  EXPECT_TRUE(f.changed());  // the first command
  EXPECT_EQ(f.update(0.99).forward, 0.0);
  EXPECT_FALSE(f.changed());
  EXPECT_EQ(f.update(1.0).forward, 0.3);
  EXPECT_TRUE(f.changed());
  EXPECT_EQ(f.update(5.0).forward, 0.3);
  EXPECT_EQ(f.update(5.0).trunk_height, sc.config.gait.base_height);  // 0: the config's
  f.reset();
  EXPECT_EQ(f.update(0.5).forward, 0.0);  // a new run starts at the timeline's beginning
}

TEST(CommandFollower, ReferencesFollowAStepWithinTheLimits) {
  config::CommandLimits limits;
  limits.linear_acceleration = 0.5;  // m/s^2
  const config::Scenario sc = scenario_with({{0.0, forward(0)}, {1.0, forward(0.5)}}, limits);
  coordinator::CommandFollower f(sc);
  double v = f.update(0.0).forward, at_half_second = 0;
  for (int tick = 1; tick <= 300; ++tick) {  // 100 Hz ticks for 3 s
    const double t = 0.01 * tick;
    const double next = f.update(t).forward;
    EXPECT_LE(next - v, 0.5 * 0.01 + 1e-12) << t;  // never faster than the limit
    v = next;
    if (tick == 150) at_half_second = v;
  }
  // 0.5 s after the step at t = 1 s: 51 ticks (t = 1.00 .. 1.50) of 0.005 m/s each.
  EXPECT_NEAR(at_half_second, 0.255, 1e-9);
  EXPECT_DOUBLE_EQ(v, 0.5);            // there 1 s after it
  EXPECT_EQ(f.active().forward, 0.5);  // the command itself is not smoothed
}

TEST(CommandFollower, LiveCommandOverridesAndItsDeadManStops) {
  const config::Scenario sc = scenario_with({{0.0, forward(0.3)}});
  coordinator::CommandFollower f(sc);
  EXPECT_EQ(f.update(0.0).forward, 0.3);
  control::MotionCommand live = forward(0.1, "teleop");
  live.lateral = 0.2;
  live.deadman_timeout = 0.5;
  f.set_live(live, 1.0);
  EXPECT_EQ(f.update(1.01).forward, 0.1);
  EXPECT_TRUE(f.changed());
  EXPECT_EQ(f.update(1.4).lateral, 0.2);
  const control::MotionCommand& stand = f.update(1.6);  // 0.6 s without a fresh command
  EXPECT_TRUE(stand.stop);
  EXPECT_EQ(stand.forward, 0.0);
  EXPECT_EQ(stand.lateral, 0.0);
  EXPECT_TRUE(f.changed());
  EXPECT_NE(f.active().source.find("dead-man"), std::string::npos);
  f.set_live(live, 1.7);  // the stream is back
  EXPECT_EQ(f.update(1.71).forward, 0.1);
}

}  // namespace
}  // namespace concord
