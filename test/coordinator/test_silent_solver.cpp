// The silent-solver rule: one tick without an answer is a missed deadline, kTicks ticks make a
// silent solver (named once), and its next answer is named as its return.
#include <gtest/gtest.h>

#include "coordinator/fault_rules/silent_solver.hpp"

namespace concord {
namespace {

using coordinator::SilentSolver;

TEST(SilentSolver, OneMissedTickIsALostAnswerNotASilentSolver) {
  SilentSolver rule("hind");
  std::vector<control::HealthEvent> health;
  EXPECT_TRUE(rule.missed(0.01, health));  // it answered the tick before: a lost answer
  EXPECT_TRUE(rule.missed_last_tick());
  EXPECT_TRUE(health.empty());
  rule.answered(health);
  EXPECT_FALSE(rule.missed_last_tick());
  EXPECT_TRUE(health.empty()) << "back after one tick: not named";
}

TEST(SilentSolver, NamedSilentAfterKTicksOnceAndBackWhenItAnswers) {
  SilentSolver rule("hind");
  std::vector<control::HealthEvent> health;
  for (int n = 1; n <= 2 * SilentSolver::kTicks; ++n) {
    EXPECT_EQ(rule.missed(0.25, health), n == 1);
    EXPECT_EQ(rule.ticks_without(), n);
  }
  ASSERT_EQ(health.size(), 1u);
  EXPECT_EQ(health[0].kind, control::HealthKind::kPeerSilent);
  EXPECT_EQ(health[0].subject, "hind");
  EXPECT_EQ(health[0].detail, "no answer for 3 ticks (the last usable at t = 0.250 s)");
  rule.answered(health);
  ASSERT_EQ(health.size(), 2u);
  EXPECT_EQ(health[1].kind, control::HealthKind::kPeerBack);
  EXPECT_EQ(health[1].detail, "answers again after 6 ticks without");
  EXPECT_EQ(rule.ticks_without(), 0);
}

TEST(SilentSolver, AResetForgetsTheMissedTicks) {
  SilentSolver rule("front");
  std::vector<control::HealthEvent> health;
  rule.missed(0, health);
  rule.missed(0, health);
  rule.reset();
  EXPECT_FALSE(rule.missed_last_tick());
  rule.missed(0, health);
  rule.missed(0, health);
  EXPECT_TRUE(health.empty()) << "two and two ticks across a reset are not three";
}

}  // namespace
}  // namespace concord
