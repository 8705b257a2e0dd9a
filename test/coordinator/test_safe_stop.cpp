// The safe stop: commanded once, named once (by the first rule to ask), until a reset.
#include <gtest/gtest.h>

#include "coordinator/fault_rules/safe_stop.hpp"

namespace concord {
namespace {

TEST(SafeStop, CommandedAndNamedOnceUntilAReset) {
  coordinator::SafeStop rule;
  std::vector<control::HealthEvent> health;
  EXPECT_FALSE(rule.commanded());
  EXPECT_TRUE(rule.command("hind", "its plan ran out", health));
  EXPECT_TRUE(rule.commanded());
  EXPECT_FALSE(rule.command("coordinator", "answers lost", health));
  ASSERT_EQ(health.size(), 1u);
  EXPECT_EQ(health[0].kind, control::HealthKind::kSafeStop);
  EXPECT_EQ(health[0].subject, "hind");
  EXPECT_EQ(health[0].detail, "its plan ran out");
  rule.reset();
  EXPECT_FALSE(rule.commanded());
  EXPECT_TRUE(rule.command("coordinator", "answers lost", health));
  EXPECT_EQ(health.size(), 2u);
}

}  // namespace
}  // namespace concord
