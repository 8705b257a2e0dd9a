// The loss-share rule: more than 4 % of the ticks of the last 2 s with a lost answer mean the
// safe stop; fewer, or losses spread thinner than that, do not.
#include <gtest/gtest.h>

#include "coordinator/fault_rules/loss_share.hpp"

namespace concord {
namespace {

using coordinator::LossShare;

TEST(LossShare, TheWindowHoldsTwoSecondsOfTicks) {
  EXPECT_EQ(LossShare(100).window_ticks(), 200u);
  EXPECT_EQ(LossShare(0.1).window_ticks(), 1u);  // at least one tick
}

TEST(LossShare, MoreThanFourPercentOfTheWindowMeansTheSafeStop) {
  LossShare rule(100);  // 200 ticks: 8 lost are 4 %, 9 more than that
  for (int n = 0; n < 8; ++n) {
    rule.lost();
    EXPECT_FALSE(rule.end_tick()) << n;
  }
  rule.lost();
  EXPECT_TRUE(rule.end_tick());
  EXPECT_EQ(rule.lost_in_window(), 9u);
  EXPECT_EQ(rule.why(),
            "answers lost in 9 of the last 200 ticks (more than 4 %): the links lose too much to "
            "control the robot");
}

TEST(LossShare, LossesOlderThanTheWindowAreForgotten) {
  LossShare rule(100);
  // One loss every 25 ticks (4 %) for 10 s: never more than 8 in any 200 ticks.
  for (int n = 0; n < 1000; ++n) {
    if (n % 25 == 0) rule.lost();
    ASSERT_FALSE(rule.end_tick()) << n;
    EXPECT_LE(rule.lost_in_window(), 8u);
  }
  // A burst of 9 in a row after that does trip it.
  bool stopped = false;
  for (int n = 0; n < 9; ++n) {
    rule.lost();
    stopped = rule.end_tick();
  }
  EXPECT_TRUE(stopped);
}

TEST(LossShare, ALossCountsOncePerTickAndAResetEmptiesTheWindow) {
  LossShare rule(100);
  for (int n = 0; n < 8; ++n) {
    rule.lost();
    rule.lost();  // two solvers in the same tick: one lost tick
    rule.end_tick();
  }
  EXPECT_EQ(rule.lost_in_window(), 8u);
  rule.reset();
  EXPECT_EQ(rule.lost_in_window(), 0u);
  rule.lost();
  EXPECT_FALSE(rule.end_tick());
  EXPECT_EQ(rule.lost_in_window(), 1u);
}

}  // namespace
}  // namespace concord
