// The probation rule: a cold-started answer after the first tick holds back that solver's next
// kTicks answered ticks, named once; on the first tick every answer is cold and none is held back.
#include <gtest/gtest.h>

#include "coordinator/fault_rules/probation.hpp"

namespace concord {
namespace {

using coordinator::Probation;

TEST(Probation, TheFirstTicksColdAnswersAreUsed) {
  Probation rule("hind");
  std::vector<control::HealthEvent> health;
  EXPECT_FALSE(rule.holds_back(/*cold_start=*/true, /*first_tick=*/true, health));
  EXPECT_FALSE(rule.holds_back(false, false, health));
  EXPECT_TRUE(health.empty());
}

TEST(Probation, AColdStartLaterHoldsBackKTicksNamedOnce) {
  Probation rule("hind");
  std::vector<control::HealthEvent> health;
  // The restarted solver's answers: cold at first, then warm; all of the first kTicks held back.
  for (int n = 0; n < Probation::kTicks; ++n) {
    EXPECT_TRUE(rule.holds_back(/*cold_start=*/n < 2, false, health)) << n;
    EXPECT_EQ(rule.ticks_left(), Probation::kTicks - 1 - n);
  }
  EXPECT_FALSE(rule.holds_back(false, false, health));
  ASSERT_EQ(health.size(), 1u);
  EXPECT_EQ(health[0].kind, control::HealthKind::kPeerBack);
  EXPECT_EQ(health[0].subject, "hind");
  EXPECT_EQ(health[0].detail, "a cold start (a new process?): its answers used after 5 ticks");
  // Another cold start once it is used again: another probation.
  EXPECT_TRUE(rule.holds_back(true, false, health));
  EXPECT_EQ(health.size(), 2u);
}

TEST(Probation, AResetEndsIt) {
  Probation rule("front");
  std::vector<control::HealthEvent> health;
  ASSERT_TRUE(rule.holds_back(true, false, health));
  rule.reset();
  EXPECT_FALSE(rule.holds_back(false, false, health));
}

}  // namespace
}  // namespace concord
