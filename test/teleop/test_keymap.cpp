// concord_teleop's keys: each changes the command by its step, within what motion_command_t may
// carry, space stops and a motion key moves on, 0 stands, x quits, other keys do nothing.
#include <gtest/gtest.h>

#include "teleop/keymap.hpp"

namespace concord::teleop {
namespace {

TEST(TeleopKeys, StepsLimitsStopAndQuit) {
  control::MotionCommand c;
  EXPECT_EQ(apply_key('w', c), KeyResult::kChanged);
  EXPECT_DOUBLE_EQ(c.forward, 0.1);
  apply_key('a', c);
  apply_key('q', c);
  EXPECT_DOUBLE_EQ(c.lateral, 0.1);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 0.25);
  for (int i = 0; i < 50; ++i) apply_key('w', c);
  EXPECT_DOUBLE_EQ(c.forward, 1.0);  // clamped
  apply_key('r', c);
  EXPECT_DOUBLE_EQ(c.trunk_height, 0.395);  // from the default height
  for (int i = 0; i < 50; ++i) apply_key('f', c);
  EXPECT_DOUBLE_EQ(c.trunk_height, 0.2);
  apply_key(' ', c);
  EXPECT_TRUE(c.stop);
  EXPECT_EQ(c.forward, 0.0);
  EXPECT_EQ(c.yaw_rate, 0.0);
  apply_key('s', c);
  EXPECT_FALSE(c.stop);  // a motion key moves on
  EXPECT_DOUBLE_EQ(c.forward, -0.1);
  c.source = "teleop";
  c.deadman_timeout = 0.5;
  apply_key('0', c);
  EXPECT_EQ(c.forward, 0.0);
  EXPECT_EQ(c.trunk_height, 0.0);
  EXPECT_EQ(c.source, "teleop");  // kept
  EXPECT_EQ(c.deadman_timeout, 0.5);
  EXPECT_EQ(apply_key('z', c), KeyResult::kIgnored);
  EXPECT_EQ(apply_key('x', c), KeyResult::kQuit);
  EXPECT_EQ(apply_key(3, c), KeyResult::kQuit);  // Ctrl-C in raw mode
}

}  // namespace
}  // namespace concord::teleop
